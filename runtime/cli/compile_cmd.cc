// `ps1x compile SHADER [-o OUT] [--emit ir|glsl|spirv|spirv-asm|bytecode|bytecode-hex]
//                      [--input-format text|bytecode|hex] [--skip-validation] [--precision P]
//                      [--no-optimize] [--reflect FILE] [--sampler STAGE=TYPE]...
//                      [--projected STAGE=N]...
//                      [-D NAME[=VALUE]]... [-I DIR]...`
//
// SHADER is a path or `-` for standard input: ps.1.x text, a binary token stream or a hex
// token list, recognised by content unless --input-format names the form (docs/bytecode.md).
// Diagnostics go to stderr; the result goes to OUT or standard output. Exit codes: 0 success
// (warnings may have been printed), 1 the shader has errors, 2 bad usage, including a SHADER or OUT
// that cannot be read or written
// (`ps1x: error: cannot read 'X': reason`).
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "frontend/bytecode/input.h"
#include "frontend/bytecode/writer.h"
#include "frontend/frontend.h"
#include "frontend/ir/printer.h"
#include "frontend/semantics/numeric_model.h"
#include "frontend/source.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/compile_backend.h"
#include "runtime/cli/output.h"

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
  bytecode::InputFormat input_format = bytecode::InputFormat::kAuto;
  bool skip_validation = false;
  bool no_optimize = false;
  std::vector<std::string> defines;       // -D NAME[=VALUE]
  std::vector<std::string> include_dirs;  // -I DIR
};

// `NAME[=VALUE]` of -D: NAME alone defines it as 1, as the C preprocessor does.
bool ParseDefine(const std::string& arg, MacroDefinition* out) {
  size_t eq = arg.find('=');
  out->name = arg.substr(0, eq);
  out->value = eq == std::string::npos ? "1" : arg.substr(eq + 1);
  if (out->name.empty() || (out->name[0] >= '0' && out->name[0] <= '9')) return false;
  for (char c : out->name)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'))
      return false;
  return true;
}

int RunCompile(const CompileOptions& o) {
  std::string text;
  if (!ReadCommandLineFile(o.shader, &text)) return kExitUsage;
  if (o.skip_validation && (o.emit == EmitKind::kGlsl || o.emit == EmitKind::kSpirv ||
                            o.emit == EmitKind::kSpirvAsm || !o.reflect.empty())) {
    std::fprintf(stderr,
                 "ps1x: error: --skip-validation leaves the shader unchecked, so only --emit ir, "
                 "bytecode and bytecode-hex accept it (not glsl, spirv, spirv-asm or --reflect)\n");
    return kExitUsage;
  }
  FrontendOptions frontend;
  frontend.skip_validation = o.skip_validation;
  for (const std::string& d : o.defines) {
    MacroDefinition def;
    if (!ParseDefine(d, &def)) {
      std::fprintf(stderr, "ps1x: error: invalid -D '%s': expected NAME or NAME=VALUE\n",
                   d.c_str());
      return kExitUsage;
    }
    frontend.preprocess.defines.push_back(def);
  }
  frontend.preprocess.include_dirs = o.include_dirs;
  bytecode::CompiledInput input = bytecode::CompileInput(o.shader == "-" ? "<stdin>" : o.shader,
                                                         std::move(text), o.input_format, frontend);
  std::fputs(input.Format().c_str(), stderr);
  if (!input.program) return kExitInvalidInput;
  const ir::Program& program = *input.program;
  const SourceFile& source = *input.file;

  if (!o.precision.empty()) {
    if (Result<NumericModel> model = ResolveNumericModel(o.precision, program.version.code());
        !model) {
      std::fprintf(stderr, "ps1x: error: invalid --precision '%s': %s\n", o.precision.c_str(),
                   model.error().message.c_str());
      return kExitUsage;
    }
  }
  if (o.emit == EmitKind::kBytecode || o.emit == EmitKind::kBytecodeHex) {
    if (std::string why = bytecode::EncodingProblem(program); !why.empty()) {
      std::fprintf(stderr, "%s: error: %s\n", source.name().c_str(), why.c_str());
      return kExitInvalidInput;
    }
  }
  if (o.emit == EmitKind::kIr || o.emit == EmitKind::kBytecode ||
      o.emit == EmitKind::kBytecodeHex) {
    std::string out = o.emit == EmitKind::kIr         ? ir::Print(program)
                      : o.emit == EmitKind::kBytecode ? bytecode::ToBytes(bytecode::Write(program))
                                                      : bytecode::ToHex(bytecode::Write(program));
    if (!WriteOutput(o.output, out)) return kExitUsage;
    if (o.reflect.empty()) return kExitOk;
  }
  CompileBackendRequest request;
  request.emit = o.emit;
  request.output_path = o.output;
  request.precision = o.precision;
  request.reflect_path = o.reflect;
  request.samplers = o.samplers;
  request.projected = o.projected;
  request.optimize = !o.no_optimize;
  return EmitBackend(program, source, request);
}

}  // namespace

