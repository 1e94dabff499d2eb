// The reference definition of the steps Direct3D 8 applies after the pixel shader (fog, then
// the alpha test; backend/post_shader.h, docs/post-shader.md). Both executors produce the
// shader's output first; these steps then run on it in one place, so the two executors and
// TracePixel give the same bits.
#pragma once

#include <cstdint>

#include "backend/post_shader.h"
#include "runtime/interpreter/interpreter.h"

namespace ps1x::interp {

/// The fog factor f of fog input `d` (float32 operations in the documented order; exp and the
/// linear quotient correctly rounded to float32).
float FogFactor(backend::FogMode mode, float d, const backend::PostValues& values);

/// The fog factor's code F = Round_even(255 * clamp(f, 0, 1)), a NaN factor giving 0.
uint8_t FogFactorCode(float f);

/// Whether `in`'s post-shader steps and values can run: an alpha reference outside 0..255, a
/// fog start equal to the end (linear) and non-finite fog values are errors (a sentence).
std::string CheckPostShader(const Inputs& in);

namespace detail {

/// Applies the steps to pixel `pixel` whose colour, codes and discard flag the executor wrote:
/// fog on the RGB codes, then the alpha test, which gives a failing pixel the clear colour
/// (r0 and its codes) and sets its discard flag, as texkill does.
void ApplyPostShader(const Inputs& in, size_t pixel, Float4* color, std::array<uint8_t, 4>* rgba8,
                     uint8_t* discarded);

/// The same over the whole output.
void ApplyPostShader(const Inputs& in, Output* out);

}  // namespace detail
}  // namespace ps1x::interp
