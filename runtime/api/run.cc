// RunReference() and RunVulkan(): explicit draw inputs to the reference interpreter and to a
// Vulkan device, and the Device objects.
#include <bit>
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "frontend/semantics/semantics.h"
#include "ps1x/ps1x.h"
#include "ps1x/ps1x_vulkan.h"
#include "runtime/api/internal.h"
#include "runtime/interpreter/post_shader.h"
#include "runtime/scene/scene.h"
#include "runtime/scene/scene_loader.h"
#include "runtime/texture/texture.h"
#include "runtime/vulkan/context.h"
#include "runtime/vulkan/draw.h"
#include "runtime/vulkan/reflection_request.h"
#include "runtime/vulkan/scene_draw.h"

namespace ps1x {
namespace {

// The largest target a run accepts, per side and in total.
constexpr int kMaxSide = 16384;
constexpr size_t kMaxPixels = size_t(1) << 26;

scene::Input ToSceneInput(const Varying& v) {
  scene::Input in;
  in.top_left = v.top_left;
  in.top_right = v.top_right;
  in.bottom_left = v.bottom_left;
  in.gradient = v.top_left != v.top_right || v.top_left != v.bottom_left;
  return in;
}

vulkan::InputGradient ToGradient(const Varying& v) {
  return {v.top_left, v.top_right, v.bottom_left};
}

const Varying kDefaultColors[kNumColors] = {Varying::Constant({1, 1, 1, 1}),
                                            Varying::Constant({0, 0, 0, 0})};
const Varying kDefaultTexcoord = Varying::Constant({0, 0, 0, 1});

// A sampled stage the draw binds no texture to reads (0, 0, 0, 1) on the reference
// (runtime/texture/sampler.cc SampleStage, whatever the coordinate and the sampler state).
// The device gets the same from a 1x1 (per face) RGBA8 texture of that texel, point sampled
// with clamp-to-edge, so that no coordinate, filter or border colour reaches another value.
void BindUnboundStages(const backend::Reflection& reflection, tex::StageArray* stages) {
  for (const backend::StageUse& s : reflection.stages) {
    if (!s.sampled || s.stage < 0 || s.stage >= kNumStages) continue;
    tex::StageState& st = (*stages)[size_t(s.stage)];
    if (st.texture) continue;
    const int texels = s.type == TextureType::kCube ? 6 : 1;
    std::vector<double> codes;
    for (int i = 0; i < texels; ++i) codes.insert(codes.end(), {0, 0, 0, 255});
    std::optional<tex::Texture> t =
        tex::MakeTexture(s.type, 1, 1, 1, tex::TexelFormat::kRgba8, std::move(codes));
    if (!t) continue;  // not reached: a 1x1 texture of every type is valid
    st.texture = std::make_shared<const tex::Texture>(std::move(*t));
    st.sampler = {};
    st.sampler.filter = tex::Filter::kPoint;
    st.sampler.SetAddress(tex::AddressMode::kClamp);
  }
}

bool CheckSize(const DrawInputs& in, std::string* error) {
  if (in.width < 1 || in.height < 1 || in.width > kMaxSide || in.height > kMaxSide ||
      size_t(in.width) * size_t(in.height) > kMaxPixels) {
    *error = "the target size " + std::to_string(in.width) + "x" + std::to_string(in.height) +
             " must be at least 1x1, at most 16384 per side and 2^26 pixels";
    return false;
  }
  return true;
}

// A gradient input (the scene file's formula, which the interpreter evaluates per tile) or a
// constant one.
void Fill(const Varying& v, interp::PixelInput* input) {
  scene::Input in = ToSceneInput(v);
  if (!in.gradient) {
    input->value = v.top_left;
    return;
  }
  input->gradient = interp::Gradient{in.top_left, in.top_right, in.bottom_left};
}

backend::PostValues PostValuesOf(const DrawInputs& in) {
  backend::PostValues v;
  v.alpha_ref = in.alpha_ref;
  v.fog_color = in.fog_color;
  v.fog_start = in.fog_start;
  v.fog_end = in.fog_end;
  v.fog_density = in.fog_density;
  return v;
}

// The post-shader inputs of a draw of `shader`: the values the reference checks (the same
// sentence for both backends) and the fog input.
bool CheckPostInputs(const Shader& shader, const DrawInputs& in, std::string* error) {
  interp::Inputs probe;
  probe.post = shader.post;
  probe.post_values = PostValuesOf(in);
  *error = interp::CheckPostShader(probe);
  if (error->empty() && shader.post.fog != backend::FogMode::kOff && !in.fog)
    *error = "the shader was compiled with fog, and DrawInputs::fog (the fog input) is not set";
  return error->empty();
}

// The draw's constants against those the shader was compiled with (CompileOptions::constants):
// their loaded values must agree.
bool CheckKnownConstants(const Shader& shader, const DrawInputs& in, std::string* error) {
  for (size_t i = 0; i < shader.constants.size(); ++i) {
    if (!shader.constants[i]) continue;
    for (size_t c = 0; c < 4; ++c) {
      const float known = sem::LoadConstant((*shader.constants[i])[c], shader.model);
      const float given = sem::LoadConstant(in.constants[i][c], shader.model);
      if (std::bit_cast<uint32_t>(known) != std::bit_cast<uint32_t>(given)) {
        *error = "DrawInputs::constants sets c" + std::to_string(i) + "." + "xyzw"[c] + " to " +
                 std::to_string(in.constants[i][c]) +
                 ", but the shader was compiled with it known as " +
                 std::to_string((*shader.constants[i])[c]) +
                 " (CompileOptions::constants); compile it again or draw with that value";
        return false;
      }
    }
  }
  return true;
}

bool SameBits(const Float4& a, const Float4& b) {
  for (size_t c = 0; c < 4; ++c)
    if (std::bit_cast<uint32_t>(a[c]) != std::bit_cast<uint32_t>(b[c])) return false;
  return true;
}

// The draw's inputs and stages against those the shader was compiled with
// (CompileOptions::known_colors, known_texcoords, known_stages): a known input must be that one
// value at every pixel (a colour: the same loaded value), a known stage the same state.
bool CheckKnownFacts(const Shader& shader, const DrawInputs& in, std::string* error) {
  auto fail = [&](const std::string& what, const std::string& option) {
    *error = what + " differs from what the shader was compiled with (CompileOptions::" + option +
             "); compile it again or draw with that state";
    return false;
  };
  for (size_t i = 0; i < kNumColors; ++i) {
    if (!shader.known_colors[i]) continue;
    const Varying v = in.colors[i].value_or(kDefaultColors[i]);
    Float4 known = *shader.known_colors[i];
    for (float& x : known) x = sem::LoadColor(x, shader.model);
    for (const Float4* corner : {&v.top_left, &v.top_right, &v.bottom_left}) {
      Float4 given = *corner;
      for (float& x : given) x = sem::LoadColor(x, shader.model);
      if (!SameBits(known, given))
        return fail("DrawInputs::colors[" + std::to_string(i) + "]", "known_colors");
    }
  }
  for (size_t i = 0; i < kNumTexcoords; ++i) {
    if (!shader.known_texcoords[i]) continue;
    const Varying v = in.texcoords[i].value_or(kDefaultTexcoord);
    for (const Float4* corner : {&v.top_left, &v.top_right, &v.bottom_left})
      if (!SameBits(*shader.known_texcoords[i], *corner))
        return fail("DrawInputs::texcoords[" + std::to_string(i) + "]", "known_texcoords");
  }
  for (size_t s = 0; s < kNumStages; ++s) {
    const std::optional<KnownStage>& k = shader.known_stages[s];
    if (!k) continue;
    const StageBinding& b = in.stages[s];
    const std::string where = "DrawInputs::stages[" + std::to_string(s) + "]";
    if (!b.texture) return fail(where + " (no texture)", "known_stages");
    if (b.texture->format != k->format || b.filter != k->filter || b.address != k->address ||
        !SameBits(b.border, k->border))
      return fail(where, "known_stages");
  }
  return true;
}

RunResult Fail(RunStatus status, std::string error) {
  RunResult r;
  r.status = status;
  r.error = std::move(error);
  return r;
}

// Runs a draw through api::Guard: running out of memory is a request too large for this
// process (kInvalidInput); any other exception is an internal failure (kDeviceError).
template <typename Body>
RunResult GuardRun(const char* action, Body&& body) noexcept {
  return api::Guard([action] { return std::string(action); }, body,
                    [](api::Failure f) {
                      return Fail(
                          f.out_of_memory ? RunStatus::kInvalidInput : RunStatus::kDeviceError,
                          std::move(f.sentence));
                    },
                    [] {
                      RunResult r;
                      r.status = RunStatus::kInvalidInput;
                      return r;
                    });
}

RunResult RunReferenceUnguarded(const Shader& shader, const DrawInputs& in,
                                const ReferenceOptions& options);
DeviceResult CreateDeviceUnguarded(const DeviceOptions& options);
RunResult RunVulkanUnguarded(Device& device, const Shader& shader, const DrawInputs& in,
                             const VulkanOptions& options);

}  // namespace

std::string_view RunStatusName(RunStatus status) noexcept {
  switch (status) {
    case RunStatus::kOk:
      return "ok";
    case RunStatus::kInvalidInput:
      return "invalid-input";
    case RunStatus::kNoDevice:
      return "no-device";
    case RunStatus::kDeviceError:
      return "device-error";
    case RunStatus::kFailed:
      return "failed";
  }
  return "failed";
}

std::array<uint8_t, 4> Frame::Rgba8At(int x, int y) const noexcept {
  std::array<uint8_t, 4> v{};
  if (x < 0 || y < 0 || x >= width || y >= height) return v;
  size_t p = (size_t(y) * size_t(width) + size_t(x)) * 4;
  if (p + 4 > rgba8.size()) return v;
  for (size_t c = 0; c < 4; ++c) v[c] = rgba8[p + c];
  return v;
}

bool Frame::DiscardedAt(int x, int y) const noexcept {
  if (x < 0 || y < 0 || x >= width || y >= height) return false;
  size_t p = size_t(y) * size_t(width) + size_t(x);
  return p < discarded.size() && discarded[p] != 0;
}

namespace api {

RunStatus RunStatusOf(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kNoDevice:
      return RunStatus::kNoDevice;
    case ErrorKind::kInvalidRequest:
    case ErrorKind::kInvalidInput:
    case ErrorKind::kLimit:
      return RunStatus::kInvalidInput;
    case ErrorKind::kUnsupported:
    case ErrorKind::kShaderCompile:
    case ErrorKind::kVulkan:
    case ErrorKind::kIo:
    case ErrorKind::kInternal:
      return RunStatus::kDeviceError;
  }
  return RunStatus::kDeviceError;
}

bool MakeStages(const Shader& shader, const DrawInputs& inputs, tex::StageArray* stages,
                std::string* error) {
  scene::ShaderUse use = scene::FindShaderUse(shader.program);
  for (int s = 0; s < kNumStages; ++s) {
    const StageBinding& b = inputs.stages[size_t(s)];
    tex::StageState& st = (*stages)[size_t(s)];
    st = {};
    st.sampler = ToSampler(b.filter, b.address, b.border);
    st.bumpenv = b.bumpenv;
    st.lscale = b.lscale;
    st.loffset = b.loffset;
    st.projected = shader.variant.projected[size_t(s)];
    if (!b.texture) continue;
    const TextureImage& img = *b.texture;
    const std::string where = "texture stage " + std::to_string(s);
    if (use.sampled[size_t(s)] && img.type != shader.variant.type[size_t(s)]) {
      *error = where + " holds a " + std::string(TextureTypeName(img.type)) +
               " texture but the shader was compiled for " +
               std::string(ps1x::TextureTypeName(shader.variant.type[size_t(s)])) +
               " (set CompileOptions::texture_types)";
      return false;
    }
    auto format = tex::TexelFormat(img.format);
    int n = tex::ComponentCount(format);
    for (size_t i = 0; i < img.codes.size(); ++i) {
      tex::CodeRange range = tex::ComponentRange(format, int(i % size_t(n)));
      double c = img.codes[i];
      if (!std::isfinite(c) || c < range.min || c > range.max) {
        *error = where + ": texel code " + std::to_string(c) + " (component " +
                 std::to_string(i % size_t(n)) + " of texel " + std::to_string(i / size_t(n)) +
                 ") is outside the format's range";
        return false;
      }
    }
    std::optional<tex::Texture> t =
        tex::MakeTexture(img.type, img.width, img.height, img.depth, format, img.codes);
    if (!t) {
      *error = where + ": the size " + std::to_string(img.width) + "x" +
               std::to_string(img.height) + "x" + std::to_string(img.depth) +
               " does not fit the type or the number of texel codes";
      return false;
    }
    st.texture = std::make_shared<const tex::Texture>(std::move(*t));
  }
  return true;
}

Frame ToFrame(interp::Output&& out) {
  Frame f;
  f.width = out.width;
  f.height = out.height;
  f.rgba8.reserve(out.rgba8.size() * 4);
  for (const auto& px : out.rgba8) f.rgba8.insert(f.rgba8.end(), px.begin(), px.end());
  f.color = std::move(out.color);
  f.discarded = std::move(out.discarded);
  if (out.depth_written) f.depth = std::move(out.depth);
  return f;
}

std::string DeviceName(const vulkan::Context& context) {
  const vulkan::DeviceInfo& info = context.info();
  return info.driver_name.empty() ? info.name : info.name + " (" + info.driver_name + ")";
}

}  // namespace api

