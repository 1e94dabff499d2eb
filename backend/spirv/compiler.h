// GLSL 450 fragment shader text to validated SPIR-V, in process: glslang compiles, SPIRV-Tools
// validates (the same checks as spirv-val) in the same call, and disassembles on request.
//
// The GLSL comes from the ps1x GLSL writer, so a failure here is a defect of the writer, not
// of the user's shader: it is reported as an error diagnostic (E31xx) that quotes the GLSL
// line glslang complained about.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/diagnostics.h"
#include "frontend/source.h"

namespace ps1x::spirv {

/// Diagnostic codes of this component.
enum Code : uint16_t {
  kGlslCompileFailed = 3101,  ///< glslang rejected the generated GLSL
  kGlslLinkFailed = 3102,     ///< glslang could not link the stage
  kSpirvInvalid = 3103,       ///< SPIRV-Tools validation failed
  kSpirvDisassembleFailed = 3104,
};

struct CompileOptions {
  /// Validate with SPIRV-Tools after compiling (Vulkan 1.0 rules).
  bool validate = true;
  /// Emit OpLine/OpSource debug information.
  bool debug_info = false;
};

/// Compiles `glsl` (a GLSL 450 fragment shader for Vulkan) to SPIR-V 1.0 words. Thread-safe;
/// glslang's process state is initialised on the first call. Errors are added to `diags` at
/// `span` (the shader's version line, for example) and nullopt is returned.
std::optional<std::vector<uint32_t>> CompileFragment(std::string_view glsl,
                                                     const CompileOptions& options,
                                                     Diagnostics& diags, Span span = {});

/// Validates SPIR-V words for Vulkan 1.0; on failure returns false and sets `error`.
bool Validate(const std::vector<uint32_t>& words, std::string* error);

/// SPIR-V assembly text of `words` (friendly names, indented), or nullopt with `error` set.
std::optional<std::string> Disassemble(const std::vector<uint32_t>& words, std::string* error);

}  // namespace ps1x::spirv
