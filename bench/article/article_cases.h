// The ShaderX chapter's shaders (testdata/article/): for each scene, the ideal image computed
// in double precision with the exact function (x^n, the exact smooth conditional, the exact
// lighting) from the scene's own inputs, and the largest error a correct ps.1.x program may
// show against it under a numeric model.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "frontend/semantics/numeric_model.h"
#include "runtime/scene/scene_loader.h"

namespace ps1x::article {

/// The scenes of testdata/article, by file stem.
std::vector<std::string> CaseNames();

/// The ideal RGB value of every pixel (row-major, row 0 first), each channel in [0, 1].
/// Returns nullopt for a scene stem that is not an article case.
std::optional<std::vector<std::array<double, 3>>> IdealImage(const std::string& name,
                                                             const scene::LoadedScene& scene);

/// The largest |output / 255 - ideal| over the RGB channels that the program may show under
/// `model`: the fit's max_error plus the quantization allowance derived in article_cases.cc.
/// Returns nullopt for an unknown stem.
std::optional<double> Allowance(const std::string& name, const scene::LoadedScene& scene,
                                const NumericModel& model);

/// The real-number shader constants A' and B' of the fit (n, m) under the all-_x4 table of
/// m = 4 (K^(1/4) = 8 sqrt(2)), as the scenes' c0 and c1 hold them.
std::array<double, 2> ChapterConstants(double n);

}  // namespace ps1x::article