RunResult RunReference(const Shader& shader, const DrawInputs& in,
                       const ReferenceOptions& options) noexcept {
  return GuardRun("running the shader on the reference interpreter",
                  [&] { return RunReferenceUnguarded(shader, in, options); });
}

namespace {

RunResult RunReferenceUnguarded(const Shader& shader, const DrawInputs& in,
                                const ReferenceOptions& options) {
  std::string error;
  if (!CheckSize(in, &error)) return Fail(RunStatus::kInvalidInput, error);
  interp::Inputs inputs;
  inputs.width = in.width;
  inputs.height = in.height;
  for (size_t i = 0; i < kNumColors; ++i)
    Fill(in.colors[i].value_or(kDefaultColors[i]), &inputs.colors[i]);
  for (size_t i = 0; i < kNumTexcoords; ++i)
    Fill(in.texcoords[i].value_or(kDefaultTexcoord), &inputs.texcoords[i]);
  inputs.constants = in.constants;
  inputs.clear = in.clear;
  if (!api::MakeStages(shader, in, &inputs.stages, &error))
    return Fail(RunStatus::kInvalidInput, error);
  if (!CheckPostInputs(shader, in, &error)) return Fail(RunStatus::kInvalidInput, error);
  if (!CheckKnownConstants(shader, in, &error) || !CheckKnownFacts(shader, in, &error))
    return Fail(RunStatus::kInvalidInput, error);
  inputs.post = shader.post;
  inputs.post_values = PostValuesOf(in);
  if (in.fog) Fill(*in.fog, &inputs.fog);

  interp::Options run_options;
  run_options.threads = options.threads;
  interp::Output out;
  error = interp::Run(shader.program, shader.model, inputs, &out, run_options);
  if (!error.empty()) return Fail(RunStatus::kInvalidInput, error);

  RunResult r;
  r.device = "reference";
  r.frame = api::ToFrame(std::move(out));
  return r;
}

}  // namespace

