// The values the generator draws for `def` constants, inputs and API constants, biased toward
// the places where numerics break (generator.h).
#pragma once

#include <cstdint>
#include <span>

#include "runtime/fuzz/generator.h"

namespace ps1x::fuzz {

/// What one draw of BiasedValue gives.
enum class ValueKind : uint8_t {
  kZero,
  kOne,
  kMinusOne,
  kAlmostOne,  ///< 1 - 1/255
  kHalf,
  kTie255,         ///< an exact quantization tie of the 1/255 grid in [0, 1]
  kGrid255,        ///< a value on the 1/255 grid in [0, 1]
  kSignedTie255,   ///< an exact quantization tie of the 1/255 grid in [-1, 1]
  kSignedGrid255,  ///< a value on the 1/255 grid in [-1, 1]
  kTie4096,        ///< an exact quantization tie of the 1/4096 grid in [-1, 1]
  kOutOfRange,     ///< 1.5 or -2 (a `def` clamps them on load)
  kRangeBound,     ///< 8 or -8, the ps.1.4 range bounds
  kDenormal,       ///< 1e-40 or -3e-39
  kNanOrInfinity,  ///< NaN, +infinity or -infinity
  kTwo,
  kRounded,  ///< a multiple of 1/1000 in [-rounded_bound, rounded_bound]
};

/// One value: a kind drawn uniformly from `kinds` (a kind listed k times is k times as likely),
/// then a value of that kind.
float BiasedValue(Rng& rng, std::span<const ValueKind> kinds, float rounded_bound);

}  // namespace ps1x::fuzz
