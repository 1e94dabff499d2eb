// Constants tuned to a precision model: the real-number A' = A/K^(1/m), B' = B/K^(1/m) are
// optimal for exact arithmetic, but a quantized model (fixed8: constants and every register
// write on a 1/255 grid) changes the error the user sees. This searches the quantized constant
// grid around the real values, and nearby multiplier tables, for the constants whose program
// has the smallest maximum error MEASURED on the reference interpreter over the 256 input
// codes x = c/255.
#pragma once

#include <optional>
#include <string>

#include "frontend/semantics/numeric_model.h"
#include "frontend/support/result.h"
#include "runtime/pow/fit.h"
#include "runtime/pow/range.h"

namespace ps1x::pow {

struct OptimizeRequest {
  double n = 0;
  int m = 4;
  int version_code = 11;
  std::string precision = "default";     ///< a --precision value
  std::optional<MultiplierTable> table;  ///< the starting table (default all _x4)
  int window = 6;                        ///< grid steps searched on each side of A', B'
};

struct Candidate {
  MultiplierTable table;
  double a_prime = 0, b_prime = 0;  ///< as written in the `def`s
  double measured_error = 0;        ///< max over c of |r0(c/255) - (c/255)^n|
  int worst_code = 0;               ///< the input code where it occurs
};

struct OptimizeResult {
  PowerFit fit;  ///< real-number fit (its max_error is over continuous x)
  NumericModel model;
  double grid_step = 0;  ///< spacing of the constants searched
  Candidate emitted;     ///< the real-number constants, as `pow emit` writes them
  Candidate best;        ///< the best constants and table found
  int programs_run = 0;
  std::string best_text;  ///< the best program (input v0)
};

/// Runs the search. On failure (bad arguments, an exponent that fits no candidate table) the
/// error of the step that failed.
Result<OptimizeResult> OptimizeConstants(const OptimizeRequest& request);

}  // namespace ps1x::pow
