// The first diverging instruction: a scripted GPU that runs a deliberately different program
// (one instruction changed) and reports its registers as the traced variant would, the
// trace-buffer decoder on hand-built buffers, and the value comparison rules.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "backend/reflection.h"
#include "runtime/compare/cross_check.h"
#include "runtime/compare/divergence.h"
#include "runtime/compare/gpu_trace.h"
#include "runtime/compare/report.h"
#include "tests/compare/load_util.h"
#include "tests/support/status.h"

namespace ps1x::compare {
namespace {

using test_util::Load;
using test_util::Model;

GpuTrace FromInterpreter(const interp::Trace& t) {
  GpuTrace g;
  g.initial.registers = t.initial;
  for (const interp::TraceStep& s : t.steps) {
    GpuTraceRecord rec;
    rec.registers = s.registers;
    rec.discarded = s.discarded;
    rec.depth_written = s.depth_written;
    rec.depth = s.depth;
    g.steps.push_back(rec);
  }
  g.completed = true;
  if (!t.discarded) g.rgba8 = t.rgba8;
  return g;
}

// The "GPU" runs `gpu_scene`'s program (same inputs, same size) with the interpreter, and
// answers a trace request with that program's TracePixel.
struct ScriptedGpu {
  const scene::LoadedScene* gpu_scene = nullptr;
  bool traces = true;
  std::function<void(interp::Output&)> perturb_frame;
  int traced_calls = 0;

  Result<GpuRun> operator()(const GpuRequest& req) {
    interp::Inputs in = gpu_scene->MakeInputs();
    in.stages = req.stages;
    GpuRun run;
    std::string error = interp::Run(gpu_scene->program, *req.model, in, &run.frame);
    if (!error.empty()) return Error{ErrorKind::kInvalidInput, error};
    if (perturb_frame) perturb_frame(run.frame);
    run.device = "scripted";
    if (req.trace) {
      ++traced_calls;
      if (!traces) {
        run.trace_error = "the device does not support fragment-shader stores";
        return run;
      }
      interp::Trace t;
      error = interp::TracePixel(gpu_scene->program, *req.model, in, req.trace_x, req.trace_y, &t);
      if (!error.empty()) return Error{ErrorKind::kInvalidInput, error};
      run.trace = FromInterpreter(t);
    }
    return run;
  }
};

// fixed8 loads def c0 = 0.5 as Round(127.5) / 255 = 128/255 (half to even) and c1 = 0.25 as
// Round(63.75) / 255 = 64/255. The reference computes r0 = 128/255, then 128/255 + 64/255 =
// 192/255 (exact in float32 up to the quantization, which returns 192/255), then mov. The
// "GPU" subtracts instead: 128/255 - 64/255 = 64/255. The first divergence is instruction 1,
// `add r0, r0, c1`, on line 5 of the shader.
const char* kReference = R"({
  "shader_source": "ps.1.1\ndef c0, 0.5, 0.5, 0.5, 0.5\ndef c1, 0.25, 0.25, 0.25, 0.25\nmov r0, c0\nadd r0, r0, c1\nmov r0, r0\n",
  "size": [2, 2]})";
const char* kWrongGpu = R"({
  "shader_source": "ps.1.1\ndef c0, 0.5, 0.5, 0.5, 0.5\ndef c1, 0.25, 0.25, 0.25, 0.25\nmov r0, c0\nsub r0, r0, c1\nmov r0, r0\n",
  "size": [2, 2]})";

