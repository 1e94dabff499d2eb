// CompileInput (the three input forms, recognised or named), BytecodeHex / BytecodeBytes,
// CompileResult::bytecode_error and CompileOptions::optimize. The token values are worked out
// from the Direct3D 8 encoding (docs/bytecode.md): version ps_1_1 0xFFFF0101, `mov` opcode 1,
// destination r0.xyzw 0x800F0000 (parameter bit, mask 0xF at bit 16, temp register type 0),
// source v0 0x90E40000 (input register type 1 at bit 28, swizzle xyzw 0xE4 at bit 16), end
// token 0x0000FFFF.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "ps1x/ps1x.h"
#include "ps1x/ps1x_cache.h"

namespace {

const std::vector<uint32_t> kMovTokens = {0xFFFF0101u, 0x00000001u, 0x800F0000u, 0x90E40000u,
                                          0x0000FFFFu};
const char kMovText[] = "ps.1.1\nmov r0, v0\n";

bool HasCode(const ps1x::CompileResult& r, const std::string& code) {
  for (const ps1x::Message& m : r.messages)
    if (m.code == code) return true;
  return false;
}

TEST(CompileInputTest, ReadsEachFormByContent) {
  ps1x::CompileResult text = ps1x::CompileInput(kMovText, "a.psh");
  ASSERT_TRUE(text.ok()) << text.diagnostics;
  EXPECT_EQ(text.ir, kMovText);
  EXPECT_EQ(text.bytecode, kMovTokens);
  EXPECT_TRUE(text.bytecode_error.empty());

  ps1x::CompileResult hex = ps1x::CompileInput(
      "static const DWORD ps[] = {\n  0xffff0101, 0x00000001, 0x800f0000, 0x90e40000,\n"
      "  0x0000ffff };\n",
      "a.h");
  ASSERT_TRUE(hex.ok()) << hex.diagnostics;
  EXPECT_EQ(hex.ir, kMovText);
  EXPECT_EQ(hex.glsl, text.glsl);

  const std::string bytes = ps1x::BytecodeBytes(kMovTokens);
  ASSERT_EQ(bytes.size(), 20u);
  EXPECT_EQ(bytes.substr(0, 4), std::string("\x01\x01\xff\xff", 4));  // little-endian
  EXPECT_EQ(bytes.substr(16, 4), std::string("\xff\xff\x00\x00", 4));
  ps1x::CompileResult binary = ps1x::CompileInput(bytes, "a.pso");
  ASSERT_TRUE(binary.ok()) << binary.diagnostics;
  EXPECT_EQ(binary.ir, kMovText);
  EXPECT_EQ(binary.spirv, text.spirv);
}

TEST(CompileInputTest, ANamedFormIsReadAsThatForm) {
  // Hex text read as ps.1.x text is not a shader.
  ps1x::CompileResult r =
      ps1x::CompileInput("0xffff0101, 0x0000ffff\n", "a.h", ps1x::InputFormat::kText);
  EXPECT_FALSE(r.ok());
  EXPECT_GT(r.errors, 0u);
  // Text read as a token stream: 18 bytes are not whole tokens.
  r = ps1x::CompileInput(kMovText, "a.psh", ps1x::InputFormat::kBytecode);
  EXPECT_FALSE(r.ok());
  r = ps1x::CompileInput("0xffff0101, 0x00000001, 0x800f0000, 0x90e40000, 0x0000ffff", "a.txt",
                         ps1x::InputFormat::kHex);
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  EXPECT_EQ(r.ir, kMovText);
}

TEST(CompileInputTest, ErrorsKeepTheVersionRead) {
  ps1x::CompileResult r = ps1x::CompileInput("0xffff0101, 0xfffz\n", "bad.h");
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(HasCode(r, "E6030")) << r.diagnostics;
  EXPECT_NE(r.diagnostics.find("bad.h:1:"), std::string::npos) << r.diagnostics;

  r = ps1x::CompileInput("ps.1.3\nfoo r0\n", "bad.psh");
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.version_code, 13);
  // A ps.1.4 token stream whose instruction reads a register that does not exist.
  r = ps1x::CompileInput("0xffff0104, 0x00000001, 0x800f0000, 0x90e40009, 0x0000ffff\n", "bad.h");
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.version_code, 14);
}

TEST(CompileInputTest, BytecodeHexHasOneLinePerStatement) {
  EXPECT_EQ(ps1x::BytecodeHex(kMovTokens),
            "0xffff0101,\n0x00000001, 0x800f0000, 0x90e40000,\n0x0000ffff\n");
  EXPECT_EQ(ps1x::BytecodeHex({}), "");
  EXPECT_EQ(ps1x::BytecodeBytes({}), "");
}

TEST(CompileInputTest, AProgramWithoutATokenStreamSaysWhy) {
  // texld is ps.1.4's; in ps.1.1 its opcode number is tex's, so no stream can say texld.
  ps1x::CompileOptions o;
  o.skip_validation = true;
  o.emit_glsl = false;
  ps1x::CompileResult r = ps1x::Compile("ps.1.1\ntexld r0, t0\n", "x.psh", o);
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  EXPECT_TRUE(r.bytecode.empty());
  EXPECT_FALSE(r.bytecode_error.empty());
  // A program that breaks only other rules still has one.
  r = ps1x::Compile("ps.1.1\nmov r0, r1\n", "x.psh", o);
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  EXPECT_EQ(r.bytecode.size(), 5u);
  EXPECT_TRUE(r.bytecode_error.empty());
}

TEST(CompileInputTest, OptimizeOffKeepsEveryStoreAndThePixels) {
  // r1 = v0 is already on the fixed8 grid and in range, so the optimized code stores r0 = r1
  // as it is; without optimization each of the four writes runs the whole Store.
  const char shader[] = "ps.1.1\nmov r1, v0\nmov r0, r1\nmul r1, r0, v1\nadd r0, r1, r0\n";
  ps1x::CompileOptions o;
  o.precision = "fixed8";
  ps1x::CompileResult optimized = ps1x::Compile(shader, "o.psh", o);
  o.optimize = false;
  ps1x::CompileResult literal = ps1x::Compile(shader, "o.psh", o);
  ASSERT_TRUE(optimized.ok() && literal.ok()) << literal.diagnostics;
  EXPECT_NE(optimized.glsl.find("stored as it is"), std::string::npos) << optimized.glsl;
  EXPECT_EQ(literal.glsl.find("stored as it is"), std::string::npos) << literal.glsl;
  size_t stores = 0;
  for (size_t at = literal.glsl.find("ps1x_store(ra);"); at != std::string::npos;
       at = literal.glsl.find("ps1x_store(ra);", at + 1))
    ++stores;
  EXPECT_EQ(stores, 4u);
  EXPECT_FALSE(literal.spirv.empty());

  // A saved shader keeps the choice.
  ps1x::CompileResult loaded = ps1x::LoadCompiled(ps1x::SaveCompiled(literal), "o.psh");
  ASSERT_TRUE(loaded.ok()) << loaded.diagnostics;
  EXPECT_EQ(loaded.glsl, literal.glsl);
  EXPECT_EQ(loaded.spirv, literal.spirv);
  // And the cache keys it.
  ps1x::CompileOptions on;
  EXPECT_FALSE(ps1x::ShaderKey::Of(on) == ps1x::ShaderKey::Of(o));
}

}  // namespace