Device::~Device() = default;

DeviceResult CreateDevice(const DeviceOptions& options) noexcept {
  return api::Guard([] { return std::string("creating a Vulkan device"); },
                    [&] { return CreateDeviceUnguarded(options); },
                    [](api::Failure f) {
                      DeviceResult r;
                      r.status =
                          f.out_of_memory ? RunStatus::kInvalidInput : RunStatus::kDeviceError;
                      r.error = std::move(f.sentence);
                      return r;
                    },
                    [] {
                      DeviceResult r;
                      r.status = RunStatus::kDeviceError;
                      return r;
                    });
}

namespace {

DeviceResult CreateDeviceUnguarded(const DeviceOptions& options) {
  DeviceResult r;
  vulkan::ContextOptions context_options;
  context_options.validation = options.validation;
  context_options.device_index = options.device_index;
  if (!options.selection.empty()) {
    if (Status parsed = vulkan::ParseDeviceSelection(options.selection, &context_options);
        !parsed) {
      r.status = RunStatus::kInvalidInput;
      r.error = parsed.error().message;
      return r;
    }
  }
  auto created = vulkan::Context::Create(context_options);
  if (!created) {
    r.status = api::RunStatusOf(created.error().kind);
    r.error = created.error().message;
    return r;
  }
  r.device.reset(new Device);
  r.device->context = std::move(created.value());
  return r;
}

}  // namespace

