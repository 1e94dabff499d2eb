// `ps1x compile --emit glsl|spirv|spirv-asm [--reflect FILE] [--sampler S=TYPE]
// [--projected S=COUNT]`: the GLSL writer, glslang and SPIRV-Tools behind the compile command.
#include "runtime/cli/compile_backend.h"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>

#include "backend/glsl/writer.h"
#include "backend/spirv/compiler.h"
#include "frontend/semantics/numeric_model.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/output.h"

namespace ps1x::cli {
namespace {

bool WriteBytes(const std::string& path, const void* data, size_t size) {
  return WriteOutput(path, std::string_view(static_cast<const char*>(data), size));
}

// "STAGE=VALUE" with STAGE in 0..5; returns false with a message for anything else.
bool SplitStage(const std::string& spec, const char* option, int* stage, std::string* value) {
  size_t eq = spec.find('=');
  int s = -1;
  if (eq != std::string::npos) {
    auto [p, ec] = std::from_chars(spec.data(), spec.data() + eq, s);
    if (ec != std::errc() || p != spec.data() + eq) s = -1;
  }
  if (s < 0 || s >= backend::kMaxStages) {
    std::fprintf(stderr, "ps1x: error: %s '%s' must be STAGE=VALUE with STAGE 0 to 5\n", option,
                 spec.c_str());
    return false;
  }
  *stage = s;
  *value = spec.substr(eq + 1);
  return true;
}

bool ParseVariant(const CompileBackendRequest& request, backend::SamplerVariant* variant) {
  for (const std::string& spec : request.samplers) {
    int stage;
    std::string value;
    if (!SplitStage(spec, "--sampler", &stage, &value)) return false;
    auto type = ps1x::ParseTextureType(value);
    if (!type) {
      std::fprintf(stderr,
                   "ps1x: error: --sampler '%s': the texture type must be 1d, 2d, 3d or cube\n",
                   spec.c_str());
      return false;
    }
    variant->type[stage] = *type;
  }
  for (const std::string& spec : request.projected) {
    int stage;
    std::string value;
    if (!SplitStage(spec, "--projected", &stage, &value)) return false;
    if (value != "0" && value != "2" && value != "3" && value != "4") {
      std::fprintf(stderr, "ps1x: error: --projected '%s': the count must be 0 (off), 2, 3 or 4\n",
                   spec.c_str());
      return false;
    }
    variant->projected[stage] = uint8_t(value[0] - '0');
  }
  return true;
}

}  // namespace

int EmitBackend(const ir::Program& program, const SourceFile& source,
                const CompileBackendRequest& request) {
  Result<NumericModel> model = ResolveNumericModel(request.precision, program.version.code());
  if (!model) {
    std::fprintf(stderr, "ps1x: error: invalid --precision '%s': %s\n", request.precision.c_str(),
                 model.error().message.c_str());
    return kExitUsage;
  }
  glsl::Options options;
  options.model = *model;
  options.optimize = request.optimize;
  if (!ParseVariant(request, &options.variant)) return kExitUsage;

  Diagnostics diags;
  std::optional<glsl::Output> out = glsl::Generate(program, options, diags);
  if (!out) {
    std::fputs(diags.Format(source).c_str(), stderr);
    return kExitInvalidInput;
  }
  switch (request.emit) {
    case EmitKind::kIr:
    case EmitKind::kBytecode:
    case EmitKind::kBytecodeHex:
      break;  // already written by the compile command
    case EmitKind::kGlsl:
      if (!WriteBytes(request.output_path, out->glsl.data(), out->glsl.size())) return kExitUsage;
      break;
    case EmitKind::kSpirv:
    case EmitKind::kSpirvAsm: {
      auto words = spirv::CompileFragment(out->glsl, {}, diags, program.version_span);
      if (!words) {
        std::fputs(diags.Format(source).c_str(), stderr);
        return kExitInvalidInput;
      }
      if (request.emit == EmitKind::kSpirv) {
        if (!WriteBytes(request.output_path, words->data(), words->size() * sizeof(uint32_t)))
          return kExitUsage;
        break;
      }
      auto text = spirv::Disassemble(*words);
      if (!text) {
        std::fprintf(stderr, "ps1x: error: internal error: cannot disassemble SPIR-V: %s\n",
                     text.error().message.c_str());
        return kExitInvalidInput;
      }
      if (!WriteBytes(request.output_path, text->data(), text->size())) return kExitUsage;
      break;
    }
  }
  if (!request.reflect_path.empty()) {
    std::string json = backend::ReflectionToJson(out->reflection);
    if (!WriteBytes(request.reflect_path, json.data(), json.size())) return kExitUsage;
  }
  return kExitOk;
}

}  // namespace ps1x::cli
