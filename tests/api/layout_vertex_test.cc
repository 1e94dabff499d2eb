// MakePassThroughVertexShader: the vertex interface of a compiled fragment shader (locations
// from its layout, flat colours, Direct3D's defaults for what the vertex lacks), a vertex
// shader whose SPIR-V outputs match the fragment shader's SPIR-V inputs, and a pipeline that
// links the two on a Vulkan device. Expected locations follow ps1x.h's rules (v0 at the base,
// t# at base + 2 + #; attributes position 0, diffuse 1, specular 2, texcoord k at 3 + k).
#include <gtest/gtest.h>
#include <vulkan/vulkan.h>

#include <map>
#include <regex>
#include <string>
#include <vector>

#include "ps1x/ps1x.h"
#include "ps1x/ps1x_vulkan.h"

namespace {

// Reads v0, v1, t0 and t1 (texcoord: no texture) and c0.
constexpr const char* kShader =
    "ps.1.1\n"
    "texcoord t0\n"
    "texcoord t1\n"
    "mul r0, t0, v0\n"
    "mad r0, t1, c0, r0\n"
    "add r0, r0, v1\n";

// A Vulkan create-info struct, zeroed, of type `type`.
template <typename T>
T Info(VkStructureType type) {
  T info{};
  info.sType = type;
  return info;
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

ps1x::CompileResult CompileFragment(bool flat) {
  ps1x::CompileOptions options;
  options.layout.input_location_base = 2;
  options.layout.push_constants = true;
  options.layout.flat_colors = flat;
  return ps1x::Compile(kShader, "vertex.psh", options);
}

ps1x::VertexOutputs Outputs() {
  ps1x::VertexOutputs o;
  o.diffuse = true;
  o.specular = false;
  o.texcoord_components[0] = 2;  // t1 is not produced
  return o;
}

// Location and Flat decorations of the variables named `prefix` + suffix in a disassembly:
// suffix -> "location[ flat]".
std::map<std::string, std::string> Interface(const std::string& disassembly,
                                             const std::string& prefix) {
  std::map<std::string, std::string> out;
  const std::regex location("OpDecorate %" + prefix + "(\\w+) Location (\\d+)");
  for (std::sregex_iterator it(disassembly.begin(), disassembly.end(), location), end; it != end;
       ++it)
    out[(*it)[1]] = (*it)[2];
  const std::regex flat("OpDecorate %" + prefix + "(\\w+) Flat");
  for (std::sregex_iterator it(disassembly.begin(), disassembly.end(), flat), end; it != end; ++it)
    out[(*it)[1]] += " flat";
  return out;
}

TEST(VertexInterface, LocationsAttributesAndDefaults) {
  ps1x::CompileResult fs = CompileFragment(false);
  ASSERT_TRUE(fs.ok()) << fs.diagnostics;
  ps1x::VertexInterface v = ps1x::MakePassThroughVertexShader(fs.reflection, Outputs());
  ASSERT_TRUE(v.ok()) << v.error;
  // Attributes: position, diffuse (v0), texcoord0 (t0, two components). No specular: v1 is
  // not produced, nor is t1.
  ASSERT_EQ(v.attributes.size(), 3u);
  EXPECT_EQ(v.attributes[0].name, "position");
  EXPECT_EQ(v.attributes[0].location, 0u);
  EXPECT_EQ(v.attributes[1].name, "diffuse");
  EXPECT_EQ(v.attributes[1].location, 1u);
  EXPECT_EQ(v.attributes[2].name, "texcoord0");
  EXPECT_EQ(v.attributes[2].location, 3u);
  EXPECT_EQ(v.attributes[2].components, 2u);
  // Varyings at the fragment shader's base 2: v0 2, v1 3, t0 2 + 2 + 0 = 4, t1 5.
  ASSERT_EQ(v.varyings.size(), 4u);
  EXPECT_EQ(v.varyings[0].name, "v0");
  EXPECT_EQ(v.varyings[0].location, 2u);
  EXPECT_EQ(v.varyings[0].attribute, 1);
  EXPECT_EQ(v.varyings[1].name, "v1");
  EXPECT_EQ(v.varyings[1].location, 3u);
  EXPECT_EQ(v.varyings[1].attribute, -1);
  EXPECT_EQ(v.varyings[1].value, (ps1x::Float4{0, 0, 0, 0}));  // Direct3D's specular default
  EXPECT_EQ(v.varyings[2].name, "t0");
  EXPECT_EQ(v.varyings[2].location, 4u);
  EXPECT_EQ(v.varyings[2].attribute, 2);
  EXPECT_EQ(v.varyings[3].name, "t1");
  EXPECT_EQ(v.varyings[3].location, 5u);
  EXPECT_EQ(v.varyings[3].attribute, -1);
  EXPECT_EQ(v.varyings[3].value, (ps1x::Float4{0, 0, 0, 1}));
  for (const ps1x::VertexVarying& var : v.varyings) {
    EXPECT_EQ(var.components, 4u);
    EXPECT_FALSE(var.flat);
  }
  EXPECT_TRUE(Contains(v.glsl, "layout(location = 3) in vec2 ps1x_texcoord0;"));
  EXPECT_TRUE(Contains(v.glsl, "vec4(ps1x_texcoord0, 0.0, 1.0)"));
  EXPECT_TRUE(Contains(v.glsl, "clamp(ps1x_diffuse, 0.0, 1.0)"));
  EXPECT_TRUE(Contains(v.glsl, "gl_Position = ps1x_position;"));
  EXPECT_FALSE(v.spirv.empty());

  // Without a diffuse colour v0 is Direct3D's white.
  ps1x::VertexOutputs none;
  none.diffuse = false;
  v = ps1x::MakePassThroughVertexShader(fs.reflection, none);
  ASSERT_TRUE(v.ok()) << v.error;
  ASSERT_EQ(v.attributes.size(), 1u);
  EXPECT_EQ(v.varyings[0].value, (ps1x::Float4{1, 1, 1, 1}));
  EXPECT_TRUE(Contains(v.glsl, "ps1x_out_v0 = vec4(1.0, 1.0, 1.0, 1.0);"));
}

TEST(VertexInterface, SpirvOutputsMatchTheFragmentInputs) {
  for (bool flat : {false, true}) {
    ps1x::CompileResult fs = CompileFragment(flat);
    ASSERT_TRUE(fs.ok()) << fs.diagnostics;
    ps1x::VertexOutputs outputs = Outputs();
    outputs.flat_shading = flat;
    ps1x::VertexInterface v = ps1x::MakePassThroughVertexShader(fs.reflection, outputs);
    ASSERT_TRUE(v.ok()) << v.error;
    std::string error;
    auto vs_text = ps1x::DisassembleSpirv(v.spirv, &error);
    ASSERT_TRUE(vs_text) << error;
    auto fs_text = ps1x::DisassembleSpirv(fs.spirv, &error);
    ASSERT_TRUE(fs_text) << error;
    // The fragment shader names its inputs ps1x_v# and ps1x_tc#; the vertex shader its
    // outputs ps1x_out_v# and ps1x_out_t#.
    std::map<std::string, std::string> expected = {
        {"v0", "2"}, {"v1", "3"}, {"t0", "4"}, {"t1", "5"}};
    if (flat) {
      expected["v0"] += " flat";
      expected["v1"] += " flat";
    }
    EXPECT_EQ(Interface(*vs_text, "ps1x_out_"), expected) << flat;
    std::map<std::string, std::string> fragment;
    for (const auto& [name, decoration] : Interface(*fs_text, "ps1x_"))
      if (name[0] == 'v')
        fragment[name] = decoration;
      else if (name.rfind("tc", 0) == 0)
        fragment["t" + name.substr(2)] = decoration;
    EXPECT_EQ(fragment, expected) << flat;
  }
}

TEST(VertexInterface, MismatchesAreErrors) {
  ps1x::CompileResult gouraud = CompileFragment(false);
  ps1x::CompileResult flat = CompileFragment(true);
  ASSERT_TRUE(gouraud.ok() && flat.ok());
  ps1x::VertexOutputs outputs = Outputs();
  outputs.flat_shading = true;
  ps1x::VertexInterface v = ps1x::MakePassThroughVertexShader(gouraud.reflection, outputs);
  EXPECT_FALSE(v.ok());
  EXPECT_EQ(v.code, "E5008");
  EXPECT_EQ(v.error,
            "the vertex outputs use flat shading but the fragment shader interpolates v0; "
            "compile it with ResourceLayout::flat_colors");
  EXPECT_TRUE(v.glsl.empty());

  v = ps1x::MakePassThroughVertexShader(flat.reflection, Outputs());
  EXPECT_EQ(v.error,
            "the fragment shader reads v0 flat but the vertex outputs use Gouraud shading; "
            "compile it without ResourceLayout::flat_colors");

  outputs = Outputs();
  outputs.texcoord_components[3] = 5;
  v = ps1x::MakePassThroughVertexShader(gouraud.reflection, outputs);
  EXPECT_EQ(v.code, "E5008");
  EXPECT_EQ(v.error,
            "texcoord_components[3] is 5, but a texture-coordinate set has 1 to 4 components "
            "(0: not produced)");
}

// The vertex shader and the fragment shader in one graphics pipeline on a ps1x device (with
// the validation layer when installed, whose error count must stay 0).
TEST(VertexInterface, PipelineLinksOnAVulkanDevice) {
  ps1x::DeviceOptions device_options;
  device_options.validation = true;
  ps1x::DeviceResult created = ps1x::CreateDevice(device_options);
  if (created.status == ps1x::RunStatus::kNoDevice) GTEST_SKIP() << created.error;
  ASSERT_NE(created.device, nullptr) << created.error;
  const VkDevice dev = ps1x::HandlesOf(*created.device).device;

  for (bool flat : {false, true}) {
    ps1x::CompileResult fs = CompileFragment(flat);
    ASSERT_TRUE(fs.ok()) << fs.diagnostics;
    ps1x::VertexOutputs outputs = Outputs();
    outputs.flat_shading = flat;
    ps1x::VertexInterface v = ps1x::MakePassThroughVertexShader(fs.reflection, outputs);
    ASSERT_TRUE(v.ok()) << v.error;

    auto module = [&](const std::vector<uint32_t>& words) {
      auto ci = Info<VkShaderModuleCreateInfo>(VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO);
      ci.codeSize = words.size() * 4;
      ci.pCode = words.data();
      VkShaderModule m = VK_NULL_HANDLE;
      EXPECT_EQ(vkCreateShaderModule(dev, &ci, nullptr, &m), VK_SUCCESS);
      return m;
    };
    VkShaderModule vs_module = module(v.spirv);
    VkShaderModule fs_module = module(fs.spirv);

    // The fragment shader uses no descriptor (texcoord samples nothing), only c0 as a push
    // constant: the range the reflection reports.
    ASSERT_TRUE(fs.reflection.has_push_constants);
    ASSERT_FALSE(fs.reflection.has_uniform_block);
    VkPushConstantRange range{VK_SHADER_STAGE_FRAGMENT_BIT, fs.reflection.push_constant_offset,
                              fs.reflection.push_constant_size};
    auto plci = Info<VkPipelineLayoutCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO);
    plci.pushConstantRangeCount = 1;
    plci.pPushConstantRanges = &range;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    ASSERT_EQ(vkCreatePipelineLayout(dev, &plci, nullptr, &layout), VK_SUCCESS);

    VkAttachmentDescription color{};
    color.format = VK_FORMAT_R8G8B8A8_UNORM;
    color.samples = VK_SAMPLE_COUNT_1_BIT;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    color.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    color.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &ref;
    auto rpci = Info<VkRenderPassCreateInfo>(VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO);
    rpci.attachmentCount = 1;
    rpci.pAttachments = &color;
    rpci.subpassCount = 1;
    rpci.pSubpasses = &subpass;
    VkRenderPass render_pass = VK_NULL_HANDLE;
    ASSERT_EQ(vkCreateRenderPass(dev, &rpci, nullptr, &render_pass), VK_SUCCESS);

    // One vertex buffer binding per attribute, each of the attribute's component count.
    std::vector<VkVertexInputBindingDescription> bindings;
    std::vector<VkVertexInputAttributeDescription> attributes;
    const VkFormat formats[] = {VK_FORMAT_R32_SFLOAT, VK_FORMAT_R32G32_SFLOAT,
                                VK_FORMAT_R32G32B32_SFLOAT, VK_FORMAT_R32G32B32A32_SFLOAT};
    for (const ps1x::VertexAttribute& a : v.attributes) {
      const uint32_t b = uint32_t(bindings.size());
      bindings.push_back({b, 4u * a.components, VK_VERTEX_INPUT_RATE_VERTEX});
      attributes.push_back({a.location, b, formats[a.components - 1], 0});
    }
    auto vi = Info<VkPipelineVertexInputStateCreateInfo>(
        VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO);
    vi.vertexBindingDescriptionCount = uint32_t(bindings.size());
    vi.pVertexBindingDescriptions = bindings.data();
    vi.vertexAttributeDescriptionCount = uint32_t(attributes.size());
    vi.pVertexAttributeDescriptions = attributes.data();
    auto ia = Info<VkPipelineInputAssemblyStateCreateInfo>(
        VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO);
    ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkViewport viewport{0, 0, 4, 4, 0, 1};
    VkRect2D scissor{{0, 0}, {4, 4}};
    auto vp = Info<VkPipelineViewportStateCreateInfo>(
        VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO);
    vp.viewportCount = 1;
    vp.pViewports = &viewport;
    vp.scissorCount = 1;
    vp.pScissors = &scissor;
    auto rs = Info<VkPipelineRasterizationStateCreateInfo>(
        VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO);
    rs.polygonMode = VK_POLYGON_MODE_FILL;
    rs.lineWidth = 1;
    auto ms = Info<VkPipelineMultisampleStateCreateInfo>(
        VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO);
    ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineColorBlendAttachmentState blend{};
    blend.colorWriteMask = 0xF;
    auto cb = Info<VkPipelineColorBlendStateCreateInfo>(
        VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO);
    cb.attachmentCount = 1;
    cb.pAttachments = &blend;
    VkPipelineShaderStageCreateInfo stages[2]{};
    stages[0] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                 nullptr,
                 0,
                 VK_SHADER_STAGE_VERTEX_BIT,
                 vs_module,
                 "main",
                 nullptr};
    stages[1] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                 nullptr,
                 0,
                 VK_SHADER_STAGE_FRAGMENT_BIT,
                 fs_module,
                 "main",
                 nullptr};
    auto ci = Info<VkGraphicsPipelineCreateInfo>(VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO);
    ci.stageCount = 2;
    ci.pStages = stages;
    ci.pVertexInputState = &vi;
    ci.pInputAssemblyState = &ia;
    ci.pViewportState = &vp;
    ci.pRasterizationState = &rs;
    ci.pMultisampleState = &ms;
    ci.pColorBlendState = &cb;
    ci.layout = layout;
    ci.renderPass = render_pass;
    VkPipeline pipeline = VK_NULL_HANDLE;
    EXPECT_EQ(vkCreateGraphicsPipelines(dev, VK_NULL_HANDLE, 1, &ci, nullptr, &pipeline),
              VK_SUCCESS)
        << flat;
    vkDestroyPipeline(dev, pipeline, nullptr);
    vkDestroyRenderPass(dev, render_pass, nullptr);
    vkDestroyPipelineLayout(dev, layout, nullptr);
    vkDestroyShaderModule(dev, vs_module, nullptr);
    vkDestroyShaderModule(dev, fs_module, nullptr);
  }
  const ps1x::DeviceDescription d = ps1x::DescribeDevice(*created.device);
  if (d.validation) {
    EXPECT_EQ(d.validation_errors, 0u);
  }
}

}  // namespace
