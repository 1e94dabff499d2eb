// GLSL 450 text to SPIR-V, in process: glslang compiles (the one GLSL -> SPIR-V path of ps1x,
// for the generated fragment shaders and the Vulkan runtime's own vertex and capture shaders),
// SPIRV-Tools validates (the same checks as spirv-val) in the same call, and disassembles on
// request.
//
// The GLSL comes from ps1x itself (the GLSL writer, the runtime), so a failure here is a defect
// of ps1x, not of the user's shader: CompileFragment reports it as an error diagnostic (E31xx)
// that quotes the GLSL line glslang complained about.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/diagnostics.h"
#include "frontend/source.h"
#include "frontend/support/result.h"

namespace ps1x::spirv {

/// Diagnostic codes of this component.
enum Code : uint16_t {
  kGlslCompileFailed = 3101,  ///< glslang rejected the generated GLSL
  kGlslLinkFailed = 3102,     ///< glslang could not link the stage
  kSpirvInvalid = 3103,       ///< SPIRV-Tools validation failed
  kSpirvDisassembleFailed = 3104,
};

enum class Stage { kVertex, kFragment };

struct CompileOptions {
  /// Validate with SPIRV-Tools after compiling (Vulkan 1.0 rules).
  bool validate = true;
  /// Emit OpLine/OpSource debug information.
  bool debug_info = false;
  Stage stage = Stage::kFragment;
};

/// Compiles `glsl` (GLSL 450 for Vulkan, of `options.stage`) to SPIR-V 1.0 words, the optimizer
/// off so the operations stay exactly as written. Thread-safe; glslang's process state is
/// initialised on the first call. Errors are ErrorKind::kShaderCompile, the message quoting each
/// GLSL line glslang complained about.
Result<std::vector<uint32_t>> Compile(std::string_view glsl, const CompileOptions& options);

/// Compile() of a fragment shader whose error is added to `diags` at `span` (the shader's
/// version line, for example) as an "internal error" with its E31xx code; nullopt then.
std::optional<std::vector<uint32_t>> CompileFragment(std::string_view glsl,
                                                     const CompileOptions& options,
                                                     Diagnostics& diags, Span span = {});

/// Validates SPIR-V words for Vulkan 1.0. Errors are ErrorKind::kInvalidInput, the message
/// listing SPIRV-Tools' complaints.
Status Validate(const std::vector<uint32_t>& words);

/// SPIR-V assembly text of `words` (friendly names, indented). Errors are
/// ErrorKind::kInvalidInput.
Result<std::string> Disassemble(const std::vector<uint32_t>& words);

}  // namespace ps1x::spirv
