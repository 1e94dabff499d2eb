// `ps1x compile SHADER [-o OUT] [--emit ir|glsl|spirv|spirv-asm] [--precision P]
//                      [--reflect FILE] [--sampler STAGE=TYPE]... [--projected STAGE=N]...`
//
// SHADER is a path or `-` for standard input. Diagnostics go to stderr; the result goes to
// OUT or standard output. Exit codes: 0 success (warnings may have been printed), 1 the
// shader has errors, 2 bad usage, including a SHADER or OUT that cannot be read or written
// (`ps1x: error: cannot read 'X': reason`).
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "frontend/frontend.h"
#include "frontend/ir/printer.h"
#include "frontend/source.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/compile_backend.h"
#include "runtime/numeric/numeric_model.h"

namespace ps1x::cli {
namespace {

struct CompileOptions {
  std::string shader;
  std::string output;
  EmitKind emit = EmitKind::kIr;
  std::string precision;
  std::string reflect;
  std::vector<std::string> samplers;
  std::vector<std::string> projected;
};

bool WriteAll(const std::string& path, const std::string& text, std::string& error) {
  if (path.empty()) {
    std::fwrite(text.data(), 1, text.size(), stdout);
    std::fflush(stdout);
    return true;
  }
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    error = std::strerror(errno);
    return false;
  }
  bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  int saved = errno;
  ok = std::fclose(f) == 0 && ok;
  if (!ok) error = std::strerror(saved);
  return ok;
}

int RunCompile(const CompileOptions& o) {
  std::string error;
  std::string text;
  if (!ReadInputFile(o.shader, &text, &error)) {
    std::fprintf(stderr, "ps1x: error: cannot read '%s': %s\n", o.shader.c_str(), error.c_str());
    return kExitUsage;
  }
  SourceFile source(o.shader == "-" ? "<stdin>" : o.shader, std::move(text));
  FrontendResult result = CompileText(source);
  std::string diags = result.diagnostics.Format(source);
  std::fputs(diags.c_str(), stderr);
  if (!result.program) return kExitInvalidInput;
  const ir::Program& program = *result.program;

  if (!o.precision.empty()) {
    std::string why;
    if (!ResolveNumericModel(o.precision, program.version.code(), &why)) {
      std::fprintf(stderr, "ps1x: error: invalid --precision '%s': %s\n", o.precision.c_str(),
                   why.c_str());
      return kExitUsage;
    }
  }
  if (o.emit == EmitKind::kIr) {
    if (!WriteAll(o.output, ir::Print(program), error)) {
      std::fprintf(stderr, "ps1x: error: cannot write '%s': %s\n", o.output.c_str(), error.c_str());
      return kExitUsage;
    }
    if (o.reflect.empty()) return kExitOk;
  }
#ifdef PS1X_HAVE_BACKEND
  CompileBackendRequest request;
  request.emit = o.emit;
  request.output_path = o.output;
  request.precision = o.precision;
  request.reflect_path = o.reflect;
  request.samplers = o.samplers;
  request.projected = o.projected;
  return EmitBackend(program, source, request);
#else
  std::fprintf(stderr,
               "ps1x: error: this ps1x was not built with the GLSL backend; only '--emit ir' "
               "without '--reflect' is available\n");
  return kExitUsage;
#endif
}

}  // namespace

Action AddCompileCommand(CLI::App& root) {
  auto options = std::make_shared<CompileOptions>();
  CLI::App* cmd = root.add_subcommand(
      "compile", "Parse and validate a ps.1.x shader and print it as IR, GLSL or SPIR-V");
  cmd->add_option("SHADER", options->shader, "ps.1.x source file, or '-' for standard input")
      ->required();
  cmd->add_option("-o,--output", options->output, "output file (default: standard output)");
  const std::map<std::string, EmitKind> kinds = {{"ir", EmitKind::kIr},
                                                 {"glsl", EmitKind::kGlsl},
                                                 {"spirv", EmitKind::kSpirv},
                                                 {"spirv-asm", EmitKind::kSpirvAsm}};
  cmd->add_option("--emit", options->emit,
                  "what to write: ir (canonical ps.1.x, default), "
                  "glsl, spirv (binary) or spirv-asm")
      ->transform(CLI::CheckedTransformer(kinds, CLI::ignore_case));
  cmd->add_option("--precision", options->precision,
                  "numeric model: float, clamp, fixed8, fixed12, default, or a custom list "
                  "such as range=8,step=1/4096");
  cmd->add_option("--reflect", options->reflect,
                  "also write the shader's reflection (JSON) to this file");
  cmd->add_option("--sampler", options->samplers,
                  "texture type of a stage for the GLSL backend, STAGE=1d|2d|3d|cube "
                  "(default 2d; repeatable)");
  cmd->add_option("--projected", options->projected,
                  "D3DTTFF_PROJECTED coordinate count of a stage (ps.1.0-1.3 tex, texbem), "
                  "STAGE=0|2|3|4 (default 0; repeatable)");
  return [options] { return RunCompile(*options); };
}

}  // namespace ps1x::cli
