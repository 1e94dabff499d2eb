// The traced variant of the GLSL writer (glsl::Options::trace): a golden shader per case in
// testdata/glsl-trace/ (NAME.psh beside NAME.psh.trace.glsl, fixed8; PS1X_UPDATE_GOLDENS=1
// rewrites them), its reflection, and, over the whole testdata/ corpus, the proof that the
// traced shader is the untraced one plus trace statements only.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "backend/glsl/trace.h"
#include "backend/glsl/writer.h"
#include "backend/spirv/compiler.h"
#include "frontend/frontend.h"
#include "tests/support/files.h"
#include "tests/support/golden.h"

namespace ps1x {
namespace {

namespace fs = std::filesystem;
using test::ReadFile;

const fs::path kRoot = PS1X_SOURCE_DIR;

struct Generated {
  std::string glsl;
  backend::Reflection reflection;
  size_t instructions = 0;
};

std::optional<Generated> Translate(const std::string& text, const std::string& profile,
                                   std::optional<glsl::TraceOptions> trace) {
  SourceFile file("trace.psh", text);
  FrontendResult fe = CompileText(file);
  if (!fe.program) return std::nullopt;
  auto model = ResolveNumericModel(profile, fe.program->version.code());
  if (!model) return std::nullopt;
  glsl::Options options;
  options.model = *model;
  options.trace = trace;
  Diagnostics diags;
  auto out = glsl::Generate(*fe.program, options, diags);
  if (!out) return std::nullopt;
  return Generated{out->glsl, out->reflection, fe.program->instructions.size()};
}

// Removes what the traced variant adds: the buffer declaration, the pixel test and its
// comment, and every `if (ps1x_trace_here) { ... }` block.
std::string StripTrace(const std::string& glsl) {
  std::istringstream in(glsl);
  std::string out;
  bool in_block = false, in_decl = false;
  for (std::string line; std::getline(in, line);) {
    if (in_block) {
      if (line == "  }") in_block = false;
      continue;
    }
    if (in_decl) {
      if (line.rfind("} ps1x_trace;", 0) == 0) in_decl = false;
      continue;
    }
    if (line == "  if (ps1x_trace_here) {") {
      in_block = true;
      continue;
    }
    if (line.find("buffer Ps1xTrace {") != std::string::npos) {
      in_decl = true;
      continue;
    }
    if (line.rfind("  bool ps1x_trace_here", 0) == 0 || line.rfind("  // trace:", 0) == 0) continue;
    out += line + "\n";
  }
  return out;
}

std::vector<fs::path> Shaders(const fs::path& dir, bool recursive) {
  return test::ListFiles(dir, ".psh", recursive);
}

TEST(GlslTraceTest, GoldensMatchAndCompile) {
  const auto shaders = Shaders(kRoot / "testdata" / "glsl-trace", false);
  ASSERT_GE(shaders.size(), 2u);
  for (const fs::path& shader : shaders) {
    SCOPED_TRACE(shader.string());
    const std::string text = ReadFile(shader);
    // The pixel is named in the shader's header comment: pair_kill (1, 2), depth (0, 0).
    glsl::TraceOptions at;
    if (shader.filename() == "pair_kill_ps11.psh") at = {1, 2};
    auto g = Translate(text, "fixed8", at);
    ASSERT_TRUE(g.has_value());
    const fs::path golden = shader.string() + ".trace.glsl";
    EXPECT_TRUE(test::MatchesGolden(golden, g->glsl));
    Diagnostics diags;
    auto words = spirv::CompileFragment(g->glsl, {}, diags);
    EXPECT_TRUE(words.has_value()) << g->glsl;
  }
}

// The buffer holds the header, N + 1 records of 16 vec4s, the end state and the output:
// pair_kill_ps11 has 6 instructions (tex, texkill, mul, add, mov, lrp), so
// 3 + 16 * 7 = 115 vec4s = 1840 bytes.
TEST(GlslTraceTest, ReflectionNamesTheTraceBuffer) {
  auto g = Translate(ReadFile(kRoot / "testdata/glsl-trace/pair_kill_ps11.psh"), "fixed8",
                     glsl::TraceOptions{1, 2});
  ASSERT_TRUE(g.has_value());
  const backend::TraceUse& t = g->reflection.trace;
  EXPECT_TRUE(t.present);
  EXPECT_EQ(t.set, 0u);
  EXPECT_EQ(t.binding, 9u);
  EXPECT_EQ(t.instructions, 6u);
  EXPECT_EQ(t.size, 1840u);
  EXPECT_EQ(t.x, 1u);
  EXPECT_EQ(t.y, 2u);
  auto back = backend::ReflectionFromJson(backend::ReflectionToJson(g->reflection));
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, g->reflection);

  // The untraced variant has no trace buffer and no "trace" key.
  auto plain =
      Translate(ReadFile(kRoot / "testdata/glsl-trace/pair_kill_ps11.psh"), "fixed8", std::nullopt);
  ASSERT_TRUE(plain.has_value());
  EXPECT_FALSE(plain->reflection.trace.present);
  EXPECT_EQ(backend::ReflectionToJson(plain->reflection).find("\"trace\""), std::string::npos);
}

// A malformed "trace" object is a reflection error, not a crash.
TEST(GlslTraceTest, MalformedTraceReflectionIsAnError) {
  auto g = Translate("ps.1.1\nmov r0, v0\n", "fixed8", glsl::TraceOptions{0, 0});
  ASSERT_TRUE(g.has_value());
  std::string json = backend::ReflectionToJson(g->reflection);
  const size_t at = json.find("\"binding\": 9");
  ASSERT_NE(at, std::string::npos);
  json.replace(at, 12, "\"binding\": \"9\"");
  auto back = backend::ReflectionFromJson(json);
  ASSERT_FALSE(back.ok());
  EXPECT_NE(back.error().message.find("trace"), std::string::npos);
}

// Over every valid shader of testdata/, in two profiles: removing the trace statements from
// the traced variant gives exactly the untraced shader (the arithmetic is untouched), and
// the traced variant compiles and validates.
TEST(GlslTraceTest, TracedVariantIsTheShaderPlusStoresOnly) {
  int checked = 0;
  for (const fs::path& shader : Shaders(kRoot / "testdata", true)) {
    const std::string text = ReadFile(shader);
    for (const char* profile : {"fixed8", "float"}) {
      auto plain = Translate(text, profile, std::nullopt);
      if (!plain) continue;  // invalid shaders and what the writer rejects
      SCOPED_TRACE(shader.string() + " " + profile);
      auto traced = Translate(text, profile, glsl::TraceOptions{3, 5});
      ASSERT_TRUE(traced.has_value());
      EXPECT_EQ(StripTrace(traced->glsl), plain->glsl);
      EXPECT_NE(traced->glsl, plain->glsl);
      backend::Reflection without = traced->reflection;
      without.trace = {};
      EXPECT_EQ(without, plain->reflection);
      Diagnostics diags;
      EXPECT_TRUE(spirv::CompileFragment(traced->glsl, {}, diags).has_value()) << traced->glsl;
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
}

}  // namespace
}  // namespace ps1x
