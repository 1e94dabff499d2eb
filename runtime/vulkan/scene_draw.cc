#include "runtime/vulkan/scene_draw.h"

#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "backend/spirv/compiler.h"
#include "runtime/interpreter/interpreter.h"
#include "runtime/texture/fetch_range.h"
#include "runtime/vulkan/reflection_request.h"

namespace ps1x::vulkan {
namespace {

struct SceneDrawRequest {
  DrawRequest request;
  bool writes_depth = false;
};

std::unique_ptr<Context>& ProcessContextSlot() {
  static std::unique_ptr<Context> context;
  return context;
}

GlslPatch& GlslPatchSlot() {
  static GlslPatch patch;
  return patch;
}

std::string& ProcessDeviceSlot() {
  static std::string selection;
  return selection;
}

InputGradient Gradient(const scene::Input& in) {
  return {in.top_left, in.top_right, in.bottom_left};
}

InputGradient Constant(const Float4& v) {
  return {v, v, v};
}

/// Scenes with geometry: the request draws the scene's mesh, each varying taking the mesh's
/// per-vertex values of its register where the geometry has an output for it.
void AttachMesh(const scene::LoadedScene& ls, DrawRequest* request) {
  if (!ls.mesh) return;
  Mesh m;
  m.positions.assign(ls.mesh->clip.begin(), ls.mesh->clip.end());
  m.indices = ls.mesh->indices;
  for (const Varying& v : request->varyings) {
    int reg = -1;
    if (v.name.size() == 2 && v.name[0] == 'v') reg = v.name[1] - '0';
    if (v.name.size() == 2 && v.name[0] == 't') reg = 2 + (v.name[1] - '0');
    std::vector<Float4> values;
    if (reg >= 0 && reg < 8)
      values.assign(ls.mesh->attributes[size_t(reg)].begin(),
                    ls.mesh->attributes[size_t(reg)].end());
    m.varyings.push_back(std::move(values));
  }
  request->mesh = std::move(m);
}

// The draw of `ls` under `model` with `stages` (the scene's own, or replacements such as
// point-sampled ones). Fails when the shader cannot be translated or the request is invalid.
Result<SceneDrawRequest> MakeSceneDrawRequest(const scene::LoadedScene& ls,
                                              const NumericModel& model,
                                              const tex::StageArray& stages,
                                              const std::optional<glsl::TraceOptions>& trace) {
  const scene::Scene& sc = ls.scene;
  glsl::Options options;
  options.model = model;
  for (size_t s = 0; s < size_t(tex::kMaxStages); ++s) {
    if (stages[s].texture) options.variant.type[s] = stages[s].texture->type;
    options.variant.projected[s] = uint8_t(stages[s].projected);
  }
  options.trace = trace;
  options.post = ls.scene.post;
  // The scene states every c# (those it leaves out are 0): the shader is specialized on them.
  for (size_t i = 0; i < 8; ++i) options.constants[i] = std::array<float, 4>{};
  for (const auto& [index, value] : sc.constants)
    if (index >= 0 && index < 8) options.constants[size_t(index)] = value;
  // So are the inputs that hold one value over the draw (compiled in, bound as no varying)
  // and what the stages' textures can return (docs/value-analysis.md "Facts of a draw").
  options.facts = interp::KnownInputs(ls.MakeInputs());
  tex::SetFetchFacts(stages, model, &options.facts);
  Diagnostics diags;
  std::optional<glsl::Output> generated = glsl::Generate(ls.program, options, diags);
  std::optional<std::vector<uint32_t>> words;
  if (generated && GlslPatchSlot()) generated->glsl = GlslPatchSlot()(generated->glsl);
  if (generated)
    words = spirv::CompileFragment(generated->glsl, {}, diags, ls.program.version_span);
  if (!words) {
    return Error{ErrorKind::kInvalidRequest,
                 "the shader cannot be translated for Vulkan:\n" +
                     (ls.shader_file ? diags.Format(*ls.shader_file) : std::string())};
  }

  // Inputs the scene leaves out take the interpreter's (Direct3D's) defaults: v0 (1, 1, 1, 1),
  // v1 (0, 0, 0, 0), texture coordinates (0, 0, 0, 1).
  ShaderBindings bindings;
  for (int i = 0; i < 2; ++i) {
    auto it = sc.colors.find(i);
    bindings.colors[size_t(i)] = it != sc.colors.end()
                                     ? Gradient(it->second)
                                     : Constant(i == 0 ? Float4{1, 1, 1, 1} : Float4{0, 0, 0, 0});
  }
  for (int i = 0; i < 6; ++i) {
    auto it = sc.texcoords.find(i);
    bindings.texcoords[size_t(i)] =
        it != sc.texcoords.end() ? Gradient(it->second) : Constant({0, 0, 0, 1});
  }
  for (const auto& [index, value] : sc.constants)
    if (index >= 0 && index < 8) bindings.constants[size_t(index)] = value;
  bindings.stages = stages;
  bindings.post = sc.post_values;
  if (sc.fog_input) bindings.fog = Gradient(*sc.fog_input);

  auto request = MakeDrawRequest(generated->reflection, std::move(*words), bindings,
                                 uint32_t(sc.width), uint32_t(sc.height));
  if (!request) return request.error();
  request->clear_color = sc.clear;
  AttachMesh(ls, &*request);
  return SceneDrawRequest{std::move(*request), generated->reflection.writes_depth};
}

}  // namespace

Result<SceneDrawn> DrawScene(Context& context, const scene::LoadedScene& ls,
                             const NumericModel& model, const SceneDrawOptions& options) {
  Result<SceneDrawRequest> request =
      MakeSceneDrawRequest(ls, model, options.stages ? *options.stages : ls.stages, options.trace);
  if (!request) return Error{ErrorKind::kInvalidRequest, request.error().message};
  request->request.capture_inputs = options.capture_inputs;
  request->request.repeat = options.repeat;
  Result<DrawResult> drawn = Draw(context, request->request);
  if (!drawn) return Error{drawn.error().kind, "vulkan: " + drawn.error().message};
  DrawResult& r = *drawn;
  SceneDrawn out;
  out.frame.width = r.width;
  out.frame.height = r.height;
  out.frame.rgba8 = std::move(r.rgba8);
  out.frame.discarded = std::move(r.discarded);
  out.frame.writes_depth = request->writes_depth;
  out.frame.depth = std::move(r.depth);
  out.covered = std::move(r.covered);
  out.inputs = std::move(r.inputs);
  out.storage = std::move(r.storage);
  out.timing = std::move(r.timing);
  out.notes = std::move(r.notes);
  return out;
}

Result<Context*> ProcessContext() {
  std::unique_ptr<Context>& context = ProcessContextSlot();
  static std::optional<Error> failure;
  if (!context && !failure) {
    ContextOptions options;
    std::string selection = ProcessDeviceSlot();
    if (selection.empty())
      if (const char* env = std::getenv("PS1X_DEVICE"); env != nullptr) selection = env;
    if (!selection.empty()) {
      if (Status parsed = ParseDeviceSelection(selection, &options); !parsed) {
        failure = Error{ErrorKind::kNoDevice, parsed.error().message};
        return *failure;
      }
    }
    auto created = Context::Create(options);
    if (created)
      context = std::move(created.value());
    else
      failure = created.error();
  }
  if (failure) return *failure;
  return context.get();
}

Status ParseDeviceSelection(const std::string& text, ContextOptions* options) {
  if (text.empty() || text.find_first_not_of(" \t") == std::string::npos) {
    return Error{ErrorKind::kInvalidInput,
                 "the device selection is empty; give an index or a name from 'ps1x devices'"};
  }
  if (text.find_first_not_of("0123456789") == std::string::npos) {
    if (text.size() > 9) {
      return Error{ErrorKind::kInvalidInput,
                   "device index '" + text + "' is out of range; 'ps1x devices' lists the devices"};
    }
    options->device_index = uint32_t(std::stoul(text));
  } else {
    options->device_name = text;
  }
  return {};
}

void SetGlslPatchForTesting(GlslPatch patch) {
  GlslPatchSlot() = std::move(patch);
}

void SelectProcessDevice(const std::string& selection) {
  ProcessDeviceSlot() = selection;
}

const Context* ProcessContextIfCreated() {
  return ProcessContextSlot().get();
}

}  // namespace ps1x::vulkan
