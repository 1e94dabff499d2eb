// The traced variant on the device: the traced draw gives the same image as the untraced
// one, and the trace buffer holds, bit for bit, the registers the reference interpreter's
// TracePixel computes for that pixel on the inputs the GPU captured (fixed8).
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <string>

#include "backend/glsl/writer.h"
#include "backend/reflection.h"
#include "backend/spirv/compiler.h"
#include "frontend/frontend.h"
#include "runtime/interpreter/interpreter.h"
#include "runtime/vulkan/reflection_request.h"
#include "tests/vulkan/vulkan_test_env.h"

namespace ps1x::vulkan::testing {
namespace {

class TraceTest : public VulkanTest {
 public:
  DrawResult Draw(const DrawRequest& request) { return MustDraw(request); }
};

constexpr uint32_t kW = 4, kH = 4, kX = 1, kY = 2;

struct Translated {
  std::unique_ptr<ir::Program> program;
  NumericModel model;
  std::vector<uint32_t> spirv;
  backend::Reflection reflection;
};

Translated Translate(const std::string& text, std::optional<glsl::TraceOptions> trace) {
  Translated t;
  SourceFile file("trace.psh", text);
  FrontendResult fe = CompileText(file);
  EXPECT_TRUE(fe.program.has_value()) << fe.diagnostics.Format(file);
  if (!fe.program) return t;
  t.model = *ResolveNumericModel("fixed8", fe.program->version.code());
  glsl::Options options;
  options.model = t.model;
  options.trace = trace;
  Diagnostics diags;
  auto out = glsl::Generate(*fe.program, options, diags);
  EXPECT_TRUE(out.has_value()) << diags.Format(file);
  if (!out) return t;
  auto words = spirv::CompileFragment(out->glsl, {}, diags);
  EXPECT_TRUE(words.has_value()) << diags.Format(file);
  if (!words) return t;
  t.program = std::make_unique<ir::Program>(std::move(*fe.program));
  t.spirv = *words;
  t.reflection = out->reflection;
  return t;
}

ShaderBindings Bindings() {
  ShaderBindings b;
  b.colors[0] =
      InputGradient{{0.1f, 0.9f, 0.3f, 0.8f}, {0.7f, 0.2f, 0.6f, 0.4f}, {0.3f, 0.5f, 0.95f, 0.1f}};
  b.colors[1] =
      InputGradient{{0.5f, 0.4f, 0.3f, 0.2f}, {0.1f, 0.8f, 0.2f, 0.9f}, {0.6f, 0.1f, 0.7f, 0.3f}};
  for (int i = 0; i < 6; ++i)
    b.texcoords[size_t(i)] = InputGradient{{0.05f * float(i), 0.1f, 0.2f, 1},
                                           {0.9f, 0.3f + 0.1f * float(i), 0.4f, 1},
                                           {0.2f, 0.85f, 0.7f - 0.1f * float(i), 1}};
  b.constants[0] = {0.3f, -0.6f, 0.55f, 0.25f};
  b.constants[1] = {0.7f, 0.45f, -0.2f, 0.9f};
  auto tex = std::make_shared<tex::Texture>();
  tex->width = 4;
  tex->height = 4;
  for (int i = 0; i < 16; ++i)
    tex->texels.push_back({float(i * 13 % 256) / 255.0f, float(i * 37 % 256) / 255.0f,
                           float(255 - i * 11) / 255.0f, float(i * 5) / 255.0f});
  for (int s = 0; s < 2; ++s) b.stages[size_t(s)].texture = tex;
  return b;
}

tex::Float4 Vec4At(const std::vector<uint8_t>& bytes, size_t index) {
  tex::Float4 v{};
  if ((index + 1) * 16 <= bytes.size()) std::memcpy(v.data(), bytes.data() + index * 16, 16);
  return v;
}

bool SameBits(const tex::Float4& a, const tex::Float4& b) {
  return std::memcmp(a.data(), b.data(), 16) == 0;
}

void CheckShader(TraceTest& test, const std::string& text) {
  SCOPED_TRACE(text);
  Translated plain = Translate(text, std::nullopt);
  Translated traced = Translate(text, glsl::TraceOptions{kX, kY});
  ASSERT_TRUE(plain.program && traced.program);
  const ShaderBindings b = Bindings();
  auto plain_req = MakeDrawRequest(plain.reflection, plain.spirv, b, kW, kH);
  auto traced_req = MakeDrawRequest(traced.reflection, traced.spirv, b, kW, kH);
  ASSERT_TRUE(plain_req.ok() && traced_req.ok());
  EXPECT_FALSE(plain_req->storage.has_value());
  ASSERT_TRUE(traced_req->storage.has_value());
  EXPECT_EQ(traced_req->storage->binding, backend::kTraceBinding);
  traced_req->capture_inputs = true;
  DrawResult p = test.Draw(*plain_req);
  DrawResult t = test.Draw(*traced_req);
  // Only extra stores: the same image.
  EXPECT_EQ(p.rgba8, t.rgba8);
  EXPECT_EQ(p.discarded, t.discarded);
  EXPECT_EQ(p.depth, t.depth);
  ASSERT_EQ(t.storage.size(), traced.reflection.trace.size);

  // The reference on the captured inputs.
  interp::Inputs in;
  in.width = int(kW);
  in.height = int(kH);
  for (const CapturedInput& c : t.inputs) {
    const int index = c.name[1] - '0';
    if (c.name[0] == 'v')
      in.colors[size_t(index)].pixels = c.values;
    else
      in.texcoords[size_t(index)].pixels = c.values;
  }
  in.constants = b.constants;
  in.stages = b.stages;
  interp::Trace ref;
  ASSERT_EQ(interp::TracePixel(*traced.program, traced.model, in, int(kX), int(kY), &ref), "");

  const size_t n = traced.program->instructions.size();
  ASSERT_EQ(ref.steps.size(), n);
  EXPECT_EQ(Vec4At(t.storage, 0), (tex::Float4{1, float(n), 0, 0}));
  int compared = 0;
  for (size_t k = 0; k < n; ++k) {
    const ir::Instruction& inst = traced.program->instructions[k];
    if (!inst.has_dst || inst.op == ir::Opcode::kTexkill || inst.op == ir::Opcode::kTexdepth)
      continue;
    const size_t base = backend::TraceRecordBase(uint32_t(k + 1));
    const int i = inst.dst.reg.index;
    tex::Float4 gpu, cpu;
    if (inst.dst.reg.file == ir::RegFile::kTemp) {
      gpu = Vec4At(t.storage, base + backend::kTraceSlotR + size_t(i));
      cpu = ref.steps[k].registers.r[size_t(i)];
    } else {
      gpu = Vec4At(t.storage, base + backend::kTraceSlotT + size_t(i));
      cpu = ref.steps[k].registers.t[size_t(i)];
    }
    EXPECT_TRUE(SameBits(gpu, cpu)) << "instruction " << k << ": gpu (" << gpu[0] << ", " << gpu[1]
                                    << ", " << gpu[2] << ", " << gpu[3] << ") cpu (" << cpu[0]
                                    << ", " << cpu[1] << ", " << cpu[2] << ", " << cpu[3] << ")";
    ++compared;
  }
  EXPECT_GT(compared, 1);
  // The end state and the output codes: the interpreter's and the image's.
  const size_t end = backend::TraceRecordBase(uint32_t(n + 1));
  EXPECT_EQ(Vec4At(t.storage, end)[3], 1.0f);
  ASSERT_FALSE(ref.discarded);
  const tex::Float4 codes = Vec4At(t.storage, end + 1);
  const size_t pixel = (size_t(kY) * kW + kX) * 4;
  for (size_t c = 0; c < 4; ++c) {
    EXPECT_EQ(codes[c], float(ref.rgba8[c]));
    EXPECT_EQ(t.rgba8[pixel + c], ref.rgba8[c]);
  }
  // Another pixel's fragment stored nothing: everything past the buffer's records that no
  // shader line writes is still zero (record 0's unused slot 15).
  EXPECT_EQ(Vec4At(t.storage, backend::TraceRecordBase(0) + 15), (tex::Float4{0, 0, 0, 0}));
}

TEST_F(TraceTest, Ps11TextureArithmeticAndPairMatchTheInterpreter) {
  CheckShader(*this,
              "ps.1.1\ntex t0\nmul r0, t0, v0\nadd r1.rgb, r0, c0\n+mov r1.a, v1.a\n"
              "lrp r0, r1, r0, c1\n");
}

TEST_F(TraceTest, Ps11TexcoordKillAndShiftMatchTheInterpreter) {
  CheckShader(*this,
              "ps.1.1\ntexcoord t0\ntexkill t1\nmul_x2 r0, t0, v0\nmad_sat r0, r0, c0, v1\n");
}

TEST_F(TraceTest, Ps14PhasesMatchTheInterpreter) {
  CheckShader(*this,
              "ps.1.4\ntexcrd r0.rgb, t0\ntexld r1, t1\nmad r0.rgb, r0, r1_bx2, c0\n"
              "+mov r0.a, r1.a\nphase\ntexld r1, r0\ndp3 r2, r1, c1\ncmp r0, r2, r1, c0\n");
}

}  // namespace
}  // namespace ps1x::vulkan::testing
