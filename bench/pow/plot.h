// The error/cost plot of the x^n methods as an SVG file: one panel per exponent, instruction
// slots across, the maximal |error| up (log scale), filled markers for `fixed8` on the
// reference interpreter, hollow ones for ideal math.
#pragma once

#include <string>
#include <vector>

namespace ps1x::bench {

enum class MethodKind { kGlslPow, kChapter, kSuccessive, kLut8, kLut16 };

struct PlotPoint {
  double n = 0;
  MethodKind kind = MethodKind::kChapter;
  int m = 0;      ///< chapter: the power m (labelled)
  int slots = 0;  ///< arithmetic + texture
  double ideal_error = 0;
  double fixed8_error = 0;
};

/// Writes the plot to `path`; on failure returns false and sets `error`.
bool WritePlot(const std::string& path, const std::vector<double>& exponents,
               const std::vector<PlotPoint>& points, const std::string& subtitle,
               std::string* error);

}  // namespace ps1x::bench