void DeviceDeleter::operator()(Device* device) const noexcept {
  delete device;
}

DevicePtr WrapDevice(const VulkanHandles& h) noexcept {
  if (h.instance == VK_NULL_HANDLE || h.physical_device == VK_NULL_HANDLE ||
      h.device == VK_NULL_HANDLE || h.queue == VK_NULL_HANDLE)
    return nullptr;
  // Out of memory (or any exception): no device, as for a null handle.
  auto none = [] { return DevicePtr(); };
  return api::Guard([] { return std::string("wrapping a Vulkan device"); },
                    [&] {
                      DevicePtr device(new Device);
                      device->context = vulkan::Context::Wrap(h.instance, h.physical_device,
                                                              h.device, h.queue_family, h.queue);
                      return device;
                    },
                    [&](api::Failure) { return none(); }, none);
}

VulkanHandles HandlesOf(const Device& device) noexcept {
  VulkanHandles h;
  if (!device.context) return h;
  h.instance = device.context->instance();
  h.physical_device = device.context->physical_device();
  h.device = device.context->device();
  h.queue_family = device.context->queue_family();
  h.queue = device.context->queue();
  return h;
}

DeviceDescription DescribeDevice(const Device& device) noexcept {
  // Out of memory copying the names: an empty description.
  auto empty = [] { return DeviceDescription(); };
  return api::Guard([] { return std::string("describing the device"); },
                    [&] {
                      DeviceDescription d;
                      if (!device.context) return d;
                      const vulkan::DeviceInfo& info = device.context->info();
                      d.name = info.name;
                      d.driver = info.driver_name;
                      d.api_version = info.api_version;
                      d.validation = device.context->validation_enabled();
                      d.validation_errors = device.context->validation_errors();
                      d.validation_warnings = device.context->validation_warnings();
                      d.listing = api::ToPublic(vulkan::ListingOf(info));
                      d.summary = vulkan::DescribeDevice(vulkan::ListingOf(info));
                      return d;
                    },
                    [&](api::Failure) { return empty(); }, empty);
}