Action AddCompileCommand(CLI::App& root) {
  auto options = std::make_shared<CompileOptions>();
  CLI::App* cmd = root.add_subcommand(
      "compile", "Parse and validate a ps.1.x shader and print it as IR, GLSL or SPIR-V");
  cmd->add_option("SHADER", options->shader,
                  "ps.1.x source, token stream or hex token list, or '-' for standard input")
      ->required();
  cmd->add_option("-o,--output", options->output, "output file (default: standard output)");
  const std::map<std::string, EmitKind> kinds = {{"ir", EmitKind::kIr},
                                                 {"glsl", EmitKind::kGlsl},
                                                 {"spirv", EmitKind::kSpirv},
                                                 {"spirv-asm", EmitKind::kSpirvAsm},
                                                 {"bytecode", EmitKind::kBytecode},
                                                 {"bytecode-hex", EmitKind::kBytecodeHex}};
  cmd->add_option("--emit", options->emit,
                  "what to write: ir (canonical ps.1.x, default), glsl, spirv (binary), "
                  "spirv-asm, bytecode (the D3D8 token stream, little-endian binary) or "
                  "bytecode-hex (the tokens as a C array body)")
      ->transform(CLI::CheckedTransformer(kinds, CLI::ignore_case));
  const std::map<std::string, bytecode::InputFormat> formats = {
      {"text", bytecode::InputFormat::kText},
      {"bytecode", bytecode::InputFormat::kBytecode},
      {"hex", bytecode::InputFormat::kHex}};
  cmd->add_option("--input-format", options->input_format,
                  "read SHADER as text, bytecode (a binary token stream) or hex (a C-style "
                  "list of 32-bit hex tokens); default: recognised by content")
      ->transform(CLI::CheckedTransformer(formats, CLI::ignore_case));
  cmd->add_flag("--skip-validation", options->skip_validation,
                "do not check the per-version rules (with --emit ir, bytecode or "
                "bytecode-hex only)");
  cmd->add_option("--precision", options->precision,
                  "numeric model: float, clamp, fixed8, fixed12, default, or a custom list "
                  "such as range=8,step=1/4096");
  cmd->add_flag("--no-optimize", options->no_optimize,
                "keep every register write's whole range clamp and quantization, also where "
                "the value analysis proves that they cannot change the value");
  cmd->add_option("--reflect", options->reflect,
                  "also write the shader's reflection (JSON) to this file");
  cmd->add_option("--sampler", options->samplers,
                  "texture type of a stage for the GLSL backend, STAGE=1d|2d|3d|cube "
                  "(default 2d; repeatable)");
  cmd->add_option("--projected", options->projected,
                  "D3DTTFF_PROJECTED coordinate count of a stage (ps.1.0-1.3 tex, texbem), "
                  "STAGE=0|2|3|4 (default 0; repeatable)");
  cmd->add_option("-D,--define", options->defines,
                  "define a macro for the preprocessor, NAME or NAME=VALUE (repeatable)");
  cmd->add_option("-I,--include-dir", options->include_dirs,
                  "search this folder for #include files (repeatable; \"x\" is first looked "
                  "up beside the including file)");
  return [options] { return RunCompile(*options); };
}

}  // namespace ps1x::cli
