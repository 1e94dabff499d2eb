#include "runtime/compare/vulkan_runner.h"

#include <memory>
#include <optional>
#include <utility>

#include "backend/glsl/writer.h"
#include "backend/spirv/compiler.h"
#include "runtime/vulkan/context.h"
#include "runtime/vulkan/draw.h"
#include "runtime/vulkan/reflection_request.h"

namespace ps1x::compare {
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

vulkan::InputGradient Constant(const vulkan::Float4& v) {
  return {v, v, v};
}

vulkan::Result<vulkan::Context*> SharedContext() {
  static std::unique_ptr<vulkan::Context> context;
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

GpuStatus Fail(const vulkan::Error& e, std::string* error) {
  *error = "vulkan: " + e.message;
  return e.kind == vulkan::ErrorKind::kNoDevice ? GpuStatus::kNoDevice : GpuStatus::kInvalidInput;
}

GpuStatus Run(const GpuRequest& req, GpuRun* out, std::string* error) {
  const scene::LoadedScene& ls = *req.scene;
  const scene::Scene& sc = ls.scene;
  glsl::Options options;
  options.model = *req.model;
  for (int s = 0; s < interp::kMaxStages; ++s) {
    if (req.stages[size_t(s)].texture)
      options.variant.type[size_t(s)] = ToBackend(req.stages[size_t(s)].texture->type);
    options.variant.projected[size_t(s)] = uint8_t(req.stages[size_t(s)].projected);
  }
  if (req.trace) options.trace = glsl::TraceOptions{uint32_t(req.trace_x), uint32_t(req.trace_y)};
  Diagnostics diags;
  std::optional<glsl::Output> generated = glsl::Generate(ls.program, options, diags);
  std::optional<std::vector<uint32_t>> words;
  if (generated)
    words = spirv::CompileFragment(generated->glsl, {}, diags, ls.program.version_span);
  if (!words) {
    *error = "the shader cannot be translated for Vulkan:\n" +
             (ls.shader_file ? diags.Format(*ls.shader_file) : std::string());
    return GpuStatus::kInvalidInput;
  }

  // Inputs the scene leaves out take the interpreter's (Direct3D's) defaults.
  vulkan::ShaderBindings bindings;
  for (int i = 0; i < 2; ++i) {
    auto it = sc.colors.find(i);
    bindings.colors[size_t(i)] =
        it != sc.colors.end()
            ? Gradient(it->second)
            : Constant(i == 0 ? vulkan::Float4{1, 1, 1, 1} : vulkan::Float4{0, 0, 0, 0});
  }
  for (int i = 0; i < 6; ++i) {
    auto it = sc.texcoords.find(i);
    bindings.texcoords[size_t(i)] =
        it != sc.texcoords.end() ? Gradient(it->second) : Constant({0, 0, 0, 1});
  }
  for (const auto& [index, value] : sc.constants)
    if (index >= 0 && index < 8) bindings.constants[size_t(index)] = value;
  bindings.stages = req.stages;

  auto request = vulkan::MakeDrawRequest(generated->reflection, std::move(*words), bindings,
                                         uint32_t(sc.width), uint32_t(sc.height));
  if (!request) {
    *error = request.error().message;
    return GpuStatus::kInvalidInput;
  }
  request->clear_color = sc.clear;
  request->capture_inputs = req.capture_inputs;
  AttachMesh(ls, &*request);

  auto ctx = SharedContext();
  if (!ctx) return Fail(ctx.error(), error);
  auto drawn = vulkan::Draw(**ctx, *request);
  if (!drawn) return Fail(drawn.error(), error);
  vulkan::DrawResult& r = *drawn;

  const size_t pixels = size_t(r.width) * r.height;
  interp::Output& f = out->frame;
  f.width = int(r.width);
  f.height = int(r.height);
  f.rgba8.resize(pixels);
  f.color.resize(pixels);
  f.discarded.assign(pixels, 0);
  for (size_t p = 0; p < pixels; ++p) {
    for (int c = 0; c < 4; ++c) {
      f.rgba8[p][size_t(c)] = r.rgba8[p * 4 + size_t(c)];
      f.color[p][size_t(c)] = float(r.rgba8[p * 4 + size_t(c)]) / 255.0f;
    }
    if (!r.discarded.empty()) f.discarded[p] = r.discarded[p];
  }
  f.depth_written = generated->reflection.writes_depth;
  f.depth = std::move(r.depth);
  out->inputs.clear();
  for (vulkan::CapturedInput& c : r.inputs) out->inputs.push_back({c.name, std::move(c.values)});
  const vulkan::DeviceInfo& info = (*ctx)->info();
  out->device = info.name;
  if (!info.driver_info.empty()) out->device += " (" + info.driver_info + ")";
  out->notes = std::move(r.notes);
  out->trace.reset();
  out->trace_error.clear();
  if (req.trace)
    out->trace = DecodeGpuTrace(r.storage, ls.program.instructions.size(), &out->trace_error);
  out->covered = std::move(r.covered);
  return GpuStatus::kOk;
}

}  // namespace

GpuRunner VulkanRunner() {
  return &Run;
}

}  // namespace ps1x::compare
