// CompileBytecode through the public header only: the same result, diagnostics and reflection
// as the text, from tokens and from bytes; malformed streams and skip_validation.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <span>
#include <vector>

#include "ps1x/ps1x.h"

namespace {

constexpr char kText[] = "ps.1.1\ntex t0\nmul r0, t0, v0\n";
// The same program as tokens (§7.7 for tex t0; mul is opcode 5).
const std::vector<uint32_t> kTokens = {0xFFFF0101, 0x00000042, 0xB00F0000, 0x00000005,
                                       0x800F0000, 0xB0E40000, 0x90E40000, 0x0000FFFF};

ps1x::CompileOptions NoSpirv() {
  ps1x::CompileOptions o;
  o.emit_spirv = false;
  return o;
}

TEST(BytecodeApiTest, TokensCompileLikeTheirText) {
  ps1x::CompileResult text = ps1x::Compile(kText, "s.psh", NoSpirv());
  ps1x::CompileResult tokens = ps1x::CompileBytecode(kTokens, "s.pso", NoSpirv());
  ASSERT_TRUE(text.ok()) << text.diagnostics;
  ASSERT_TRUE(tokens.ok()) << tokens.diagnostics;
  EXPECT_EQ(tokens.ir, text.ir);
  EXPECT_EQ(tokens.glsl, text.glsl);
  EXPECT_EQ(tokens.reflection_json, text.reflection_json);
  EXPECT_EQ(tokens.version_code, 11);
  EXPECT_EQ(text.bytecode, kTokens);
  EXPECT_EQ(tokens.bytecode, kTokens);
  EXPECT_TRUE(tokens.comments.empty());
}

TEST(BytecodeApiTest, BytesCompileLikeTokens) {
  std::vector<std::byte> bytes(kTokens.size() * 4);
  for (size_t i = 0; i < kTokens.size(); ++i)
    for (size_t b = 0; b < 4; ++b) bytes[i * 4 + b] = std::byte((kTokens[i] >> (8 * b)) & 0xFF);
  ps1x::CompileResult r =
      ps1x::CompileBytecode(std::span<const std::byte>(bytes), "s.pso", NoSpirv());
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  EXPECT_EQ(r.ir, "ps.1.1\ntex t0\nmul r0, t0, v0\n");
  bytes.pop_back();
  r = ps1x::CompileBytecode(std::span<const std::byte>(bytes), "s.pso", NoSpirv());
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.messages.size(), 1u);
  EXPECT_EQ(r.messages[0].code, "E6002");
  EXPECT_EQ(r.messages[0].stream_offset, 28);
}

TEST(BytecodeApiTest, MalformedStreamMessagesCarryTheOffset) {
  std::vector<uint32_t> t = kTokens;
  t[6] = 0x90E40009;  // v9
  ps1x::CompileResult r = ps1x::CompileBytecode(t, "s.pso", NoSpirv());
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.messages.size(), 1u);
  EXPECT_EQ(r.messages[0].code, "E6010");
  EXPECT_EQ(r.messages[0].stream_offset, 12);
  EXPECT_EQ(r.messages[0].file, "s.pso");
  EXPECT_NE(r.diagnostics.find("s.pso:+0x000c: error: register v9"), std::string::npos)
      << r.diagnostics;
  // Text messages have no stream offset.
  ps1x::CompileResult text = ps1x::Compile("ps.1.1\nmov r0, r1\n", "s.psh", NoSpirv());
  ASSERT_FALSE(text.messages.empty());
  EXPECT_EQ(text.messages[0].stream_offset, -1);
}

TEST(BytecodeApiTest, CommentsAreReturned) {
  std::vector<uint32_t> t = {0xFFFF0101, 0x0001FFFE, 0x12345678};
  t.insert(t.end(), kTokens.begin() + 1, kTokens.end());
  ps1x::CompileResult r = ps1x::CompileBytecode(t, "s.pso", NoSpirv());
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  ASSERT_EQ(r.comments.size(), 1u);
  EXPECT_EQ(r.comments[0], std::vector<uint32_t>{0x12345678});
  EXPECT_EQ(r.bytecode, kTokens);  // written without the comment
}

TEST(BytecodeApiTest, SkipValidation) {
  const std::vector<uint32_t> t = {0xFFFF0101, 0x00000001, 0x800F0000, 0x80E40001, 0x0000FFFF};
  ps1x::CompileOptions o = NoSpirv();
  o.skip_validation = true;
  // The GLSL writer never sees an unvalidated program.
  ps1x::CompileResult r = ps1x::CompileBytecode(t, "s.pso", o);
  EXPECT_FALSE(r.ok());
  ASSERT_FALSE(r.messages.empty());
  EXPECT_EQ(r.messages[0].code, "E5003");
  o.emit_glsl = false;
  r = ps1x::CompileBytecode(t, "s.pso", o);
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  EXPECT_EQ(r.ir, "ps.1.1\nmov r0, r1\n");
  EXPECT_EQ(r.bytecode, t);
  o.skip_validation = false;
  r = ps1x::CompileBytecode(t, "s.pso", o);
  EXPECT_FALSE(r.ok());
}

}  // namespace
