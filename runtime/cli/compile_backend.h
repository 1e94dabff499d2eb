// The part of `ps1x compile` that needs the GLSL/SPIR-V backend. The compile command parses
// and validates the shader, writes `--emit ir` itself, and hands everything else to
// EmitBackend.
#pragma once

#include <string>
#include <vector>

#include "frontend/ir/program.h"
#include "frontend/source.h"

namespace ps1x::cli {

enum class EmitKind { kIr, kGlsl, kSpirv, kSpirvAsm, kBytecode, kBytecodeHex };

struct CompileBackendRequest {
  /// What to write to `output_path`. For kIr, kBytecode and kBytecodeHex the compile command
  /// has already written the output, and only the reflection (if asked for) remains to be done.
  EmitKind emit = EmitKind::kGlsl;
  std::string output_path;  ///< empty: standard output
  /// The `--precision` text as given (empty: the per-version default). The compile command
  /// has checked that it resolves for the program's version.
  std::string precision;
  std::string reflect_path;  ///< empty: no reflection file
  /// `--sampler STAGE=TYPE` values as given (TYPE 1d, 2d, 3d or cube; default 2d).
  std::vector<std::string> samplers;
  /// `--projected STAGE=COUNT` values as given (COUNT 0, 2, 3 or 4; default 0).
  std::vector<std::string> projected;
  /// `--no-optimize` turns this off: every register write keeps the model's whole Store.
  bool optimize = true;
};

/// Lowers `program` (valid, from `source`) and writes what `request` asks for. Prints any
/// message to stderr and returns the process exit code (commands.h ExitCode).
int EmitBackend(const ir::Program& program, const SourceFile& source,
                const CompileBackendRequest& request);

}  // namespace ps1x::cli
