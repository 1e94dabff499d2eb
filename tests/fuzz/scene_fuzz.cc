#include "tests/fuzz/scene_fuzz.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "frontend/semantics/numeric_model.h"
#include "runtime/scene/scene_loader.h"

namespace ps1x::fuzz {

std::string CheckSceneInvariants(const std::string& name, const uint8_t* data, size_t size) {
  scene::LoadResult r =
      scene::LoadSceneText(name, std::string(reinterpret_cast<const char*>(data), size));
  if (r.errors > 0 && r.scene) return "a scene was returned together with errors";
  if (r.errors == 0 && !r.scene) return "no scene and no error:\n" + r.messages;
  if (r.errors > 0 && r.messages.find("error") == std::string::npos)
    return "errors were counted but none was formatted";
  if (!r.scene) return "";

  const scene::LoadedScene& ls = *r.scene;
  const int w = ls.scene.width, h = ls.scene.height;
  if (w < 1 || h < 1)
    return "a loaded scene has size " + std::to_string(w) + "x" + std::to_string(h);
  if (int64_t(w) * h > 4096) return "";
  for (const std::string& profile : scene::ScenePrecisions(ls.scene)) {
    Result<NumericModel> model = ResolveNumericModel(profile, ls.program.version.code());
    if (!model) return "a loaded scene lists a profile that does not resolve: " + profile;
    interp::Output out;
    if (Status rendered = scene::RenderReference(ls, *model, &out); !rendered)
      return "the reference could not render a loaded scene: " + rendered.error().message;
    if (out.width != w || out.height != h || out.rgba8.size() != size_t(w) * size_t(h))
      return "the rendered image does not have the scene's size";
    const std::vector<uint8_t>* covered = ls.mesh ? &ls.covered : nullptr;
    scene::CheckExpectations(ls.scene, out, profile, covered);
  }
  return "";
}

}  // namespace ps1x::fuzz
