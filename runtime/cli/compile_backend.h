// The part of `ps1x compile` after the front end: the per-stage options of the GLSL backend
// (--sampler, --projected) and the outputs that need the backend (--emit glsl|spirv|spirv-asm,
// --reflect), all through the public API.
#pragma once

#include <string>
#include <vector>

#include "ps1x/ps1x_compile.h"

namespace ps1x::cli {

enum class EmitKind { kIr, kGlsl, kSpirv, kSpirvAsm, kBytecode, kBytecodeHex };

/// Sets the texture types and projections of `options` from `--sampler STAGE=TYPE` (TYPE 1d,
/// 2d, 3d or cube) and `--projected STAGE=COUNT` (COUNT 0, 2, 3 or 4) values. Returns "" or
/// the message (without the "ps1x: error: " prefix) of the first value that is wrong; the
/// values before it are set.
std::string ParseStageOptions(const std::vector<std::string>& samplers,
                              const std::vector<std::string>& projected, CompileOptions* options);

/// Writes what needs the backend from `result` (compiled with GLSL, and SPIR-V for kSpirv and
/// kSpirvAsm): the `emit` output to `output_path` (nothing for kIr, kBytecode and
/// kBytecodeHex, which the compile command writes) and the reflection to `reflect_path` when
/// it is not empty. Prints any message to stderr and returns the exit code (commands.h).
int EmitBackend(const CompileResult& result, EmitKind emit, const std::string& output_path,
                const std::string& reflect_path);

}  // namespace ps1x::cli
