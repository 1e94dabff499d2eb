#include "runtime/vulkan/glsl_compile.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <mutex>
#include <string>

namespace ps1x::vulkan {

Result<std::vector<uint32_t>> CompileGlsl(std::string_view source, ShaderStage stage) {
  // glslang keeps per-process symbol tables; initialise once (it reference-counts, so other
  // components of the process may initialise it too).
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });

  const EShLanguage lang = stage == ShaderStage::kVertex ? EShLangVertex : EShLangFragment;
  glslang::TShader shader(lang);
  const char* text = source.data();
  const int length = static_cast<int>(source.size());
  shader.setStringsWithLengths(&text, &length, 1);
  shader.setEnvInput(glslang::EShSourceGlsl, lang, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
  const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
  if (!shader.parse(GetDefaultResources(), 450, false, messages))
    return Error{ErrorKind::kShaderCompile,
                 std::string("glsl compilation failed: ") + shader.getInfoLog()};
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages))
    return Error{ErrorKind::kShaderCompile,
                 std::string("glsl link failed: ") + program.getInfoLog()};
  std::vector<uint32_t> spirv;
  glslang::SpvOptions options;
  options.validate = false;
  glslang::GlslangToSpv(*program.getIntermediate(lang), spirv, &options);
  return spirv;
}

}  // namespace ps1x::vulkan
