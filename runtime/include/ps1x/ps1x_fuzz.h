// ps1x differential testing: a fuzz campaign (`ps1x fuzz`, docs/fuzz.md) of random valid
// ps.1.0-1.4 programs with random scenes, each run on a Vulkan device and on the reference
// interpreter and compared pixel by pixel in every requested profile, with metamorphic
// variants in the profiles that clamp or quantize; every failing case is reduced to a small
// program and scene and written out with the divergence explanation `ps1x check` gives. The
// same seed gives the same programs on every machine. Part of the `runtime` component
// (ps1x::ps1x); the rules of <ps1x/ps1x_compile.h> hold here too.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ps1x_run.h"

namespace ps1x {

struct FuzzOptions {
  uint64_t count = 100;  ///< programs to generate and check, 1 to 10^8
  uint64_t seed = 1;     ///< program i of seed s is the same everywhere
  /// Profiles to check every program in (names or custom lists, NumericProfile); at least one.
  std::vector<std::string> precisions = {"fixed8", "fixed12", "clamp", "float"};
  /// Where every failing case (reduced: NAME.psh, NAME.json, NAME.txt) and every generator bug
  /// is written; empty: nowhere. Created when missing.
  std::string out_dir;
  int jobs = 1;             ///< worker threads, 1 to 64 (the device is used by one at a time)
  double time_limit_s = 0;  ///< start no program after this many seconds; 0: no limit
  int variants = 1;         ///< metamorphic variants per program (quantized profiles), 0 to 16
  bool reduce = true;       ///< reduce each failing case before writing it
  int reduce_budget = 300;  ///< checks one reduction may run, at least 1
  int min_version = 10;     ///< the versions generated, 10 (ps.1.0) to 14 (ps.1.4)
  int max_version = 14;
  int width = 8;  ///< the framebuffer of every scene, 1 to 256 each way
  int height = 8;
  int linear_percent = 0;  ///< percent of sampled stages filtered linearly (0 to 100)
  /// Progress lines: every 25 programs and one per failure or generator bug. Called from the
  /// worker threads, one call at a time; may be empty.
  std::function<void(const std::string&)> progress;
};

/// What a campaign found (the summary of docs/fuzz.md).
struct FuzzResult {
  /// kOk: every program agreed and the generator made no invalid program; kFailed: a mismatch,
  /// a variant failure or a generator bug; kNoDevice: no usable device (the campaign stopped at
  /// its first check); kInvalidInput: the options are wrong (`error` says which).
  RunStatus status = RunStatus::kOk;
  std::string error;              ///< one sentence when status is kNoDevice or kInvalidInput
  uint64_t programs = 0;          ///< programs generated and checked
  uint64_t mismatched = 0;        ///< programs that mismatched, summed over the profiles
  uint64_t variant_failures = 0;  ///< failing metamorphic variants, summed over the profiles
  uint64_t generator_bugs = 0;    ///< generated programs the validator rejected
  uint64_t scene_errors = 0;      ///< generated scenes that could not run
  double elapsed_s = 0;           ///< rounded to 0.01 s
  double programs_per_s = 0;      ///< rounded to 0.01
  bool time_limit_reached = false;
  std::string device;  ///< the device's name and driver, as check results give it
  /// The summary object of `ps1x fuzz` (without "device_info"), as JSON text: the profiles,
  /// versions, instruction counts, each failure (index, profile, kind, the files written) and
  /// the generator bugs' messages.
  std::string summary_json;

  bool passed() const { return status == RunStatus::kOk; }
};

/// Runs a campaign on `device` (serialized: one check at a time). Null means there is no usable
/// device: the campaign then stops at its first check with kNoDevice, as it does when the
/// device cannot draw (use CreateDevice or WrapDevice for one).
PS1X_API FuzzResult RunFuzzCampaign(const FuzzOptions& options, Device* device) noexcept;

}  // namespace ps1x