TEST(DivergenceTest, NamesTheFirstDivergingInstructionWithBothValues) {
  scene::LoadedScene ref = Load(kReference), wrong = Load(kWrongGpu);
  ScriptedGpu gpu;
  gpu.gpu_scene = &wrong;
  CheckResult r;
  ASSERT_EQ(test::ErrorOf(CrossCheck(ref, Model("fixed8"), std::ref(gpu), {}, &r)), "");
  EXPECT_EQ(r.diff.mismatched, 4u);
  EXPECT_EQ(gpu.traced_calls, 1);
  ASSERT_TRUE(r.first_mismatch);
  const FirstMismatch& fm = *r.first_mismatch;
  EXPECT_EQ(fm.pixel.x, 0);
  EXPECT_EQ(fm.pixel.y, 0);
  ASSERT_TRUE(fm.first_divergence.has_value()) << fm.divergence;
  const Divergence& d = *fm.first_divergence;
  EXPECT_EQ(d.where, Divergence::Where::kInstruction);
  EXPECT_EQ(d.index, 1u);
  EXPECT_EQ(d.line, 5);
  EXPECT_EQ(d.instruction, "add r0, r0, c1");
  EXPECT_EQ(d.what, "r0");
  for (size_t c = 0; c < 4; ++c) {
    EXPECT_EQ(d.reference[c], 192.0f / 255.0f);
    EXPECT_EQ(d.gpu[c], 64.0f / 255.0f);
  }
  EXPECT_NE(fm.divergence.find("instruction 1 `add r0, r0, c1`"), std::string::npos)
      << fm.divergence;
  ASSERT_EQ(fm.gpu_trace.size(), 3u);
  EXPECT_EQ(fm.gpu_trace[1].instruction, "add r0, r0, c1");  // the reference's text
  EXPECT_EQ(fm.gpu_trace[1].value[0], 64.0f / 255.0f);

  // Text, JSON and HTML all carry it.
  const std::string text = FailureText(r);
  EXPECT_NE(text.find("first diverge at"), std::string::npos) << text;
  EXPECT_NE(text.find("gpu trace"), std::string::npos) << text;
  EXPECT_NE(text.find("  > "), std::string::npos) << text;
  auto j = CheckToJson(r);
  ASSERT_TRUE(j["first_mismatch"]["first_divergence"].is_object());
  EXPECT_EQ(j["first_mismatch"]["first_divergence"]["index"], 1);
  EXPECT_EQ(j["first_mismatch"]["first_divergence"]["line"], 5);
  EXPECT_EQ(j["first_mismatch"]["first_divergence"]["instruction"], "add r0, r0, c1");
  EXPECT_EQ(j["first_mismatch"]["first_divergence"]["what"], "r0");
  EXPECT_TRUE(j["first_mismatch"]["divergence"].is_string());
  EXPECT_EQ(j["first_mismatch"]["gpu_trace"].size(), 3u);
  EXPECT_NE(ReportHtml({r}).find("add r0, r0, c1`: r0 is"), std::string::npos);
}

// Same program on both sides, only the GPU's final frame is altered: the traces agree at
// every instruction and no instruction is named.
TEST(DivergenceTest, AgreeingTracesNameNoInstruction) {
  scene::LoadedScene ref = Load(kReference);
  ScriptedGpu gpu;
  gpu.gpu_scene = &ref;
  gpu.perturb_frame = [](interp::Output& f) { f.rgba8[0][0] ^= 1; };
  CheckResult r;
  ASSERT_EQ(test::ErrorOf(CrossCheck(ref, Model("fixed8"), std::ref(gpu), {}, &r)), "");
  ASSERT_TRUE(r.first_mismatch);
  EXPECT_FALSE(r.first_mismatch->first_divergence.has_value());
  EXPECT_NE(r.first_mismatch->divergence.find("agree with the reference at every instruction"),
            std::string::npos)
      << r.first_mismatch->divergence;
  // The traced draw reproduces the checked draw's colour (the script perturbs both alike).
  EXPECT_EQ(r.first_mismatch->divergence.find("different colour"), std::string::npos);
  EXPECT_TRUE(CheckToJson(r)["first_mismatch"]["first_divergence"].is_null());
}

// A GPU that cannot trace is reported as such.
TEST(DivergenceTest, AnUntraceableGpuIsReported) {
  scene::LoadedScene ref = Load(kReference), wrong = Load(kWrongGpu);
  ScriptedGpu gpu;
  gpu.gpu_scene = &wrong;
  gpu.traces = false;
  CheckResult r;
  ASSERT_EQ(test::ErrorOf(CrossCheck(ref, Model("fixed8"), std::ref(gpu), {}, &r)), "");
  ASSERT_TRUE(r.first_mismatch);
  EXPECT_FALSE(r.first_mismatch->first_divergence.has_value());
  EXPECT_NE(r.first_mismatch->divergence.find("fragment-shader stores"), std::string::npos);
  EXPECT_EQ(r.first_mismatch->reference_trace.size(), 3u);
  EXPECT_TRUE(r.first_mismatch->gpu_trace.empty());
}

