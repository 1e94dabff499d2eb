// Arbitrary (mostly invalid) IR never crashes the writer: Generate either rejects the
// program with E30xx diagnostics or returns GLSL that glslang compiles.
#include <gtest/gtest.h>

#include <random>

#include "backend/glsl/writer.h"
#include "backend/spirv/compiler.h"

namespace ps1x {
namespace {

ir::Program RandomProgram(std::mt19937& rng) {
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  ir::Program p;
  p.version = {1, uint8_t(pick(0, 4))};
  const int v = p.version.code();
  std::vector<ir::Opcode> ops;
  for (size_t o = 0; o < ir::kOpcodeCount; ++o) ops.push_back(ir::Opcode(o));
  for (int d = pick(0, 2); d > 0; --d) {
    ir::Constant c;
    c.index = uint8_t(pick(0, 7));
    c.value = {float(pick(-3, 3)) / 2, 0.25f, -0.75f, 1.0f};
    p.defs.push_back(c);
  }
  const int n = pick(1, 8);
  for (int i = 0; i < n; ++i) {
    ir::Instruction inst;
    inst.op = ops[size_t(pick(0, int(ops.size()) - 1))];
    const ir::OpcodeInfo& info = ir::Info(inst.op);
    inst.has_dst = info.has_dst;
    inst.num_src = info.num_src;
    inst.coissue = pick(0, 5) == 0;
    inst.shift = int8_t(pick(-3, 3));
    inst.saturate = pick(0, 1);
    inst.dst.reg = {ir::RegFile(pick(0, 3)), uint8_t(pick(0, 6))};
    inst.dst.mask = uint8_t(pick(1, 15));
    for (int s = 0; s < inst.num_src; ++s) {
      inst.src[s].reg = {ir::RegFile(pick(0, 3)), uint8_t(pick(0, 8))};
      inst.src[s].swizzle = uint8_t(pick(0, 255));
      inst.src[s].mod = ir::SrcMod(pick(0, 10));
    }
    p.instructions.push_back(inst);
  }
  if (v == 14 && pick(0, 1)) p.phase_index = pick(0, n);
  return p;
}

TEST(RandomIr, NeverCrashesAndWhatItAcceptsCompiles) {
  std::mt19937 rng(12345);
  int accepted = 0, rejected = 0;
  for (int iter = 0; iter < 3000; ++iter) {
    ir::Program p = RandomProgram(rng);
    glsl::Options options;
    options.model = *ResolveNumericModel(iter % 2 ? "fixed8" : "float", p.version.code());
    options.variant.type[iter % 6] = TextureType(iter % 4);
    options.variant.projected[(iter + 1) % 6] = uint8_t(iter % 3 == 0 ? 4 : 0);
    Diagnostics diags;
    auto out = glsl::Generate(p, options, diags);
    if (!out) {
      EXPECT_TRUE(diags.HasErrors());
      ++rejected;
      continue;
    }
    ++accepted;
    Diagnostics spv;
    auto words = spirv::CompileFragment(out->glsl, {}, spv);
    ASSERT_TRUE(words) << spv.Format(SourceFile("generated.frag", out->glsl)) << "\n" << out->glsl;
  }
  // Both outcomes occur, so the test exercises the checks and the printer.
  EXPECT_GT(accepted, 50);
  EXPECT_GT(rejected, 50);
}

}  // namespace
}  // namespace ps1x
