// The GLSL writer's statements (backend/glsl/writer.h): the operation order of semantics.h,
// co-issue, quirks, and the checks on unvalidated programs.
#include "backend/glsl/writer.h"

#include <gtest/gtest.h>

#include "backend/glsl/codes.h"
#include "backend/glsl/numeric_helpers.h"
#include "backend/glsl/operands.h"
#include "frontend/frontend.h"

namespace ps1x::glsl {
namespace {

ir::Program ParseOk(const std::string& text) {
  SourceFile file("test.psh", text);
  FrontendResult r = CompileText(file);
  EXPECT_TRUE(r.program) << r.diagnostics.Format(file);
  return r.program.value_or(ir::Program{});
}

std::string Glsl(const std::string& text, const char* precision, bool optimize = true) {
  ir::Program p = ParseOk(text);
  Options options;
  options.model = *ResolveNumericModel(precision, p.version.code());
  options.optimize = optimize;
  Diagnostics diags;
  auto out = Generate(p, options, diags);
  EXPECT_TRUE(out) << diags.Format(SourceFile("test.psh", text));
  return out ? out->glsl : "";
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

ir::SrcOperand Src(ir::RegFile file, int index, ir::SrcMod mod,
                   ir::Swizzle swizzle = ir::kSwizzleIdentity) {
  ir::SrcOperand s;
  s.reg = {file, uint8_t(index)};
  s.mod = mod;
  s.swizzle = swizzle;
  return s;
}

TEST(Operands, SourceModifiersInSemanticsOrder) {
  using M = ir::SrcMod;
  const auto r1 = ir::RegFile::kTemp;
  EXPECT_EQ(SourceExpr(Src(r1, 1, M::kNone), 11), "R1");
  EXPECT_EQ(SourceExpr(Src(r1, 1, M::kNeg), 11), "(-R1)");
  EXPECT_EQ(SourceExpr(Src(r1, 1, M::kBias), 11), "(R1 - 0.5)");
  EXPECT_EQ(SourceExpr(Src(r1, 1, M::kBiasNeg), 11), "(-(R1 - 0.5))");
  EXPECT_EQ(SourceExpr(Src(r1, 1, M::kBx2), 11), "(2.0 * (R1 - 0.5))");
  EXPECT_EQ(SourceExpr(Src(r1, 1, M::kBx2Neg), 11), "(-(2.0 * (R1 - 0.5)))");
  EXPECT_EQ(SourceExpr(Src(r1, 1, M::kComp), 11), "(1.0 - R1)");
  EXPECT_EQ(SourceExpr(Src(r1, 1, M::kX2), 14), "(2.0 * R1)");
  EXPECT_EQ(SourceExpr(Src(r1, 1, M::kX2Neg), 14), "(-(2.0 * R1))");
  // The swizzle applies to the register before the modifier.
  EXPECT_EQ(SourceExpr(Src(r1, 0, M::kBx2, ir::kSwizzleA), 11), "(2.0 * (R0.wwww - 0.5))");
  EXPECT_EQ(SourceExpr(Src(ir::RegFile::kTexture, 2, M::kNone, ir::kSwizzleXyw), 14),
            "ps1x_tc2.xyww");
  EXPECT_EQ(SourceExpr(Src(ir::RegFile::kTexture, 2, M::kNone), 11), "T2");
  EXPECT_EQ(MaskSuffix(ir::kMaskRgb), ".xyz");
  EXPECT_EQ(MaskSuffix(0x5), ".xz");
  EXPECT_EQ(MaskSuffix(ir::kMaskAll), "");
}

TEST(Writer, ArithmeticFollowsTheSemanticsOrder) {
  const std::string g = Glsl(
      "ps.1.1\nmad r0, v0, v1, c0\nlrp r1, v0, v1, c1\ndp3 r1.rgb, r0, r1\n+mov r1.a, r0\n"
      "mul r0, r0, r1\n",
      "float");
  EXPECT_TRUE(Has(g, "precise vec4 ra = ((V0 * V1) + C0);")) << g;
  EXPECT_TRUE(Has(g, "precise vec4 ra = ((V0 * V1) + ((1.0 - V0) * C1));")) << g;
  EXPECT_TRUE(Has(g, "precise vec4 ra = vec4(((R0.x * R1.x) + (R0.y * R1.y)) + (R0.z * R1.z));"))
      << g;
  // float: a register write is a plain assignment.
  EXPECT_FALSE(Has(g, "ps1x_store")) << g;
}

TEST(Writer, ShiftThenSaturateThenStore) {
  const std::string g = Glsl("ps.1.1\nadd_x4_sat r0, v0, v1\n", "fixed8", /*optimize=*/false);
  const size_t shift = g.find("ra = ra * 4.0;");
  const size_t sat = g.find("ra = ps1x_saturate(ra);");
  const size_t store = g.find("ra = ps1x_store(ra);");
  ASSERT_NE(shift, std::string::npos) << g;
  ASSERT_NE(sat, std::string::npos) << g;
  ASSERT_NE(store, std::string::npos) << g;
  EXPECT_LT(shift, sat);
  EXPECT_LT(sat, store);
  EXPECT_TRUE(Has(Glsl("ps.1.4\nmul_d8 r0, v0, v1\n", "float"), "ra = ra * 0.125;"));
}

// The value analysis leaves out the steps that cannot change a value (mov of a stored
// register: both; mul of two values in [-1, 1]: the clamp; add: neither); --no-optimize keeps
// the whole Store everywhere.
TEST(Writer, StoresKeepOnlyTheStepsThatCanChangeTheValue) {
  const std::string shader = "ps.1.1\nmov r1, v0\nmov r0, r1\nmul r1, r0, v1\nadd r0, r1, r0\n";
  // fixed8's grid with rounding half up: the same plans, on values (no code domain).
  const std::string optimized = Glsl(shader, "range=1,step=1/255,round=up");
  EXPECT_TRUE(Has(optimized,
                  "// mov r0, r1\n  {\n    precise vec4 ra = R1;\n"
                  "    // stored as it is: within [-1.0, 1.0] and on the grid\n"
                  "    R0 = ra;\n"));
  EXPECT_TRUE(
      Has(optimized, "    // no range clamp: within [-1.0, 1.0]\n    ra = ps1x_quantize_r(ra);\n"));
  EXPECT_TRUE(Has(optimized, "    precise vec4 ra = (R1 + R0);\n    ra = ps1x_store(ra);\n"));
  const std::string literal = Glsl(shader, "fixed8", false);
  size_t stores = 0;
  for (size_t at = literal.find("ra = ps1x_store(ra);"); at != std::string::npos;
       at = literal.find("ra = ps1x_store(ra);", at + 1))
    ++stores;
  EXPECT_EQ(stores, 4u);
  EXPECT_FALSE(Has(literal, "stored as it is") || Has(literal, "no range clamp"));
  // A shader none of whose writes needs a Store declares no Store helper.
  EXPECT_FALSE(Has(Glsl("ps.1.1\nmov r0, v0\n", "fixed8"), "ps1x_store"));
}

// fixed8 (S = 255, odd): the same instructions on integer codes (code_domain.h). mov: a whole
// code as it is; mul: the product of codes times the float nearest to 1/255, rounded, no clamp;
// add: a sum of codes in [0, 510], exact, clamped to the range's upper code only. Every write
// keeps value and code.
TEST(Writer, Fixed8ArithmeticRunsOnCodes) {
  const std::string shader = "ps.1.1\nmov r1, v0\nmov r0, r1\nmul r1, r0, v1\nadd r0, r1, r0\n";
  const std::string g = Glsl(shader, "fixed8");
  EXPECT_TRUE(Has(g, "precise vec4 QV0 = roundEven(ps1x_saturate(ps1x_v0) * 255.0);")) << g;
  EXPECT_TRUE(Has(g, "precise vec4 V0 = fma(QV0, vec4(0.003921509), QV0 * 5.983839e-08);")) << g;
  EXPECT_TRUE(Has(g,
                  "// mov r0, r1\n  {\n    // on codes: whole numbers, exact\n"
                  "    precise vec4 ra = QR1;\n"
                  "    // stored as it is: within [-1.0, 1.0] and on the grid\n"
                  "    QR0 = ra;\n"))
      << g;
  EXPECT_TRUE(Has(g,
                  "    precise vec4 ra = ((QR0 * QV1) * 0.003921569);\n"
                  "    ra = roundEven(ra);\n    // no range clamp: within [-1.0, 1.0]\n"))
      << g;
  EXPECT_TRUE(Has(g,
                  "    precise vec4 ra = (QR1 + QR0);\n    // no quantization: on the grid\n"
                  "    ra = min(ra, vec4(255.0));\n"))
      << g;
  EXPECT_TRUE(Has(g,
                  "    precise vec4 rav = fma(ra, vec4(0.003921509), ra * 5.983839e-08);\n"
                  "    R0 = rav;\n"))
      << g;
  // Values where codes have ties (_bias, _d2), and everywhere without the analysis.
  const std::string bias = Glsl("ps.1.1\nmul r0, v0_bias, v1\nadd_d2 r0, r0, v1\n", "fixed8");
  EXPECT_FALSE(Has(bias, "on codes")) << bias;
  EXPECT_FALSE(Has(bias, "QR0")) << bias;
  EXPECT_FALSE(Has(Glsl(shader, "fixed8", false), "QR0"));
  EXPECT_FALSE(Has(Glsl(shader, "fixed12"), "QR0"));
}

TEST(Writer, CoissuedHalvesReadBeforeEitherWrites) {
  // mov r0.rgb, r0.a + mov r0.a, r0.b: the alpha half must read r0.b before the colour half
  // replaces it.
  const std::string g = Glsl("ps.1.1\nmov r0, v0\nmov r0.rgb, r0.a\n+mov r0.a, r0.b\n", "float");
  const size_t rb = g.find("precise vec4 rb = R0.zzzz;");
  const size_t write_rgb = g.find("R0.xyz = ra.xyz;");
  const size_t write_a = g.find("R0.w = rb.w;");
  ASSERT_NE(rb, std::string::npos) << g;
  ASSERT_NE(write_rgb, std::string::npos) << g;
  ASSERT_NE(write_a, std::string::npos) << g;
  EXPECT_LT(rb, write_rgb);
  EXPECT_LT(write_rgb, write_a);
}

TEST(Writer, CoissuedCndQuirkOnlyInQuirkProfiles) {
  const std::string text =
      "ps.1.1\nmov r0, v0\nmov r1.a, r0.a\n+cnd r1.rgb, r0.a, v0, v1\nmov r0, r1\n";
  // fixed8 enables quirk_coissued_cnd_selects_src1: the colour cnd becomes a copy of src1.
  const std::string quirk = Glsl(text, "fixed8");
  EXPECT_TRUE(Has(quirk, "precise vec4 rb = QV0;")) << quirk;  // on codes
  EXPECT_FALSE(Has(quirk, "greaterThan")) << quirk;
  const std::string plain = Glsl(text, "float");
  EXPECT_TRUE(Has(plain, "precise vec4 rb = mix(V1, V0, greaterThan(R0.wwww, vec4(0.5)));"))
      << plain;
}

TEST(Writer, CmpSelectsOnGreaterOrEqualZero) {
  const std::string g = Glsl("ps.1.2\ndef c0, 0, 0, 0, 0\ncmp r0, v0_bias, v0, c0\n", "float");
  EXPECT_TRUE(
      Has(g, "precise vec4 ra = mix(C0, V0, greaterThan((V0 - 0.5), vec4(-1.1754944e-38)));"))
      << g;
}

TEST(Writer, Ps14DivideModifiersUseTheZeroRule) {
  const std::string g = Glsl(
      "ps.1.4\ntexld r0, t0_dw.xyw\ntexcrd r1.rgb, t1\n"
      "phase\ntexld r2, r1_dz\ntexcrd r3.rg, t2_dw.xyw\n"
      "mul r0, r2, r3.r\n",
      "fixed12");
  EXPECT_TRUE(Has(g, "precise vec4 v = ps1x_tc0.xyww;")) << g;
  EXPECT_TRUE(Has(g, "precise float d = v.w;")) << g;
  EXPECT_TRUE(Has(g, "precise float d = v.z;")) << g;
  EXPECT_TRUE(Has(g, "v.xy = (abs(d) < 1.1754944e-38) ? vec2(1.0) : (v.xy / vec2(d));")) << g;
  // texcrd quantizes its coordinates in fixed12 and writes only .rg.
  EXPECT_TRUE(Has(g, "precise vec4 r = ps1x_quantize(v);")) << g;
  EXPECT_TRUE(Has(g, "R3.xy = r.xy;")) << g;
}

TEST(Writer, OutputIsQuantizedTo8BitsBeforeTheUnormWrite) {
  const std::string g = Glsl("ps.1.1\nmov r0, v0\n", "float");
  EXPECT_TRUE(Has(g,
                  "precise vec4 o = ps1x_saturate(R0);\n"
                  "  precise vec4 k = roundEven(o * 255.0);\n"
                  "  precise vec4 u = " +
                      DequantizeExpr(255.0f, "k") +
                      ";\n"
                      "  ps1x_out = u;\n"))
      << g;
}

// In fixed8 every register write is a grid value of step 1/255, so Saturate(r0) is already
// Dequantize(code) and the shader writes it as it is; fog, the alpha test and --no-optimize keep
// the codes.
TEST(Writer, OutputOfAGridValueIsWrittenAsItIs) {
  const std::string text = "ps.1.1\nmul r0, v0, c0\n";
  const std::string g = Glsl(text, "fixed8");
  EXPECT_TRUE(Has(g, "  precise vec4 o = ps1x_saturate(R0);\n  ps1x_out = o;\n")) << g;
  EXPECT_FALSE(Has(g, "roundEven(o * 255.0)")) << g;
  for (const char* precision : {"fixed12", "clamp"})
    EXPECT_TRUE(Has(Glsl(text, precision), "precise vec4 k = roundEven(o * 255.0);")) << precision;
  EXPECT_TRUE(Has(Glsl(text, "fixed8", false), "precise vec4 k = roundEven(o * 255.0);"));
  ir::Program p = ParseOk(text);
  Options options;
  options.model = *ResolveNumericModel("fixed8", 11);
  options.post.alpha = backend::AlphaFunc::kGreater;
  Diagnostics diags;
  auto out = Generate(p, options, diags);
  ASSERT_TRUE(out);
  EXPECT_TRUE(Has(out->glsl, "precise vec4 k = roundEven(o * 255.0);")) << out->glsl;
}

// Constants known when compiled are compiled in, loaded (clamped to [-1, 1], quantized in
// fixed8: 0.3 is code round(76.5) = 76, 76/255 = 0.298039228), and leave the uniform block; a
// `def` of the same register wins.
TEST(Writer, KnownConstantsAreCompiledInAsDefs) {
  ir::Program p = ParseOk("ps.1.1\ndef c1, 0.5, 0.5, 0.5, 0.5\nmul r0, c0, c1\nadd r0, r0, c2\n");
  Options options;
  options.model = *ResolveNumericModel("fixed8", 11);
  options.constants[0] = std::array<float, 4>{0.3f, 2.0f, -7.0f, 0.0f};
  options.constants[1] = std::array<float, 4>{0.1f, 0.1f, 0.1f, 0.1f};
  Diagnostics diags;
  auto out = Generate(p, options, diags);
  ASSERT_TRUE(out);
  const std::string& g = out->glsl;
  EXPECT_TRUE(Has(g, "precise vec4 C0 = vec4(0.29803923, 1.0, -1.0, 0.0);  // known when compiled"))
      << g;
  EXPECT_TRUE(Has(g, "precise vec4 C1 = vec4(0.5019608, 0.5019608, 0.5019608, 0.5019608);  // def"))
      << g;
  EXPECT_FALSE(Has(g, "ps1x_u.c[0]")) << g;
  EXPECT_TRUE(Has(g, "ps1x_u.c[2]")) << g;
  ASSERT_EQ(out->reflection.constants.size(), 1u);
  EXPECT_EQ(out->reflection.constants[0].index, 2);
  // The product of two known values in [-1, 1] needs no clamp.
  EXPECT_TRUE(Has(g, "// no range clamp")) << g;
}

// The draw's facts (Options::facts): v0 and t0 known are compiled in (v0 loaded: saturated, and
// 0.25 is on fixed12's grid of 1/4096) and are no inputs; t3 stays one. Known, texcrd gives the
// grid values (0.5, 3, -2), and their sums with v0 are grid values within [-8, 8 - 1/4096]
// (fixed12 adds grid values exactly); a fetch from an rgba8 stage is one in [0, 1].
TEST(Writer, KnownInputsAndTexturesSpecializeTheShader) {
  ir::Program p =
      ParseOk("ps.1.4\ntexcrd r1.rgb, t0\ntexld r2, t3\nadd r0.rgb, r1, v0\nmov r0.a, r2\n");
  Options options;
  options.model = *ResolveNumericModel("fixed12", 14);
  options.facts.colors[0] = std::array<float, 4>{0.25f, 2.0f, -1.0f, 1.0f};
  options.facts.texcoords[0] = std::array<float, 4>{0.5f, 3.0f, -2.0f, 1.0f};
  options.facts.fetch[2] = {0.0f, 1.0f};
  Diagnostics diags;
  auto out = Generate(p, options, diags);
  ASSERT_TRUE(out);
  const std::string& g = out->glsl;
  EXPECT_TRUE(
      Has(g, "precise vec4 ps1x_tc0 = vec4(0.5, 3.0, -2.0, 1.0);  // known when compiled\n"))
      << g;
  EXPECT_TRUE(
      Has(g, "precise vec4 V0 = vec4(0.25, 1.0, 0.0, 1.0);  // known when compiled, loaded\n"))
      << g;
  EXPECT_FALSE(Has(g, "in vec4 ps1x_tc0")) << g;
  EXPECT_FALSE(Has(g, "in vec4 ps1x_v0")) << g;
  EXPECT_TRUE(Has(g, "in vec4 ps1x_tc3")) << g;
  ASSERT_EQ(out->reflection.inputs.size(), 1u);
  EXPECT_EQ(out->reflection.inputs[0].Name(), "t3");
  // Every write is stored as it is.
  EXPECT_FALSE(Has(g, "ps1x_store")) << g;
  const std::string after_texld = g.substr(g.find("// texld r2, t3"));
  EXPECT_TRUE(Has(after_texld.substr(0, after_texld.find("// add")), "stored as it is")) << g;
  EXPECT_TRUE(Has(g.substr(g.find("// add r0.rgb, r1, v0")), "stored as it is")) << g;

  // Without the facts: the inputs are read and the sum is clamped.
  options.facts = {};
  auto plain = Generate(p, options, diags);
  ASSERT_TRUE(plain);
  EXPECT_TRUE(Has(plain->glsl, "in vec4 ps1x_tc0"));
  EXPECT_TRUE(Has(plain->glsl, "in vec4 ps1x_v0"));
  EXPECT_EQ(plain->reflection.inputs.size(), 3u);
  const std::string& pg = plain->glsl;
  const size_t add = pg.find("// add r0.rgb, r1, v0");
  EXPECT_TRUE(Has(pg.substr(add, pg.find("// mov r0.a") - add), "ra = ps1x_store(ra);")) << pg;
}

TEST(Writer, TexkillDiscardsAfterTheLastInstruction) {
  const std::string g = Glsl("ps.1.1\ntexkill t0\nmov r0, v0\n", "float");
  const size_t flag =
      g.find("if (any(lessThanEqual(ps1x_tc0.xyz, vec3(-1.1754944e-38)))) ps1x_killed = true;");
  const size_t discard = g.find("if (ps1x_killed) discard;");
  const size_t last = g.find("// mov r0, v0");
  ASSERT_NE(flag, std::string::npos) << g;
  ASSERT_NE(discard, std::string::npos) << g;
  EXPECT_LT(last, discard);
}

TEST(Writer, EachInstructionIsCommentedWithItsCanonicalText) {
  const std::string g = Glsl("ps.1.1\nTEX T0\n  MUL_x2  r0,t0,   V0_BX2\n", "float");
  EXPECT_TRUE(Has(g, "  // tex t0\n")) << g;
  EXPECT_TRUE(Has(g, "  // mul_x2 r0, t0, v0_bx2\n")) << g;
}

TEST(Writer, RejectsAnUnvalidatedProgram) {
  ir::Program p;
  p.version = {1, 1};
  ir::Instruction mov;
  mov.op = ir::Opcode::kMov;
  mov.has_dst = true;
  mov.num_src = 1;
  mov.dst.reg = {ir::RegFile::kTemp, 0};
  mov.src[0].reg = {ir::RegFile::kTemp, 9};  // no r9 in any version
  mov.coissue = true;                        // and nothing to pair with
  p.instructions.push_back(mov);
  Diagnostics diags;
  EXPECT_FALSE(Generate(p, Options{}, diags));
  ASSERT_EQ(diags.error_count(), 2u);
  for (const Diagnostic& d : diags.list()) EXPECT_EQ(d.code, kUnsupportedProgram);

  // A terminator without its pads.
  ir::Program q = ParseOk("ps.1.1\ntex t0\ntexm3x2pad t1, t0\ntexm3x2tex t2, t0\nmov r0, t2\n");
  q.instructions.erase(q.instructions.begin() + 1);
  Diagnostics diags2;
  EXPECT_FALSE(Generate(q, Options{}, diags2));
  EXPECT_EQ(diags2.error_count(), 1u);
}

TEST(Writer, RejectsAProjectionCountNoTextureHas) {
  ir::Program p = ParseOk("ps.1.1\ntex t0\nmov r0, t0\n");
  Options options;
  options.variant.projected[0] = 5;
  Diagnostics diags;
  EXPECT_FALSE(Generate(p, options, diags));
  ASSERT_EQ(diags.error_count(), 1u);
  EXPECT_EQ(diags.list()[0].code, kInvalidVariant);
}

}  // namespace
}  // namespace ps1x::glsl
