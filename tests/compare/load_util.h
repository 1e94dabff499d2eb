// Loading a scene text and resolving a numeric profile in the cross-check tests, each checked.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "frontend/semantics/numeric_model.h"
#include "runtime/scene/scene_loader.h"

namespace ps1x::compare::test_util {

/// The scene of a JSON text (named scene.json); an empty scene and a failure when it does not
/// load.
inline scene::LoadedScene Load(const std::string& text) {
  scene::LoadResult r = scene::LoadSceneText("scene.json", text);
  EXPECT_TRUE(r.scene) << r.messages;
  return r.scene ? std::move(*r.scene) : scene::LoadedScene{};
}

/// The numeric profile `name` for a version; the default model and a failure when it does not
/// resolve.
inline NumericModel Model(const std::string& name, int version = 11) {
  auto m = ResolveNumericModel(name, version);
  EXPECT_TRUE(m) << m.error().message;
  return m ? *m : NumericModel{};
}

}  // namespace ps1x::compare::test_util
