#include "renderer.h"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>

#include "quad_vert.h"  // kQuadVertexShader: quad.vert compiled to SPIR-V at build time

namespace example {
namespace {

// An example keeps error handling short: a failed Vulkan call ends the program.
void Check(VkResult result, const char* what) {
  if (result != VK_SUCCESS) {
    std::fprintf(stderr, "%s failed: VkResult %d\n", what, int(result));
    std::exit(1);
  }
}

// A Vulkan info struct of type T, zeroed, with its sType.
template <typename T>
T Info(VkStructureType type) {
  T info{};
  info.sType = type;
  return info;
}

// The objects of one draw, destroyed in reverse order of creation.
class Cleanup {
 public:
  ~Cleanup() {
    for (auto it = steps_.rbegin(); it != steps_.rend(); ++it) (*it)();
  }
  void Add(std::function<void()> step) { steps_.push_back(std::move(step)); }

 private:
  std::vector<std::function<void()>> steps_;
};

uint32_t MemoryType(const Gpu& gpu, uint32_t type_bits, VkMemoryPropertyFlags flags) {
  VkPhysicalDeviceMemoryProperties props;
  vkGetPhysicalDeviceMemoryProperties(gpu.physical_device, &props);
  for (uint32_t i = 0; i < props.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) && (props.memoryTypes[i].propertyFlags & flags) == flags) return i;
  std::fprintf(stderr, "no suitable memory type\n");
  std::exit(1);
}

VkDeviceMemory Allocate(const Gpu& gpu, VkMemoryRequirements req, VkMemoryPropertyFlags flags,
                        Cleanup* cleanup) {
  auto info = Info<VkMemoryAllocateInfo>(VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO);
  info.allocationSize = req.size;
  info.memoryTypeIndex = MemoryType(gpu, req.memoryTypeBits, flags);
  VkDeviceMemory memory;
  Check(vkAllocateMemory(gpu.device, &info, nullptr, &memory), "vkAllocateMemory");
  cleanup->Add([&gpu, memory] { vkFreeMemory(gpu.device, memory, nullptr); });
  return memory;
}

// A host-visible buffer holding `size` bytes, `data` copied in when given.
struct Buffer {
  VkBuffer buffer;
  VkDeviceMemory memory;
};
Buffer CreateBuffer(const Gpu& gpu, VkDeviceSize size, VkBufferUsageFlags usage, const void* data,
                    Cleanup* cleanup) {
  auto info = Info<VkBufferCreateInfo>(VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO);
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  Buffer b;
  Check(vkCreateBuffer(gpu.device, &info, nullptr, &b.buffer), "vkCreateBuffer");
  cleanup->Add([&gpu, buffer = b.buffer] { vkDestroyBuffer(gpu.device, buffer, nullptr); });
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(gpu.device, b.buffer, &req);
  b.memory =
      Allocate(gpu, req, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
               cleanup);
  Check(vkBindBufferMemory(gpu.device, b.buffer, b.memory, 0), "vkBindBufferMemory");
  if (data) {
    void* mapped;
    Check(vkMapMemory(gpu.device, b.memory, 0, size, 0, &mapped), "vkMapMemory");
    std::memcpy(mapped, data, size_t(size));
    vkUnmapMemory(gpu.device, b.memory);
  }
  return b;
}

// A 2D RGBA8 image with a view, in device memory.
struct Image {
  VkImage image;
  VkImageView view;
};
Image CreateImage(const Gpu& gpu, uint32_t width, uint32_t height, VkImageUsageFlags usage,
                  Cleanup* cleanup) {
  auto info = Info<VkImageCreateInfo>(VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO);
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = VK_FORMAT_R8G8B8A8_UNORM;
  info.extent = {width, height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  Image im;
  Check(vkCreateImage(gpu.device, &info, nullptr, &im.image), "vkCreateImage");
  cleanup->Add([&gpu, image = im.image] { vkDestroyImage(gpu.device, image, nullptr); });
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(gpu.device, im.image, &req);
  VkDeviceMemory memory = Allocate(gpu, req, 0, cleanup);
  Check(vkBindImageMemory(gpu.device, im.image, memory, 0), "vkBindImageMemory");
  auto view = Info<VkImageViewCreateInfo>(VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO);
  view.image = im.image;
  view.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view.format = info.format;
  view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  Check(vkCreateImageView(gpu.device, &view, nullptr, &im.view), "vkCreateImageView");
  cleanup->Add([&gpu, v = im.view] { vkDestroyImageView(gpu.device, v, nullptr); });
  return im;
}

void Barrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to,
             VkAccessFlags src_access, VkAccessFlags dst_access, VkPipelineStageFlags src,
             VkPipelineStageFlags dst) {
  auto b = Info<VkImageMemoryBarrier>(VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER);
  b.srcAccessMask = src_access;
  b.dstAccessMask = dst_access;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdPipelineBarrier(cmd, src, dst, 0, 0, nullptr, 0, nullptr, 1, &b);
}

VkSamplerAddressMode AddressMode(ps1x::AddressMode mode) {
  switch (mode) {
    case ps1x::AddressMode::kWrap:
      return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    case ps1x::AddressMode::kClamp:
      return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case ps1x::AddressMode::kMirror:
      return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    case ps1x::AddressMode::kBorder:
      return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
  }
  return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

// One vertex of the quad: its position and a value for each input location 0..7.
struct Vertex {
  float position[2];
  ps1x::Float4 inputs[8];
};

// What an unset input reads (Direct3D's defaults): v0 (1, 1, 1, 1), v1 (0, 0, 0, 0), and
// texture coordinates (0, 0, 0, 1).
ps1x::Varying InputAt(const ps1x::DrawInputs& in, uint32_t location) {
  if (location < 2) {
    const auto& v = in.colors[location];
    return v ? *v
             : ps1x::Varying::Constant(location == 0 ? ps1x::Float4{1, 1, 1, 1}
                                                     : ps1x::Float4{0, 0, 0, 0});
  }
  const auto& t = in.texcoords[location - 2];
  return t ? *t : ps1x::Varying::Constant({0, 0, 0, 1});
}

// The quad as a triangle strip: top left, top right, bottom left, bottom right (Vulkan's clip
// space has y pointing down). Each input is an affine gradient, so the bottom-right corner is
// top_right + bottom_left - top_left.
std::array<Vertex, 4> QuadVertices(const ps1x::DrawInputs& in) {
  std::array<Vertex, 4> v{};
  const float xy[4][2] = {{-1, -1}, {1, -1}, {-1, 1}, {1, 1}};
  for (int corner = 0; corner < 4; ++corner) {
    v[corner].position[0] = xy[corner][0];
    v[corner].position[1] = xy[corner][1];
    for (uint32_t location = 0; location < 8; ++location) {
      ps1x::Varying g = InputAt(in, location);
      for (int c = 0; c < 4; ++c) {
        float value = corner == 0   ? g.top_left[c]
                      : corner == 1 ? g.top_right[c]
                      : corner == 2 ? g.bottom_left[c]
                                    : g.top_right[c] + g.bottom_left[c] - g.top_left[c];
        v[corner].inputs[location][c] = value;
      }
    }
  }
  return v;
}

// The uniform block the reflection describes: c# at its offset, each stage's bump-environment
// matrix and luminance parameters at theirs.
std::vector<uint8_t> UniformData(const ps1x::Reflection& r, const ps1x::DrawInputs& in) {
  std::vector<uint8_t> data(r.uniform_size, 0);
  for (const ps1x::ConstantInfo& c : r.constants)
    std::memcpy(&data[c.offset], in.constants[size_t(c.index)].data(), 16);
  for (const ps1x::StageInfo& s : r.stages) {
    const ps1x::StageBinding& b = in.stages[size_t(s.stage)];
    if (s.bump_matrix) std::memcpy(&data[s.bump_matrix_offset], b.bumpenv.data(), 16);
    if (s.bump_luminance) {
      const float lum[2] = {b.lscale, b.loffset};
      std::memcpy(&data[s.bump_luminance_offset], lum, sizeof(lum));
    }
  }
  return data;
}

}  // namespace

bool CreateGpu(Gpu* gpu, std::string* why) {
  auto app = Info<VkApplicationInfo>(VK_STRUCTURE_TYPE_APPLICATION_INFO);
  app.pApplicationName = "ps1x vulkan_renderer example";
  app.apiVersion = VK_API_VERSION_1_0;
  auto instance_info = Info<VkInstanceCreateInfo>(VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO);
  instance_info.pApplicationInfo = &app;
  if (VkResult r = vkCreateInstance(&instance_info, nullptr, &gpu->instance); r != VK_SUCCESS) {
    *why = "vkCreateInstance failed (VkResult " + std::to_string(int(r)) + ")";
    return false;
  }
  uint32_t count = 0;
  vkEnumeratePhysicalDevices(gpu->instance, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  vkEnumeratePhysicalDevices(gpu->instance, &count, devices.data());
  for (VkPhysicalDevice pd : devices) {
    uint32_t families = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &families, nullptr);
    std::vector<VkQueueFamilyProperties> props(families);
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &families, props.data());
    for (uint32_t f = 0; f < families && gpu->physical_device == VK_NULL_HANDLE; ++f) {
      if (props[f].queueFlags & VK_QUEUE_GRAPHICS_BIT) {
        gpu->physical_device = pd;
        gpu->queue_family = f;
      }
    }
  }
  if (gpu->physical_device == VK_NULL_HANDLE) {
    *why = "no Vulkan device with a graphics queue";
    return false;
  }
  VkPhysicalDeviceProperties props;
  vkGetPhysicalDeviceProperties(gpu->physical_device, &props);
  gpu->name = props.deviceName;