// A different loaded colour is named before the first instruction.
TEST(DivergenceTest, LoadedColourDifferenceIsBeforeTheFirstInstruction) {
  scene::LoadedScene ls = Load(R"({"shader_source": "ps.1.1\nmov r0, v0\n", "size": [2, 2],
                                     "inputs": {"v0": [0.25, 0.5, 0.75, 1]}})");
  interp::Trace ref;
  ASSERT_EQ(interp::TracePixel(ls.program, Model("fixed8"), ls.MakeInputs(), 0, 0, &ref), "");
  GpuTrace gpu = FromInterpreter(ref);
  gpu.initial.registers.v[0][2] = 0.5f;
  auto d = FindDivergence(ls.program, nullptr, ref, gpu, true);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->where, Divergence::Where::kInputs);
  EXPECT_EQ(d->what, "v0");
  EXPECT_EQ(d->gpu[2], 0.5f);
  // Registers equal everywhere but the output code differs: the output conversion.
  gpu = FromInterpreter(ref);
  (*gpu.rgba8)[1] ^= 2;
  d = FindDivergence(ls.program, nullptr, ref, gpu, true);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->where, Divergence::Where::kOutput);
  EXPECT_FALSE(FindDivergence(ls.program, nullptr, ref, FromInterpreter(ref), true));
}

// Exact profiles: bit for bit, +0 == -0, NaN == NaN. float: relative 2^-16 (at least 1).
TEST(DivergenceTest, ValueComparison) {
  const float one_ulp = std::nextafter(0.5f, 1.0f);
  EXPECT_FALSE(SameValue(0.5f, one_ulp, true));
  EXPECT_TRUE(SameValue(0.5f, one_ulp, false));
  EXPECT_TRUE(SameValue(0.0f, -0.0f, true));
  EXPECT_TRUE(SameValue(std::nanf(""), std::nanf(""), true));
  EXPECT_FALSE(SameValue(std::nanf(""), 0.0f, false));
  // 2^-16 = 1.52587890625e-5 absolute below magnitude 1: 1e-5 passes, 2e-5 does not.
  EXPECT_TRUE(SameValue(0.25f, 0.25f + 1e-5f, false));
  EXPECT_FALSE(SameValue(0.25f, 0.25f + 2e-5f, false));
  // At magnitude 8 the allowance is 8 * 2^-16 = 1.22e-4.
  EXPECT_TRUE(SameValue(8.0f, 8.0001f, false));
  EXPECT_FALSE(SameValue(8.0f, 8.0003f, false));
}

void PutVec4(std::vector<uint8_t>& b, size_t index, const tex::Float4& v) {
  std::memcpy(b.data() + index * 16, v.data(), 16);
}

// A hand-built buffer for a 2-instruction program (backend/reflection.h layout):
// 3 + 16 * 3 = 51 vec4s.
TEST(DivergenceTest, DecodesTheTraceBufferLayout) {
  std::vector<uint8_t> b(51 * 16, 0);
  EXPECT_NE(test::ErrorOf(DecodeGpuTrace(b, 2)).find("did not run"),
            std::string::npos);  // header still zero
  const std::string short_buffer = test::ErrorOf(DecodeGpuTrace(std::span(b).first(50 * 16), 2));
  EXPECT_NE(short_buffer.find("needs 816"), std::string::npos) << short_buffer;

  PutVec4(b, 0, {1, 2, 0, 0});
  PutVec4(b, 1 + 16 * 0 + 12, {0.25f, 0.5f, 0.75f, 1});  // record 0: v0
  PutVec4(b, 1 + 16 * 1 + 3, {1, 2, 3, 4});              // record 1: r3
  PutVec4(b, 1 + 16 * 2 + 6 + 2, {-1, 0, 0.5f, 0});      // record 2: t2
  PutVec4(b, 1 + 16 * 2 + 14, {1, 0.25f, 1, 0});         // record 2: killed, depth
  PutVec4(b, 1 + 16 * 3, {0, 0.25f, 1, 1});              // end state: completed
  PutVec4(b, 2 + 16 * 3, {10, 20, 255, 0});              // output codes
  auto t = DecodeGpuTrace(b, 2);
  ASSERT_EQ(test::ErrorOf(t), "");
  EXPECT_EQ(t->initial.registers.v[0][1], 0.5f);
  ASSERT_EQ(t->steps.size(), 2u);
  EXPECT_EQ(t->steps[0].registers.r[3][3], 4.0f);
  EXPECT_EQ(t->steps[1].registers.t[2][0], -1.0f);
  EXPECT_TRUE(t->steps[1].discarded);
  EXPECT_TRUE(t->steps[1].depth_written);
  EXPECT_EQ(t->steps[1].depth, 0.25f);
  EXPECT_TRUE(t->completed);
  ASSERT_TRUE(t->rgba8);
  EXPECT_EQ((*t->rgba8)[2], 255);
  EXPECT_FALSE(DecodeGpuTrace(b, 3));  // too short for 3 instructions
  PutVec4(b, 0, {1, 5, 0, 0});
  EXPECT_FALSE(DecodeGpuTrace(b, 2));  // the header names another length
}

}  // namespace
}  // namespace ps1x::compare
