// `ps1x run --backend vulkan`: the scene's shader is translated to GLSL for the run's
// numeric model and sampler variant, compiled to SPIR-V in process, and drawn on a headless
// Vulkan device (one per process, created on first use).
#include "runtime/cli/run_vulkan.h"

#include <memory>
#include <optional>

#include "backend/glsl/writer.h"
#include "backend/spirv/compiler.h"
#include "runtime/cli/commands.h"
#include "runtime/vulkan/context.h"
#include "runtime/vulkan/draw.h"
#include "runtime/vulkan/reflection_request.h"

namespace ps1x::cli {
namespace {

backend::TextureType ToBackend(interp::TextureType t) {
  switch (t) {
    case interp::TextureType::k1D:
      return backend::TextureType::k1d;
    case interp::TextureType::k2D:
      return backend::TextureType::k2d;
    case interp::TextureType::k3D:
      return backend::TextureType::k3d;
    case interp::TextureType::kCube:
      return backend::TextureType::kCube;
  }
  return backend::TextureType::k2d;
}

vulkan::InputGradient Gradient(const scene::Input& in) {
  return {in.top_left, in.top_right, in.bottom_left};
}

vulkan::InputGradient ConstantGradient(const vulkan::Float4& v) {
  return {v, v, v};
}

/// Scenes with geometry: the request draws the scene's mesh, each varying taking the mesh's
/// per-vertex values of its register where the geometry has an output for it.
void AttachMesh(const scene::LoadedScene& ls, vulkan::DrawRequest* request) {
  if (!ls.mesh) return;
  vulkan::Mesh m;
  m.positions.assign(ls.mesh->clip.begin(), ls.mesh->clip.end());
  m.indices = ls.mesh->indices;
  for (const vulkan::Varying& v : request->varyings) {
    int reg = -1;
    if (v.name.size() == 2 && v.name[0] == 'v') reg = v.name[1] - '0';
    if (v.name.size() == 2 && v.name[0] == 't') reg = 2 + (v.name[1] - '0');
    std::vector<vulkan::Float4> values;
    if (reg >= 0 && reg < 8)
      values.assign(ls.mesh->attributes[size_t(reg)].begin(),
                    ls.mesh->attributes[size_t(reg)].end());
    m.varyings.push_back(std::move(values));
  }
  request->mesh = std::move(m);
}

std::unique_ptr<vulkan::Context>& ContextSlot() {
  static std::unique_ptr<vulkan::Context> context;
  return context;
}

/// The process's device, created on the first draw (later runs of other profiles reuse it).
vulkan::Result<vulkan::Context*> SharedContext() {
  std::unique_ptr<vulkan::Context>& context = ContextSlot();
  static std::optional<vulkan::Error> failure;
  if (!context && !failure) {
    auto created = vulkan::Context::Create({});
    if (created)
      context = std::move(created.value());
    else
      failure = created.error();
  }
  if (failure) return *failure;
  return context.get();
}

}  // namespace

std::string VulkanDeviceDescription() {
  const std::unique_ptr<vulkan::Context>& context = ContextSlot();
  if (!context) return "";
  const vulkan::DeviceInfo& info = context->info();
  return info.driver_name.empty() ? info.name : info.name + " (" + info.driver_name + ")";
}

int RunSceneOnVulkan(const scene::LoadedScene& ls, const NumericModel& model, int repeat,
                     interp::Output* out, std::vector<double>* times_ms, std::string* error,
                     std::vector<uint8_t>* covered) {
  const scene::Scene& sc = ls.scene;
  glsl::Options options;
  options.model = model;
  for (int s = 0; s < interp::kMaxStages; ++s) {
    if (ls.stages[s].texture) options.variant.type[s] = ToBackend(ls.stages[s].texture->type);
    options.variant.projected[s] = uint8_t(ls.stages[s].projected);
  }
  Diagnostics diags;
  std::optional<glsl::Output> generated = glsl::Generate(ls.program, options, diags);
  std::optional<std::vector<uint32_t>> words;
  if (generated)
    words = spirv::CompileFragment(generated->glsl, {}, diags, ls.program.version_span);
  if (!words) {
    *error = "the shader cannot be translated for Vulkan:\n" + diags.Format(*ls.shader_file);
    return kExitInvalidInput;
  }

  // Inputs the scene leaves out take the interpreter's defaults (Direct3D's): v0 (1, 1, 1, 1),
  // v1 (0, 0, 0, 0), texture coordinates (0, 0, 0, 1).
  vulkan::ShaderBindings bindings;
  for (int i = 0; i < 2; ++i) {
    auto it = sc.colors.find(i);
    bindings.colors[i] =
        it != sc.colors.end()
            ? Gradient(it->second)
            : ConstantGradient(i == 0 ? vulkan::Float4{1, 1, 1, 1} : vulkan::Float4{0, 0, 0, 0});
  }
  for (int i = 0; i < 6; ++i) {
    auto it = sc.texcoords.find(i);
    bindings.texcoords[i] =
        it != sc.texcoords.end() ? Gradient(it->second) : ConstantGradient({0, 0, 0, 1});
  }
  for (const auto& [index, value] : sc.constants)
    if (index >= 0 && index < 8) bindings.constants[index] = value;
  bindings.stages = ls.stages;

  auto request = vulkan::MakeDrawRequest(generated->reflection, std::move(*words), bindings,
                                         uint32_t(sc.width), uint32_t(sc.height));
  if (!request) {
    *error = request.error().message;
    return kExitInvalidInput;
  }
  request->clear_color = sc.clear;
  request->repeat = uint32_t(repeat < 1 ? 1 : repeat);
  AttachMesh(ls, &*request);

  auto ctx = SharedContext();
  if (!ctx) {
    *error = ctx.error().message;
    return ctx.error().kind == vulkan::ErrorKind::kNoDevice ? kExitNoDevice : kExitInvalidInput;
  }
  auto drawn = vulkan::Draw(**ctx, *request);
  if (!drawn) {
    *error = "vulkan: " + drawn.error().message;
    return drawn.error().kind == vulkan::ErrorKind::kNoDevice ? kExitNoDevice : kExitInvalidInput;
  }
  const vulkan::DrawResult& r = *drawn;
  const size_t pixels = size_t(r.width) * r.height;
  out->width = int(r.width);
  out->height = int(r.height);
  out->rgba8.resize(pixels);
  out->color.resize(pixels);
  out->discarded.assign(pixels, 0);
  for (size_t p = 0; p < pixels; ++p) {
    for (int c = 0; c < 4; ++c) {
      out->rgba8[p][c] = r.rgba8[p * 4 + c];
      // The render target holds only the UNORM value; r0 itself is not read back.
      out->color[p][c] = float(r.rgba8[p * 4 + c]) / 255.0f;
    }
    if (!r.discarded.empty()) out->discarded[p] = r.discarded[p];
  }
  out->depth_written = generated->reflection.writes_depth;
  out->depth = r.depth;
  if (times_ms != nullptr && r.timing) *times_ms = r.timing->samples_ms;
  if (covered != nullptr) *covered = r.covered;
  return kExitOk;
}

}  // namespace ps1x::cli