  const float priority = 1.0f;
  auto queue = Info<VkDeviceQueueCreateInfo>(VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO);
  queue.queueFamilyIndex = gpu->queue_family;
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;
  auto device_info = Info<VkDeviceCreateInfo>(VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO);
  device_info.queueCreateInfoCount = 1;
  device_info.pQueueCreateInfos = &queue;
  Check(vkCreateDevice(gpu->physical_device, &device_info, nullptr, &gpu->device),
        "vkCreateDevice");
  vkGetDeviceQueue(gpu->device, gpu->queue_family, 0, &gpu->queue);
  auto pool = Info<VkCommandPoolCreateInfo>(VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO);
  pool.queueFamilyIndex = gpu->queue_family;
  Check(vkCreateCommandPool(gpu->device, &pool, nullptr, &gpu->command_pool),
        "vkCreateCommandPool");
  return true;
}

void DestroyGpu(Gpu* gpu) {
  if (gpu->device) {
    vkDestroyCommandPool(gpu->device, gpu->command_pool, nullptr);
    vkDestroyDevice(gpu->device, nullptr);
  }
  if (gpu->instance) vkDestroyInstance(gpu->instance, nullptr);
  *gpu = Gpu{};
}

std::vector<uint8_t> DrawQuad(const Gpu& gpu, const ps1x::CompileResult& shader,
                              const ps1x::DrawInputs& in) {
  const ps1x::Reflection& refl = shader.reflection;
  const uint32_t width = uint32_t(in.width), height = uint32_t(in.height);
  Cleanup cleanup;
  VkDevice dev = gpu.device;

  // 1. The descriptor set layout: one combined image sampler per sampled stage and the
  //    uniform block, at the (set, binding) the reflection gives. Every ps1x shader uses set 0.
  std::vector<VkDescriptorSetLayoutBinding> bindings;
  for (const ps1x::StageInfo& s : refl.stages) {
    if (!s.sampled) continue;
    if (s.type != ps1x::TextureType::k2d) {
      std::fprintf(stderr, "this example binds 2D textures only\n");
      std::exit(1);
    }
    bindings.push_back({s.binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                        VK_SHADER_STAGE_FRAGMENT_BIT, nullptr});
  }
  if (refl.has_uniform_block)
    bindings.push_back({refl.uniform_binding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
                        VK_SHADER_STAGE_FRAGMENT_BIT, nullptr});
  auto set_layout_info =
      Info<VkDescriptorSetLayoutCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO);
  set_layout_info.bindingCount = uint32_t(bindings.size());
  set_layout_info.pBindings = bindings.data();
  VkDescriptorSetLayout set_layout;
  Check(vkCreateDescriptorSetLayout(dev, &set_layout_info, nullptr, &set_layout),
        "vkCreateDescriptorSetLayout");
  cleanup.Add([=] { vkDestroyDescriptorSetLayout(dev, set_layout, nullptr); });
  auto layout_info =
      Info<VkPipelineLayoutCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO);
  layout_info.setLayoutCount = 1;
  layout_info.pSetLayouts = &set_layout;
  VkPipelineLayout pipeline_layout;
  Check(vkCreatePipelineLayout(dev, &layout_info, nullptr, &pipeline_layout),
        "vkCreatePipelineLayout");
  cleanup.Add([=] { vkDestroyPipelineLayout(dev, pipeline_layout, nullptr); });

  // 2. The render target (RGBA8 UNORM, as ps.1.x writes) and a render pass that clears it to
  //    the colour a discarded pixel keeps.
  Image target =
      CreateImage(gpu, width, height,
                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, &cleanup);
  VkAttachmentDescription attachment{};
  attachment.format = VK_FORMAT_R8G8B8A8_UNORM;
  attachment.samples = VK_SAMPLE_COUNT_1_BIT;
  attachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  attachment.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  attachment.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  attachment.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  attachment.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  // The shader writes its colour at Reflection::output_location, 0: the pass's first (and only)
  // colour attachment.
  VkAttachmentReference color_ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &color_ref;
  VkSubpassDependency to_copy{};  // the copy to the host buffer waits for the pass's writes
  to_copy.srcSubpass = 0;
  to_copy.dstSubpass = VK_SUBPASS_EXTERNAL;
  to_copy.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  to_copy.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  to_copy.dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  to_copy.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  auto pass_info = Info<VkRenderPassCreateInfo>(VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO);
  pass_info.attachmentCount = 1;
  pass_info.pAttachments = &attachment;
  pass_info.subpassCount = 1;
  pass_info.pSubpasses = &subpass;
  pass_info.dependencyCount = 1;
  pass_info.pDependencies = &to_copy;
  VkRenderPass pass;
  Check(vkCreateRenderPass(dev, &pass_info, nullptr, &pass), "vkCreateRenderPass");
  cleanup.Add([=] { vkDestroyRenderPass(dev, pass, nullptr); });
  auto fb_info = Info<VkFramebufferCreateInfo>(VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO);
  fb_info.renderPass = pass;
  fb_info.attachmentCount = 1;
  fb_info.pAttachments = &target.view;
  fb_info.width = width;
  fb_info.height = height;
  fb_info.layers = 1;
  VkFramebuffer framebuffer;
  Check(vkCreateFramebuffer(dev, &fb_info, nullptr, &framebuffer), "vkCreateFramebuffer");
  cleanup.Add([=] { vkDestroyFramebuffer(dev, framebuffer, nullptr); });

  // 3. The pipeline: the quad's vertex shader, ps1x's SPIR-V as the fragment shader.
  auto module = [&](const uint32_t* words, size_t count) {
    auto info = Info<VkShaderModuleCreateInfo>(VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO);
    info.codeSize = count * sizeof(uint32_t);
    info.pCode = words;
    VkShaderModule m;
    Check(vkCreateShaderModule(dev, &info, nullptr, &m), "vkCreateShaderModule");
    cleanup.Add([=] { vkDestroyShaderModule(dev, m, nullptr); });
    return m;
  };
  VkPipelineShaderStageCreateInfo stages[2]{};
  stages[0].sType = stages[1].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = module(kQuadVertexShader, sizeof(kQuadVertexShader) / sizeof(uint32_t));
  stages[0].pName = "main";
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = module(shader.spirv.data(), shader.spirv.size());
  stages[1].pName = "main";

  VkVertexInputBindingDescription vertex_binding{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
  std::vector<VkVertexInputAttributeDescription> attributes;
  attributes.push_back({0, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, position)});
  for (uint32_t location = 0; location < 8; ++location)
    attributes.push_back({location + 1, 0, VK_FORMAT_R32G32B32A32_SFLOAT,
                          uint32_t(offsetof(Vertex, inputs) + location * sizeof(ps1x::Float4))});
  auto vertex_input = Info<VkPipelineVertexInputStateCreateInfo>(
      VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO);
  vertex_input.vertexBindingDescriptionCount = 1;
  vertex_input.pVertexBindingDescriptions = &vertex_binding;
  vertex_input.vertexAttributeDescriptionCount = uint32_t(attributes.size());
  vertex_input.pVertexAttributeDescriptions = attributes.data();
  auto assembly = Info<VkPipelineInputAssemblyStateCreateInfo>(
      VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO);
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP;
  VkViewport viewport{0, 0, float(width), float(height), 0, 1};
  VkRect2D scissor{{0, 0}, {width, height}};
  auto viewport_state = Info<VkPipelineViewportStateCreateInfo>(
      VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO);
  viewport_state.viewportCount = 1;
  viewport_state.pViewports = &viewport;
  viewport_state.scissorCount = 1;
  viewport_state.pScissors = &scissor;
  auto raster = Info<VkPipelineRasterizationStateCreateInfo>(
      VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO);
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = VK_CULL_MODE_NONE;
  raster.lineWidth = 1;
  auto multisample = Info<VkPipelineMultisampleStateCreateInfo>(
      VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO);
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineColorBlendAttachmentState blend{};
  blend.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                         VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  auto blend_state = Info<VkPipelineColorBlendStateCreateInfo>(
      VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO);
  blend_state.attachmentCount = 1;
  blend_state.pAttachments = &blend;
  auto pipeline_info =
      Info<VkGraphicsPipelineCreateInfo>(VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO);
  pipeline_info.stageCount = 2;
  pipeline_info.pStages = stages;
  pipeline_info.pVertexInputState = &vertex_input;
  pipeline_info.pInputAssemblyState = &assembly;
  pipeline_info.pViewportState = &viewport_state;
  pipeline_info.pRasterizationState = &raster;
  pipeline_info.pMultisampleState = &multisample;
  pipeline_info.pColorBlendState = &blend_state;
  pipeline_info.layout = pipeline_layout;
  pipeline_info.renderPass = pass;
  VkPipeline pipeline;
  Check(vkCreateGraphicsPipelines(dev, VK_NULL_HANDLE, 1, &pipeline_info, nullptr, &pipeline),
        "vkCreateGraphicsPipelines");
  cleanup.Add([=] { vkDestroyPipeline(dev, pipeline, nullptr); });

  // 4. The resources: the quad's vertices, the uniform block, the textures with their samplers.
  std::array<Vertex, 4> vertices = QuadVertices(in);
  Buffer vertex_buffer = CreateBuffer(gpu, sizeof(vertices), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                      vertices.data(), &cleanup);
  std::vector<uint8_t> uniforms = UniformData(refl, in);
  Buffer uniform_buffer{VK_NULL_HANDLE, VK_NULL_HANDLE};
  if (refl.has_uniform_block)
    uniform_buffer = CreateBuffer(gpu, uniforms.size(), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                  uniforms.data(), &cleanup);

  struct Texture {
    uint32_t binding;
    Image image;
    Buffer staging;
    uint32_t width, height;
    VkSampler sampler;
  };
  std::vector<Texture> textures;
  for (const ps1x::StageInfo& s : refl.stages) {
    if (!s.sampled) continue;
    const ps1x::StageBinding& b = in.stages[size_t(s.stage)];
    if (!b.texture || b.texture->format != ps1x::TexelFormat::kRgba8) {
      std::fprintf(stderr, "stage %d needs an RGBA8 texture in this example\n", s.stage);
      std::exit(1);
    }
    std::vector<uint8_t> texels(b.texture->codes.size());
    for (size_t i = 0; i < texels.size(); ++i) texels[i] = uint8_t(b.texture->codes[i]);
    Texture t;
    t.binding = s.binding;
    t.width = uint32_t(b.texture->width);
    t.height = uint32_t(b.texture->height);
    t.image = CreateImage(gpu, t.width, t.height,
                          VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, &cleanup);
    t.staging =
        CreateBuffer(gpu, texels.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, texels.data(), &cleanup);
    auto sampler = Info<VkSamplerCreateInfo>(VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO);
    VkFilter filter = b.filter == ps1x::Filter::kLinear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST;
    sampler.magFilter = sampler.minFilter = filter;
    sampler.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    sampler.addressModeU = AddressMode(b.address[0]);
    sampler.addressModeV = AddressMode(b.address[1]);
    sampler.addressModeW = AddressMode(b.address[2]);
    sampler.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
    Check(vkCreateSampler(dev, &sampler, nullptr, &t.sampler), "vkCreateSampler");
    cleanup.Add([=, handle = t.sampler] { vkDestroySampler(dev, handle, nullptr); });
    textures.push_back(t);
  }
  Buffer readback = CreateBuffer(gpu, VkDeviceSize(width) * height * 4,
                                 VK_BUFFER_USAGE_TRANSFER_DST_BIT, nullptr, &cleanup);

  // 5. The descriptor set.
  std::vector<VkDescriptorPoolSize> sizes;
  if (!textures.empty())
    sizes.push_back({VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, uint32_t(textures.size())});
  if (refl.has_uniform_block) sizes.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1});
  VkDescriptorSet set = VK_NULL_HANDLE;
  if (!sizes.empty()) {
    auto pool_info =
        Info<VkDescriptorPoolCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO);
    pool_info.maxSets = 1;
    pool_info.poolSizeCount = uint32_t(sizes.size());
    pool_info.pPoolSizes = sizes.data();
    VkDescriptorPool pool;
    Check(vkCreateDescriptorPool(dev, &pool_info, nullptr, &pool), "vkCreateDescriptorPool");
    cleanup.Add([=] { vkDestroyDescriptorPool(dev, pool, nullptr); });
    auto alloc = Info<VkDescriptorSetAllocateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO);
    alloc.descriptorPool = pool;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &set_layout;
    Check(vkAllocateDescriptorSets(dev, &alloc, &set), "vkAllocateDescriptorSets");
    std::vector<VkDescriptorImageInfo> image_infos(textures.size());
    std::vector<VkWriteDescriptorSet> writes;
    for (size_t i = 0; i < textures.size(); ++i) {
      image_infos[i] = {textures[i].sampler, textures[i].image.view,
                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
      auto w = Info<VkWriteDescriptorSet>(VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET);
      w.dstSet = set;
      w.dstBinding = textures[i].binding;
      w.descriptorCount = 1;
      w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
      w.pImageInfo = &image_infos[i];
      writes.push_back(w);
    }
    VkDescriptorBufferInfo buffer_info{uniform_buffer.buffer, 0, refl.uniform_size};
    if (refl.has_uniform_block) {
      auto w = Info<VkWriteDescriptorSet>(VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET);
      w.dstSet = set;
      w.dstBinding = refl.uniform_binding;
      w.descriptorCount = 1;
      w.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
      w.pBufferInfo = &buffer_info;
      writes.push_back(w);
    }
    vkUpdateDescriptorSets(dev, uint32_t(writes.size()), writes.data(), 0, nullptr);
  }

  // 6. One command buffer: upload the textures, draw the quad, copy the target to the host.
  auto cmd_info = Info<VkCommandBufferAllocateInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO);
  cmd_info.commandPool = gpu.command_pool;
  cmd_info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  cmd_info.commandBufferCount = 1;
  VkCommandBuffer cmd;
  Check(vkAllocateCommandBuffers(dev, &cmd_info, &cmd), "vkAllocateCommandBuffers");
  cleanup.Add([=, pool = gpu.command_pool] { vkFreeCommandBuffers(dev, pool, 1, &cmd); });
  auto begin = Info<VkCommandBufferBeginInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO);
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  Check(vkBeginCommandBuffer(cmd, &begin), "vkBeginCommandBuffer");
  for (const Texture& t : textures) {
    Barrier(cmd, t.image.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
            VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT,
            VK_PIPELINE_STAGE_TRANSFER_BIT);
    VkBufferImageCopy copy{};
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.imageExtent = {t.width, t.height, 1};
    vkCmdCopyBufferToImage(cmd, t.staging.buffer, t.image.image,
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
    Barrier(cmd, t.image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_ACCESS_TRANSFER_WRITE_BIT,
            VK_ACCESS_SHADER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
            VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT);
  }
  VkClearValue clear;
  std::memcpy(clear.color.float32, in.clear.data(), 16);
  auto pass_begin = Info<VkRenderPassBeginInfo>(VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO);
  pass_begin.renderPass = pass;
  pass_begin.framebuffer = framebuffer;
  pass_begin.renderArea = scissor;
  pass_begin.clearValueCount = 1;
  pass_begin.pClearValues = &clear;
  vkCmdBeginRenderPass(cmd, &pass_begin, VK_SUBPASS_CONTENTS_INLINE);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
  if (set != VK_NULL_HANDLE)
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_layout, 0, 1, &set, 0,
                            nullptr);
  VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &offset);
  vkCmdDraw(cmd, 4, 1, 0, 0);
  vkCmdEndRenderPass(cmd);
  VkBufferImageCopy copy{};
  copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  copy.imageExtent = {width, height, 1};
  vkCmdCopyImageToBuffer(cmd, target.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer,
                         1, &copy);
  auto to_host = Info<VkBufferMemoryBarrier>(VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER);
  to_host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  to_host.srcQueueFamilyIndex = to_host.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  to_host.buffer = readback.buffer;
  to_host.size = VK_WHOLE_SIZE;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0,
                       nullptr, 1, &to_host, 0, nullptr);
  Check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");

  auto fence_info = Info<VkFenceCreateInfo>(VK_STRUCTURE_TYPE_FENCE_CREATE_INFO);
  VkFence fence;
  Check(vkCreateFence(dev, &fence_info, nullptr, &fence), "vkCreateFence");
  cleanup.Add([=] { vkDestroyFence(dev, fence, nullptr); });
  auto submit = Info<VkSubmitInfo>(VK_STRUCTURE_TYPE_SUBMIT_INFO);
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  Check(vkQueueSubmit(gpu.queue, 1, &submit, fence), "vkQueueSubmit");
  Check(vkWaitForFences(dev, 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");

  // 7. The pixels, row 0 at the top (the copy is tightly packed: 4 bytes a pixel).
  std::vector<uint8_t> pixels(size_t(width) * height * 4);
  void* mapped;
  Check(vkMapMemory(dev, readback.memory, 0, VK_WHOLE_SIZE, 0, &mapped), "vkMapMemory");
  std::memcpy(pixels.data(), mapped, pixels.size());
  vkUnmapMemory(dev, readback.memory);
  return pixels;
}

}  // namespace example
