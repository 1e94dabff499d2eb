// The definitions behind the opaque Scene and CheckDetails of <ps1x/ps1x_run.h>.
#pragma once

#include <string>

#include "ps1x/ps1x.h"
#include "runtime/compare/cross_check.h"
#include "runtime/scene/scene_loader.h"

namespace ps1x {

class Scene {
 public:
  std::string path;  ///< the name it was loaded under
  scene::LoadedScene loaded;
  std::string diagnostics;  ///< the load's warnings, repeated in each result
};

struct CheckDetails {
  compare::CheckResult result;
};

namespace api {

/// The scene loader's options for a public SceneLoadOptions (images through OpenImageIO,
/// within the pixel budget).
scene::LoadOptions ToLoadOptions(const SceneLoadOptions& options);

}  // namespace api
}  // namespace ps1x
