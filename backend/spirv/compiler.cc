#include "backend/spirv/compiler.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <charconv>
#include <mutex>
#include <spirv-tools/libspirv.hpp>
#include <sstream>
#include <utility>

namespace ps1x::spirv {
namespace {

void InitializeOnce() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

// Text of 1-based line `line` of `text`, or empty.
std::string_view LineOf(std::string_view text, int line) {
  size_t pos = 0;
  for (int i = 1; i < line; ++i) {
    pos = text.find('\n', pos);
    if (pos == std::string_view::npos) return {};
    ++pos;
  }
  size_t end = text.find('\n', pos);
  return text.substr(pos, end == std::string_view::npos ? text.npos : end - pos);
}

// Turns a glslang info log ("ERROR: 0:12: 'x' : undeclared identifier") into one message per
// error line, each quoting the generated GLSL line it points at.
std::string DescribeLog(std::string_view log, std::string_view glsl) {
  std::string out;
  std::istringstream in{std::string(log)};
  std::string entry;
  while (std::getline(in, entry)) {
    if (entry.rfind("ERROR: ", 0) != 0) continue;
    if (!out.empty()) out += "; ";
    out += entry.substr(7);
    // "0:LINE: ..." -> quote the line.
    size_t colon = entry.find(':', 7);
    if (colon == std::string::npos) continue;
    int line = 0;
    const char* first = entry.data() + colon + 1;
    auto [p, ec] = std::from_chars(first, entry.data() + entry.size(), line);
    if (ec == std::errc() && p != first && line > 0) {
      std::string_view text = LineOf(glsl, line);
      size_t lead = text.find_first_not_of(" \t");
      if (lead != std::string_view::npos) text.remove_prefix(lead);
      out += " (GLSL line " + std::to_string(line) + ": `" + std::string(text) + "`)";
    }
  }
  if (out.empty()) out = std::string(log);
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

/// Compile()'s words, or its error and the step that failed (CompileFragment's code).
struct Compiled {
  Result<std::vector<uint32_t>> words;
  Code failure = kGlslCompileFailed;
};

Compiled Failed(Code code, std::string message) {
  return {Error{ErrorKind::kShaderCompile, std::move(message)}, code};
}

Compiled CompileWords(std::string_view glsl, const CompileOptions& options) {
  InitializeOnce();
  const EShLanguage lang = options.stage == Stage::kVertex ? EShLangVertex : EShLangFragment;
  glslang::TShader shader(lang);
  const char* text = glsl.data();
  const int length = static_cast<int>(glsl.size());
  shader.setStringsWithLengths(&text, &length, 1);
  shader.setEnvInput(glslang::EShSourceGlsl, lang, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
  const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
  if (!shader.parse(GetDefaultResources(), 450, ENoProfile, false, false, messages))
    return Failed(kGlslCompileFailed,
                  "glslang rejected the generated GLSL: " + DescribeLog(shader.getInfoLog(), glsl));
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages))
    return Failed(kGlslLinkFailed, "glslang could not link the generated GLSL: " +
                                       DescribeLog(program.getInfoLog(), glsl));
  std::vector<uint32_t> words;
  spv::SpvBuildLogger logger;
  glslang::SpvOptions spv_options;
  spv_options.generateDebugInfo = options.debug_info;
  spv_options.disableOptimizer = true;  // keep the operations exactly as written
  spv_options.validate = false;         // validated below with a message we control
  glslang::GlslangToSpv(*program.getIntermediate(lang), words, &logger, &spv_options);
  if (options.validate)
    if (Status valid = Validate(words); !valid)
      return Failed(kSpirvInvalid,
                    "the SPIR-V generated from the GLSL is invalid: " + valid.error().message);
  return {std::move(words)};
}

}  // namespace

Result<std::vector<uint32_t>> Compile(std::string_view glsl, const CompileOptions& options) {
  return CompileWords(glsl, options).words;
}

std::optional<std::vector<uint32_t>> CompileFragment(std::string_view glsl,
                                                     const CompileOptions& options,
                                                     Diagnostics& diags, Span span) {
  CompileOptions fragment = options;
  fragment.stage = Stage::kFragment;
  Compiled compiled = CompileWords(glsl, fragment);
  if (!compiled.words) {
    diags.AddError(span, compiled.failure, "internal error: " + compiled.words.error().message);
    return std::nullopt;
  }
  return std::move(compiled.words).value();
}

Status Validate(const std::vector<uint32_t>& words) {
  spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_0);
  std::string messages;
  tools.SetMessageConsumer(
      [&](spv_message_level_t, const char*, const spv_position_t& pos, const char* message) {
        if (!messages.empty()) messages += "; ";
        messages += message;
        messages += " (word " + std::to_string(pos.index) + ")";
      });
  if (!tools.Validate(words))
    return Error{ErrorKind::kInvalidInput, messages.empty() ? "validation failed" : messages};
  return {};
}

Result<std::string> Disassemble(const std::vector<uint32_t>& words) {
  spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_0);
  std::string messages;
  tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t&,
                               const char* message) { messages += message; });
  std::string text;
  if (!tools.Disassemble(
          words, &text,
          SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES | SPV_BINARY_TO_TEXT_OPTION_INDENT))
    return Error{ErrorKind::kInvalidInput, messages.empty() ? "disassembly failed" : messages};
  return text;
}

}  // namespace ps1x::spirv
