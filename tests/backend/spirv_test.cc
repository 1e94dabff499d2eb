// backend/spirv/compiler.h: glslang in-process, SPIRV-Tools validation and disassembly.
#include "backend/spirv/compiler.h"

#include <gtest/gtest.h>

#include <thread>

namespace ps1x::spirv {
namespace {

constexpr const char* kShader =
    "#version 450\n"
    "layout(location = 0) in vec4 ps1x_v0;\n"
    "layout(location = 0) out vec4 ps1x_out;\n"
    "void main() {\n"
    "  precise vec4 x = (ps1x_v0 * 2.0) + 1.0;\n"
    "  ps1x_out = x;\n"
    "}\n";

TEST(Spirv, CompilesAndValidates) {
  Diagnostics diags;
  auto words = CompileFragment(kShader, {}, diags);
  ASSERT_TRUE(words) << diags.Format(SourceFile("x", ""));
  ASSERT_GT(words->size(), 5u);
  EXPECT_EQ((*words)[0], 0x07230203u);  // the SPIR-V magic number
  Status valid = Validate(*words);
  EXPECT_TRUE(valid.ok()) << valid.error().message;
  auto text = Disassemble(*words);
  ASSERT_TRUE(text.ok()) << text.error().message;
  // precise keeps the multiply and add separate and marks them NoContraction.
  EXPECT_NE(text->find("NoContraction"), std::string::npos) << *text;
  EXPECT_NE(text->find("OpEntryPoint Fragment"), std::string::npos) << *text;
}

TEST(Spirv, ReportsAGlslErrorWithTheOffendingLine) {
  Diagnostics diags;
  auto words = CompileFragment(
      "#version 450\nlayout(location = 0) out vec4 o;\nvoid main() {\n  o = undeclared;\n}\n", {},
      diags);
  EXPECT_FALSE(words);
  ASSERT_EQ(diags.error_count(), 1u);
  const Diagnostic& d = diags.list()[0];
  EXPECT_EQ(d.code, kGlslCompileFailed);
  EXPECT_NE(d.message.find("GLSL line 4: `o = undeclared;`"), std::string::npos) << d.message;
  EXPECT_NE(d.message.find("internal error"), std::string::npos) << d.message;
}

TEST(Spirv, CompilesAVertexShader) {
  constexpr const char* kVertex =
      "#version 450\n"
      "layout(location = 0) in vec4 position;\n"
      "void main() { gl_Position = position; }\n";
  auto words = Compile(kVertex, {.stage = Stage::kVertex});
  ASSERT_TRUE(words.ok()) << words.error().message;
  auto text = Disassemble(*words);
  ASSERT_TRUE(text.ok()) << text.error().message;
  EXPECT_NE(text->find("OpEntryPoint Vertex"), std::string::npos) << *text;
  // The stage decides the language: gl_Position does not exist in a fragment shader.
  EXPECT_FALSE(Compile(kVertex, {}).ok());
}

TEST(Spirv, CompileErrorsAreShaderCompileErrors) {
  auto words = Compile(
      "#version 450\nlayout(location = 0) out vec4 o;\nvoid main() {\n  o = nope;\n}\n", {});
  ASSERT_FALSE(words.ok());
  EXPECT_EQ(words.error().kind, ErrorKind::kShaderCompile);
  EXPECT_NE(words.error().message.find("GLSL line 4: `o = nope;`"), std::string::npos)
      << words.error().message;
}

TEST(Spirv, ValidationRejectsBrokenModules) {
  Status valid = Validate({0x07230203u, 0x00010000u});
  ASSERT_FALSE(valid.ok());
  EXPECT_EQ(valid.error().kind, ErrorKind::kInvalidInput);
  EXPECT_FALSE(valid.error().message.empty());
  auto text = Disassemble({1, 2, 3});
  ASSERT_FALSE(text.ok());
  EXPECT_FALSE(text.error().message.empty());
}

TEST(Spirv, CompilesFromSeveralThreads) {
  std::vector<std::thread> threads;
  std::vector<int> ok(4, 0);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      Diagnostics diags;
      ok[t] = CompileFragment(kShader, {}, diags).has_value();
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t) EXPECT_EQ(ok[t], 1) << t;
}

}  // namespace
}  // namespace ps1x::spirv
