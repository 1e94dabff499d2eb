// Results of cross-checks as JSON (`ps1x check --json`), as text lines, and as an HTML report
// directory (`--report DIR`): per scene and profile the reference image, the GPU image and
// the diff heat map as PNG files, and an index.html showing them side by side with the numbers.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "frontend/support/result.h"
#include "runtime/compare/cross_check.h"

namespace ps1x::compare {

/// One cross-check as a JSON object:
///   {"scene", "precision", "device", "shader", "size": [W, H], "pixels", "mismatched",
///    "differing", "max_abs_diff_8bit", "tolerance_8bit", "passed",
///    "discard_mismatches", "depth_mismatches", "max_abs_diff_depth",
///    "histogram": {"0": n, "1": n, ...}   (channel values per difference, nonzero entries),
///    "classification": {"arithmetic", "filtering", "rasterization"},
///    "inputs": [{"name", "differing", "max_abs_diff", "max_ulps"}],
///    "first_mismatch": null | {"pixel": [x, y], "reference": [r, g, b, a], "gpu": [...],
///        "reference_rgba": [...], "reference_discarded", "gpu_discarded",
///        "reference_depth", "gpu_depth", "kind", "divergence",
///        "reference_trace": [{"index", "line", "instruction", "dst", "value"}],
///        "first_divergence": null | {"where": "inputs" | "instruction" | "output", "what",
///            "reference", "gpu", and for an instruction "index", "line", "instruction"},
///        "gpu_trace": [same shape as reference_trace; empty when not traced]},
///    "notes": [...]}
nlohmann::ordered_json CheckToJson(const CheckResult& r);

/// The one-line summary of a check, e.g.
/// `scenes/a.json: fixed8: 4096 pixels, 0 mismatched, max diff 0 (llvmpipe ...)`.
std::string SummaryLine(const CheckResult& r);

/// A multi-line description of a failed check: the first mismatching pixel with both values,
/// its classification, what is known about the divergence and the reference trace.
std::string FailureText(const CheckResult& r);

/// File names (inside the report folder) of one check's images.
struct ReportImages {
  std::string reference;  ///< "<n>-<scene stem>-<precision>-reference.png" (opaque RGB)
  std::string gpu;
  std::string diff;
  std::string reference_alpha;  ///< "...-reference-alpha.png": alpha as a grey image
  std::string gpu_alpha;
};
/// The names for check number `index` of a report.
ReportImages ReportImageNames(const CheckResult& r, size_t index);

/// The index.html text for `results` (images named by ReportImageNames).
std::string ReportHtml(const std::vector<CheckResult>& results);

/// How WriteReport treats a folder that already exists.
struct ReportWriteOptions {
  /// Replace a folder holding an earlier ps1x report. Without it such a folder is refused. A
  /// folder holding anything else (not empty, no ps1x index.html) is always refused.
  bool replace = false;
};

/// Whether `dir` can receive a report (missing, empty, or an earlier report with
/// options.replace). On refusal an error saying why.
Status CheckReportFolder(const std::string& dir, const ReportWriteOptions& options);

/// Writes every check's PNG files (colour, alpha, diff) and index.html into `dir`. The report
/// is built in a fresh folder beside `dir` and moved into place when complete, so `dir` always
/// holds one whole report: never a mix of two runs, never a half-written one. On failure an
/// error (nothing is left behind).
Status WriteReport(const std::string& dir, const std::vector<CheckResult>& results);
Status WriteReport(const std::string& dir, const std::vector<CheckResult>& results,
                   const ReportWriteOptions& options);

}  // namespace ps1x::compare
