// A fuzz campaign (`ps1x fuzz`): N generated cases, each cross-checked on the device against
// the reference in every requested profile, with metamorphic variants in the quantized ones;
// every failure is reduced and written out as a .psh, a scene and the divergence explanation.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "runtime/compare/cross_check.h"
#include "runtime/fuzz/generator.h"

namespace ps1x::fuzz {

struct CampaignOptions {
  uint64_t count = 100;
  uint64_t seed = 1;
  std::vector<std::string> profiles = {"fixed8", "fixed12", "clamp", "float"};
  std::string out_dir;      ///< where failing cases are written ("" = nowhere)
  int jobs = 1;             ///< worker threads (device calls are serialized)
  double time_limit_s = 0;  ///< stop starting new cases after this long (0 = no limit)
  int variants = 1;         ///< metamorphic variants per case, quantized profiles only
  bool reduce = true;
  int reduce_budget = 300;  ///< predicate evaluations per reduction
  GeneratorOptions generator;
  /// Progress lines (stderr in the CLI); may be empty.
  std::function<void(const std::string&)> progress;
};

/// One profile's cross-check of a scene text.
enum class Verdict { kPass, kFail, kInvalid, kNoDevice };
/// kPass or kFail with `result` filled; an error (ErrorKind::kNoDevice when there is no
/// device) when the scene cannot be checked.
Result<Verdict> CheckSceneText(const std::string& name, const nlohmann::ordered_json& scene,
                               const std::string& profile, const compare::GpuRunner& gpu,
                               compare::CheckResult* result);
/// The verdict a CheckSceneText result stands for: kNoDevice or kInvalid for its error.
Verdict VerdictOf(const Result<Verdict>& checked);

/// Whether a profile is held to bit-exact agreement (it clamps or quantizes), as the
/// cross-check's tolerance rule says; `float` allows one 8-bit unit.
bool QuantizedProfile(const std::string& profile, int version_code);

/// Runs the campaign; the JSON summary (docs/fuzz.md). `exit_code` receives 0 (no mismatch,
/// no generator bug), 3 (a mismatch or a generator bug) or 4 (no usable device).
nlohmann::ordered_json RunCampaign(const CampaignOptions& options, const compare::GpuRunner& gpu,
                                   int* exit_code);

}  // namespace ps1x::fuzz