RunResult RunVulkan(Device& device, const Shader& shader, const DrawInputs& in,
                    const VulkanOptions& options) noexcept {
  return GuardRun("drawing on the Vulkan device",
                  [&] { return RunVulkanUnguarded(device, shader, in, options); });
}

namespace {

RunResult RunVulkanUnguarded(Device& device, const Shader& shader, const DrawInputs& in,
                             const VulkanOptions& options) {
  std::string error;
  std::lock_guard<std::mutex> lock(device.mutex);
  if (!device.context) return Fail(RunStatus::kNoDevice, "the device has been destroyed");
  if (!shader.reflection || shader.spirv.empty())
    return Fail(RunStatus::kInvalidInput,
                "the shader was compiled without SPIR-V (set CompileOptions::emit_spirv)");
  if (!CheckSize(in, &error)) return Fail(RunStatus::kInvalidInput, error);
  vulkan::ShaderBindings bindings;
  for (size_t i = 0; i < kNumColors; ++i)
    bindings.colors[i] = ToGradient(in.colors[i].value_or(kDefaultColors[i]));
  for (size_t i = 0; i < kNumTexcoords; ++i)
    bindings.texcoords[i] = ToGradient(in.texcoords[i].value_or(kDefaultTexcoord));
  bindings.constants = in.constants;
  if (!api::MakeStages(shader, in, &bindings.stages, &error))
    return Fail(RunStatus::kInvalidInput, error);
  if (!CheckPostInputs(shader, in, &error)) return Fail(RunStatus::kInvalidInput, error);
  if (!CheckKnownConstants(shader, in, &error) || !CheckKnownFacts(shader, in, &error))
    return Fail(RunStatus::kInvalidInput, error);
  bindings.post = PostValuesOf(in);
  if (in.fog) bindings.fog = ToGradient(*in.fog);
  BindUnboundStages(*shader.reflection, &bindings.stages);
  auto request = vulkan::MakeDrawRequest(*shader.reflection, shader.spirv, bindings,
                                         uint32_t(in.width), uint32_t(in.height));
  if (!request) return Fail(api::RunStatusOf(request.error().kind), request.error().message);
  request->clear_color = in.clear;
  request->repeat = options.repeat;
  auto drawn = vulkan::Draw(*device.context, *request);
  if (!drawn) return Fail(api::RunStatusOf(drawn.error().kind), "vulkan: " + drawn.error().message);

  vulkan::DrawResult& d = *drawn;
  RunResult r;
  r.device = api::DeviceName(*device.context);
  r.frame.width = int(d.width);
  r.frame.height = int(d.height);
  r.frame.rgba8 = std::move(d.rgba8);
  r.frame.discarded = std::move(d.discarded);
  r.frame.depth = std::move(d.depth);
  r.notes = std::move(d.notes);
  if (d.timing)
    r.timing = Timing{d.timing->median_ms, d.timing->min_ms, d.timing->max_ms, d.timing->runs,
                      d.timing->samples_ms};
  return r;
}

}  // namespace

}  // namespace ps1x

// The public enumerations are declared in the interpreter's order.
static_assert(int(ps1x::TexelFormat::kRgba32f) == int(ps1x::tex::TexelFormat::kRgba32f));
static_assert(int(ps1x::TexelFormat::kL6v5u5) == int(ps1x::tex::TexelFormat::kL6v5u5));
static_assert(int(ps1x::AddressMode::kBorder) == int(ps1x::tex::AddressMode::kBorder));
