// `ps1x compile --emit glsl|spirv|spirv-asm [--reflect FILE] [--sampler S=TYPE]
// [--projected S=COUNT]`: the GLSL, SPIR-V and reflection outputs of a compile result.
#include "runtime/cli/compile_backend.h"

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string_view>

#include "ps1x/texture_type.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/output.h"

namespace ps1x::cli {
namespace {

bool WriteBytes(const std::string& path, const void* data, size_t size) {
  return WriteOutput(path, std::string_view(static_cast<const char*>(data), size));
}

// "STAGE=VALUE" with STAGE in 0..5; returns "" or the message for anything else.
std::string SplitStage(const std::string& spec, const char* option, int* stage,
                       std::string* value) {
  size_t eq = spec.find('=');
  int s = -1;
  if (eq != std::string::npos) {
    auto [p, ec] = std::from_chars(spec.data(), spec.data() + eq, s);
    if (ec != std::errc() || p != spec.data() + eq) s = -1;
  }
  if (s < 0 || s >= kNumStages)
    return std::string(option) + " '" + spec + "' must be STAGE=VALUE with STAGE 0 to 5";
  *stage = s;
  *value = spec.substr(eq + 1);
  return "";
}

}  // namespace

std::string ParseStageOptions(const std::vector<std::string>& samplers,
                              const std::vector<std::string>& projected, CompileOptions* options) {
  for (const std::string& spec : samplers) {
    int stage;
    std::string value;
    if (std::string why = SplitStage(spec, "--sampler", &stage, &value); !why.empty()) return why;
    std::optional<TextureType> type = ParseTextureType(value);
    if (!type) return "--sampler '" + spec + "': the texture type must be 1d, 2d, 3d or cube";
    options->texture_types[size_t(stage)] = *type;
  }
  for (const std::string& spec : projected) {
    int stage;
    std::string value;
    if (std::string why = SplitStage(spec, "--projected", &stage, &value); !why.empty()) return why;
    if (value != "0" && value != "2" && value != "3" && value != "4")
      return "--projected '" + spec + "': the count must be 0 (off), 2, 3 or 4";
    options->projected[size_t(stage)] = uint8_t(value[0] - '0');
  }
  return "";
}

int EmitBackend(const CompileResult& result, EmitKind emit, const std::string& output_path,
                const std::string& reflect_path) {
  switch (emit) {
    case EmitKind::kIr:
    case EmitKind::kBytecode:
    case EmitKind::kBytecodeHex:
      break;  // already written by the compile command
    case EmitKind::kGlsl:
      if (!WriteBytes(output_path, result.glsl.data(), result.glsl.size())) return kExitUsage;
      break;
    case EmitKind::kSpirv:
      if (!WriteBytes(output_path, result.spirv.data(), result.spirv.size() * sizeof(uint32_t)))
        return kExitUsage;
      break;
    case EmitKind::kSpirvAsm: {
      std::string error;
      std::optional<std::string> text = DisassembleSpirv(result.spirv, &error);
      if (!text) {
        std::fprintf(stderr, "ps1x: error: internal error: cannot disassemble SPIR-V: %s\n",
                     error.c_str());
        return kExitInvalidInput;
      }
      if (!WriteBytes(output_path, text->data(), text->size())) return kExitUsage;
      break;
    }
  }
  if (!reflect_path.empty()) {
    const std::string& json = result.reflection_json;
    if (!WriteBytes(reflect_path, json.data(), json.size())) return kExitUsage;
  }
  return kExitOk;
}

}  // namespace ps1x::cli
