// Shared fixtures of the interpreter tests: compile ps.1.x text and run it on one pixel.
#pragma once

#include <string>
#include <string_view>

#include "frontend/ir/program.h"
#include "frontend/semantics/numeric_model.h"
#include "runtime/interpreter/interpreter.h"

namespace ps1x::interp {
// The texture model's names, as the interpreter's tests use them.
using tex::AddressMode;
using tex::Filter;
using tex::MakeFloatTexture;
using tex::MakeTexture;
using tex::SamplerState;
using tex::TexelFormat;
using tex::Texture;
}  // namespace ps1x::interp

namespace ps1x::interp::testing {

/// Parses `text` (without validation: the interpreter tests exercise semantics, not the
/// validator). Adds a test failure on a parse error.
ir::Program Compile(std::string_view text);

/// The numeric model `spec` (--precision syntax) for the program's version.
NumericModel Model(std::string_view spec, const ir::Program& program);

/// Runs `text` on a 1x1 image with `inputs` under `precision`, both through Run and through
/// TracePixel, checks that the two agree bit for bit, and returns the trace.
Trace RunPixel(std::string_view text, std::string_view precision = "float", Inputs inputs = {});

/// A 1x1 rgba32f 2d texture holding `value`.
std::shared_ptr<const Texture> Solid(Float4 value);

/// An n x n rgba8 2d texture whose texel (x, y) holds codes (x * 64, y * 64, 0, 255).
std::shared_ptr<const Texture> Grid(int n);

}  // namespace ps1x::interp::testing
