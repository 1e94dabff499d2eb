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

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ps1x/ps1x_compile.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/compile_backend.h"
#include "runtime/cli/output.h"

namespace ps1x::cli {
namespace {

struct CompileCommandOptions {
  std::string shader;
  std::string output;
  EmitKind emit = EmitKind::kIr;
  std::string precision;
  std::string reflect;
  std::vector<std::string> samplers;
  std::vector<std::string> projected;
  InputFormat input_format = InputFormat::kAuto;
  bool skip_validation = false;
  bool no_optimize = false;
  std::string alpha_test = "off";         // --alpha-test, a name of kAlphaNames
  std::string fog = "off";                // --fog, a name of kFogNames
  std::vector<std::string> defines;       // -D NAME[=VALUE]
  std::vector<std::string> include_dirs;  // -I DIR
};

// The names of --alpha-test and --fog: those of the scene files' "alpha_test" and "fog"
// objects (docs/post-shader.md), in the order of their enums.
const std::vector<std::string> kAlphaNames = {
    "off", "never", "less", "equal", "lessequal", "greater", "notequal", "greaterequal", "always"};
const std::vector<std::string> kFogNames = {"off", "exp", "exp2", "linear", "factor"};

size_t IndexOf(const std::vector<std::string>& names, const std::string& name) {
  return size_t(std::find(names.begin(), names.end(), name) - names.begin());
}

// `NAME[=VALUE]` of -D: NAME alone defines it as 1, as the C preprocessor does.
bool ParseDefine(const std::string& arg, MacroDefine* out) {
  size_t eq = arg.find('=');
  out->name = arg.substr(0, eq);
  out->value = eq == std::string::npos ? "1" : arg.substr(eq + 1);
  if (out->name.empty() || (out->name[0] >= '0' && out->name[0] <= '9')) return false;
  for (char c : out->name)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'))
      return false;
  return true;
}

// E5001: the precision text does not resolve for the shader's version.
bool HasInvalidPrecision(const CompileResult& r) {
  for (const Message& m : r.messages)
    if (m.code == "E5001") return true;
  return false;
}

int RunCompile(const CompileCommandOptions& o) {
  std::string text;
  if (!ReadCommandLineFile(o.shader, &text)) return kExitUsage;
  const bool backend = o.emit == EmitKind::kGlsl || o.emit == EmitKind::kSpirv ||
                       o.emit == EmitKind::kSpirvAsm || !o.reflect.empty();
  if (o.skip_validation && backend) {
    std::fprintf(stderr,
                 "ps1x: error: --skip-validation leaves the shader unchecked, so only --emit ir, "
                 "bytecode and bytecode-hex accept it (not glsl, spirv, spirv-asm or --reflect)\n");
    return kExitUsage;
  }
  CompileOptions options;
  options.skip_validation = o.skip_validation;
  for (const std::string& d : o.defines) {
    MacroDefine def;
    if (!ParseDefine(d, &def)) {
      std::fprintf(stderr, "ps1x: error: invalid -D '%s': expected NAME or NAME=VALUE\n",
                   d.c_str());
      return kExitUsage;
    }
    options.defines.push_back(def);
  }
  options.include_dirs = o.include_dirs;
  if (!o.precision.empty()) options.precision = o.precision;
  options.optimize = !o.no_optimize;
  options.alpha_func = AlphaFunc(IndexOf(kAlphaNames, o.alpha_test));
  options.fog = FogMode(IndexOf(kFogNames, o.fog));
  // A bad --sampler or --projected is reported once the shader has been read and the outputs
  // that need no backend are written.
  const std::string stage_error = ParseStageOptions(o.samplers, o.projected, &options);
  options.emit_glsl = backend && stage_error.empty();
  options.emit_spirv = o.emit == EmitKind::kSpirv || o.emit == EmitKind::kSpirvAsm;
  const std::string name = o.shader == "-" ? "<stdin>" : o.shader;
  CompileResult r = CompileInput(text, name, o.input_format, options);

  if (!r.ok() && HasInvalidPrecision(r)) {
    // The front end's own messages, then the precision as a usage error.
    CompileOptions front = options;
    front.precision = "default";
    front.emit_glsl = false;
    std::fputs(CompileInput(text, name, o.input_format, front).diagnostics.c_str(), stderr);
    std::string why;
    ResolvePrecision(o.precision, r.version_code, &why);
    std::fprintf(stderr, "ps1x: error: invalid --precision '%s': %s\n", o.precision.c_str(),
                 why.c_str());
    return kExitUsage;
  }
  std::fputs(r.diagnostics.c_str(), stderr);
  if (!r.ok()) return kExitInvalidInput;
  if ((o.emit == EmitKind::kBytecode || o.emit == EmitKind::kBytecodeHex) &&
      !r.bytecode_error.empty()) {
    std::fprintf(stderr, "%s: error: %s\n", name.c_str(), r.bytecode_error.c_str());
    return kExitInvalidInput;
  }
  if (o.emit == EmitKind::kIr || o.emit == EmitKind::kBytecode ||
      o.emit == EmitKind::kBytecodeHex) {
    std::string out = o.emit == EmitKind::kIr         ? r.ir
                      : o.emit == EmitKind::kBytecode ? BytecodeBytes(r.bytecode)
                                                      : BytecodeHex(r.bytecode);
    if (!WriteOutput(o.output, out)) return kExitUsage;
    if (o.reflect.empty()) return kExitOk;
  }
  if (!stage_error.empty()) {
    std::fprintf(stderr, "ps1x: error: %s\n", stage_error.c_str());
    return kExitUsage;
  }
  return EmitBackend(r, o.emit, o.output, o.reflect);
}

}  // namespace

Action AddCompileCommand(CLI::App& root) {
  auto options = std::make_shared<CompileCommandOptions>();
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
  const std::map<std::string, InputFormat> formats = {{"text", InputFormat::kText},
                                                      {"bytecode", InputFormat::kBytecode},
                                                      {"hex", InputFormat::kHex}};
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
  cmd->add_option("--alpha-test", options->alpha_test,
                  "alpha test after the shader (D3DRS_ALPHAFUNC): off, never, less, equal, "
                  "lessequal, greater, notequal, greaterequal or always; ALPHAREF is a uniform")
      ->check(CLI::IsMember(kAlphaNames));
  cmd->add_option("--fog", options->fog,
                  "pixel fog after the shader (D3DRS_FOGTABLEMODE): off, exp, exp2, linear, or "
                  "factor (the fog input is the factor, as vertex fog); its values are uniforms")
      ->check(CLI::IsMember(kFogNames));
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
