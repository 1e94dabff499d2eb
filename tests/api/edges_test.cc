// The edges of the embedding API: the size limit before any copy, no exception leaving a
// call, explicit numeric profiles, the version of a failed compile. Public headers only.
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "ps1x/ps1x.h"
#include "ps1x/ps1x_vulkan.h"

#if defined(__SANITIZE_ADDRESS__)
#define PS1X_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PS1X_TEST_ASAN 1
#endif
#endif

namespace {

// Every function of the headers is declared noexcept, so nothing can leave one (the
// arguments are declval'd: building a default CompileOptions may itself throw).
template <typename T>
T&& Arg() noexcept;  // as std::declval: only named in unevaluated operands
static_assert(noexcept(ps1x::Compile(Arg<std::string_view>(), Arg<std::string_view>(),
                                     Arg<const ps1x::CompileOptions&>())));
static_assert(noexcept(ps1x::CompileBytecode(Arg<std::span<const uint32_t>>(),
                                             Arg<std::string_view>(),
                                             Arg<const ps1x::CompileOptions&>())));
static_assert(noexcept(ps1x::CompileBytecode(Arg<std::span<const std::byte>>(),
                                             Arg<std::string_view>(),
                                             Arg<const ps1x::CompileOptions&>())));
static_assert(noexcept(ps1x::ResolvePrecision(Arg<std::string_view>(), 11, nullptr)));
static_assert(noexcept(ps1x::DisassembleSpirv(Arg<const std::vector<uint32_t>&>(), nullptr)));
static_assert(noexcept(ps1x::RunStatusName(ps1x::RunStatus::kOk)));
static_assert(noexcept(ps1x::RunReference(Arg<const ps1x::Shader&>(),
                                          Arg<const ps1x::DrawInputs&>(),
                                          Arg<const ps1x::ReferenceOptions&>())));
static_assert(noexcept(ps1x::CreateDevice(Arg<const ps1x::DeviceOptions&>())));
static_assert(noexcept(ps1x::DescribeDevice(Arg<const ps1x::Device&>())));
static_assert(noexcept(ps1x::RunVulkan(Arg<ps1x::Device&>(), Arg<const ps1x::Shader&>(),
                                       Arg<const ps1x::DrawInputs&>(),
                                       Arg<const ps1x::VulkanOptions&>())));
static_assert(noexcept(ps1x::RunScene(Arg<const std::string&>(), Arg<const ps1x::SceneOptions&>(),
                                      nullptr)));
static_assert(noexcept(ps1x::RunSceneText(Arg<const std::string&>(), Arg<std::string>(),
                                          Arg<const ps1x::SceneOptions&>(), nullptr)));
static_assert(noexcept(ps1x::CheckScene(Arg<const std::string&>(), Arg<const ps1x::CheckOptions&>(),
                                        nullptr)));
static_assert(noexcept(ps1x::WrapDevice(Arg<const ps1x::VulkanHandles&>())));
static_assert(noexcept(ps1x::HandlesOf(Arg<const ps1x::Device&>())));
static_assert(noexcept(ps1x::VersionString()));

// The first message of a result, or an empty one.
ps1x::Message First(const ps1x::CompileResult& r) {
  return r.messages.empty() ? ps1x::Message{} : r.messages[0];
}

TEST(ApiEdges, OverLimitSourceIsRejectedBeforeItIsRead) {
  // 256 MiB of address space that may not be read: reading or copying one byte of it would
  // end the test with SIGSEGV, so passing shows that only the size was looked at.
  const size_t size = size_t(256) << 20;
  void* p = mmap(nullptr, size, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  ASSERT_NE(p, MAP_FAILED);
  for (size_t n : {size, (size_t(64) << 20) + 1}) {
    ps1x::CompileResult r =
        ps1x::Compile(std::string_view(static_cast<const char*>(p), n), "big.psh");
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.errors, 1u);
    EXPECT_EQ(r.version_code, 0);
    EXPECT_EQ(First(r).code, "E1025");
    EXPECT_EQ(First(r).text, "the shader source is larger than 64 MiB");
    EXPECT_EQ(r.diagnostics.rfind("big.psh:1:1: error: the shader source is larger than 64 MiB", 0),
              0u)
        << r.diagnostics;
  }
  munmap(p, size);
}

TEST(ApiEdges, VersionCodeOfAFailedCompile) {
  // The header's encoding: major * 10 + minor once the version line was read.
  struct Case {
    const char* source;
    int version;
  };
  const Case cases[] = {
      {"ps.1.1\nmov r0, r5\n", 11},                    // validation: ps.1.1 has r0 and r1 only
      {"; a comment\n\nps_1_3\nfrobnicate r0\n", 13},  // parse error after the version
      {"PS.1.4\ntexld r0, t9\n", 14},                  // t9 does not exist
      {"ps.1.0\nmov r0, c9\n", 10},                    // ps.1.0 has c0..c7
      {"mov r0, v0\n", 0},                             // no version line
      {"ps.2.0\nmov r0, v0\n", 0},                     // not a version ps1x reads
  };
  for (const Case& c : cases) {
    ps1x::CompileResult r = ps1x::Compile(c.source, "v.psh");
    EXPECT_FALSE(r.ok()) << c.source;
    EXPECT_EQ(r.version_code, c.version) << c.source;
  }

  // Options that do not fit a shader that is itself fine: the version was read.
  ps1x::CompileOptions options;
  options.projected[0] = 5;
  EXPECT_EQ(ps1x::Compile("ps.1.2\ntex t0\nmov r0, t0\n", "p.psh", options).version_code, 12);

  // A token stream: D3DPS_VERSION(1, 3) = 0xFFFF0103, then an opcode that does not exist.
  const std::vector<uint32_t> tokens{0xFFFF0103u, 0x000000F0u, 0x0000FFFFu};
  ps1x::CompileResult b = ps1x::CompileBytecode(tokens, "t.pso");
  EXPECT_FALSE(b.ok());
  EXPECT_EQ(b.version_code, 13);
  // The same as little-endian bytes.
  std::vector<std::byte> bytes;
  for (uint32_t t : tokens)
    for (int i = 0; i < 4; ++i) bytes.push_back(std::byte((t >> (8 * i)) & 0xFF));
  b = ps1x::CompileBytecode(std::span<const std::byte>(bytes), "t.pso");
  EXPECT_FALSE(b.ok());
  EXPECT_EQ(b.version_code, 13);
  // A vertex shader's version token (0xFFFE0101) is no pixel shader version.
  EXPECT_EQ(
      ps1x::CompileBytecode(std::vector<uint32_t>{0xFFFE0101u, 0x0000FFFFu}, "vs.pso").version_code,
      0);
}

// mov r0, c0 with c0 = (0.8, 0.4, -0.5, 1) defined in the shader.
constexpr const char* kMovShader = "ps.1.4\ndef c0, 0.8, 0.4, -0.5, 1.0\nmov r0, c0\n";

ps1x::CompileResult CompileWith(const ps1x::NumericProfile& p, const char* source = kMovShader) {
  ps1x::CompileOptions options;
  options.numeric = p;
  return ps1x::Compile(source, "n.psh", options);
}

TEST(ApiEdges, BadExplicitProfileIsRejectedNamingTheField) {
  struct Case {
    const char* what;
    ps1x::NumericProfile profile;
    const char* field;
  };
  std::vector<Case> cases;
  ps1x::NumericProfile p;
  p.clamp_range = true;
  p.range_min = 1;
  p.range_max = -1;
  cases.push_back(
      {"range [1, -1]", p, "NumericProfile::range_min (1) must be below range_max (-1)"});
  p = {};
  p.clamp_range = true;
  p.range_min = NAN;
  p.range_max = 1;
  cases.push_back({"range_min nan", p, "NumericProfile::range_min must be a number"});
  p = {};
  p.clamp_range = true;
  p.range_min = -1;
  p.range_max = -INFINITY;
  cases.push_back({"range_max -inf", p, "NumericProfile::range_max must be a number"});
  p = {};
  p.clamp_range = true;
  p.range_min = -INFINITY;
  p.range_max = INFINITY;
  cases.push_back({"no finite bound", p, "NumericProfile::clamp_range is on but"});
  p = {};
  p.scale = -5;
  cases.push_back({"scale -5", p, "NumericProfile::scale must be 0 (no quantization) or"});
  p.scale = NAN;
  cases.push_back({"scale nan", p, "not nan"});
  p.scale = 2.5f;  // step 0.4 is not 1/N
  cases.push_back({"scale 2.5", p, "NumericProfile::scale"});
  p.scale = 33554432.0f;  // 2^25: more than 2^24
  cases.push_back({"scale 2^25", p, "NumericProfile::scale"});
  p = {};
  p.rounding = static_cast<ps1x::RoundingMode>(7);
  cases.push_back({"rounding 7", p, "NumericProfile::rounding"});
  p = {};
  p.name = "fixed9";
  cases.push_back({"name fixed9", p, "NumericProfile::name must be float, clamp, fixed8"});
  for (const Case& c : cases) {
    ps1x::CompileResult r = CompileWith(c.profile);
    EXPECT_FALSE(r.ok()) << c.what;
    EXPECT_EQ(r.errors, 1u) << c.what;
    EXPECT_EQ(First(r).code, "E5004") << c.what;
    EXPECT_EQ(First(r).line, 1u) << c.what;  // at the version line
    EXPECT_EQ(First(r).text.rfind("invalid CompileOptions::numeric: ", 0), 0u) << First(r).text;
    EXPECT_NE(First(r).text.find(c.field), std::string::npos) << c.what << ": " << First(r).text;
    EXPECT_EQ(r.version_code, 14) << c.what;
    EXPECT_EQ(r.shader, nullptr) << c.what;
  }
}

TEST(ApiEdges, ValidExplicitProfileRunsAndIsReportedAsWhatItDoes) {
  // Quantization to quarters with the name left at its default ("float"): register writes
  // are Round(x * 4) / 4 (ties to even). mov r0, c0 stores
  //   0.8 -> 3.2 -> 3 -> 0.75,  0.4 -> 1.6 -> 2 -> 0.5,  -0.5 -> -2 -> -0.5,  1 -> 1
  // and the UNORM8 target stores roundEven(saturate(x) * 255):
  //   0.75 -> 191.25 -> 191, 0.5 -> 127.5 -> 128 (the even neighbour), -0.5 -> 0, 1 -> 255.
  ps1x::NumericProfile quarters;
  quarters.scale = 4;
  quarters.quantize_register_writes = true;
  ps1x::CompileResult r = CompileWith(quarters);
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  EXPECT_EQ(r.numeric.name, "custom");
  EXPECT_EQ(r.numeric.scale, 4.0f);
  // The custom-profile text of docs/numeric-models.md, every key spelled out.
  EXPECT_EQ(r.reflection.precision,
            "range=inf,step=1/4,round=even,quantize=writes,cnd_quirk=off,texbeml_clamp=off");
  ps1x::RunResult run = ps1x::RunReference(*r.shader, {});
  ASSERT_TRUE(run.ok()) << run.error;
  EXPECT_EQ(run.frame.color[0], (ps1x::Float4{0.75f, 0.5f, -0.5f, 1.0f}));
  EXPECT_EQ(run.frame.Rgba8At(0, 0), (std::array<uint8_t, 4>{191, 128, 0, 255}));

  // A clamp to [0, 0.625] without quantization: (0.8, 0.4, -0.5, 1) -> (0.625, 0.4, 0, 0.625).
  ps1x::NumericProfile range;
  range.clamp_range = true;
  range.range_min = 0;
  range.range_max = 0.625f;
  r = CompileWith(range);
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  EXPECT_EQ(r.reflection.precision,
            "min=0,max=0.625,step=none,round=even,quantize=none,cnd_quirk=off,texbeml_clamp=off");
  run = ps1x::RunReference(*r.shader, {});
  ASSERT_TRUE(run.ok()) << run.error;
  EXPECT_EQ(run.frame.color[0], (ps1x::Float4{0.625f, 0.4f, 0.0f, 0.625f}));

  // Without the clamp the range fields are unused, so [1, -1] there is no error.
  ps1x::NumericProfile unused;
  unused.range_min = 1;
  unused.range_max = -1;
  r = CompileWith(unused);
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  EXPECT_EQ(r.reflection.precision, "float");

  // A resolved profile keeps its name where it matches the shader's version; ps.1.1's
  // "clamp" ([-1, 1]) on a ps.1.4 shader (whose clamp is [-8, 8]) is reported as custom.
  std::optional<ps1x::NumericProfile> fixed8 = ps1x::ResolvePrecision("fixed8", 11);
  ASSERT_TRUE(fixed8.has_value());
  r = CompileWith(*fixed8, "ps.1.1\nmov r0, v0\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  EXPECT_EQ(r.reflection.precision, "fixed8");
  std::optional<ps1x::NumericProfile> clamp11 = ps1x::ResolvePrecision("clamp", 11);
  ASSERT_TRUE(clamp11.has_value());
  r = CompileWith(*clamp11);
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  EXPECT_EQ(r.numeric.name, "custom");
  EXPECT_EQ(r.reflection.precision.rfind("min=-1,max=1,step=none,", 0), 0u)
      << r.reflection.precision;
}

TEST(ApiEdges, ScenesRejectBadPrecisionTextsAlike) {
  // The scene entry points take a precision text; its custom keys have the same domain.
  const std::string scene =
      R"({"shader_source": "ps.1.1\ndef c0, 0, 0, 0, 1\nmov r0, c0\n", "size": [1, 1]})";
  for (const char* bad : {"min=1,max=-1", "step=-5", "step=2/5", "max=nan"}) {
    ps1x::SceneOptions options;
    options.precision = bad;
    ps1x::SceneResult r = ps1x::RunSceneText("s.json", scene, options);
    EXPECT_EQ(r.status, ps1x::RunStatus::kInvalidInput) << bad;
    EXPECT_EQ(r.error.rfind(std::string("invalid precision '") + bad + "': ", 0), 0u) << r.error;
  }
}

TEST(ApiEdges, ExceptionsFromTheIncludeCallbackBecomeErrors) {
  // The preprocessor reports what the callback threw as its own error (E1030).
  ps1x::CompileOptions options;
  options.include = [](const std::string&, bool, const std::string&, std::string*, std::string*,
                       std::string*) -> bool {
    throw std::runtime_error("the include server is down");
  };
  ps1x::CompileResult r = ps1x::Compile("ps.1.1\n#include \"x.inc\"\n", "inc.psh", options);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.errors, 1u);
  EXPECT_NE(First(r).text.find("the include server is down"), std::string::npos) << r.diagnostics;
  EXPECT_EQ(r.version_code, 11);

  options.include = [](const std::string&, bool, const std::string&, std::string*, std::string*,
                       std::string*) -> bool { throw std::bad_alloc(); };
  r = ps1x::Compile("ps.1.1\n#include \"x.inc\"\n", "inc.psh", options);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.errors, 1u);
}

#ifndef PS1X_TEST_ASAN
// Bytes of address space this process maps now (/proc/self/statm: pages).
size_t MappedBytes() {
  FILE* f = std::fopen("/proc/self/statm", "r");
  unsigned long pages = 0;
  if (f) {
    if (std::fscanf(f, "%lu", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  return size_t(pages) * size_t(sysconf(_SC_PAGESIZE));
}

// In a child process with 32 MiB of address space to spare, a 48 MiB source (under the
// 64 MiB limit, so it is copied) and a 4096 x 4096 gradient (256 MiB of float4 values) cannot
// be allocated: both calls return errors, and a small compile afterwards works.
int RunOutOfMemory() {
  const std::string source(size_t(48) << 20, '\n');
  ps1x::DrawInputs huge;
  huge.width = 4096;
  huge.height = 4096;
  huge.colors[0] = ps1x::Varying::Gradient({0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1});
  ps1x::CompileResult small = ps1x::Compile("ps.1.1\nmov r0, v0\n", "small.psh");
  if (!small.ok()) return 10;
  rlimit limit{MappedBytes() + (size_t(32) << 20), RLIM_INFINITY};
  if (setrlimit(RLIMIT_AS, &limit) != 0) return 11;
  ps1x::CompileResult r = ps1x::Compile(source, "big.psh");
  if (r.ok() || r.messages.empty() || r.messages[0].code != "E5005") return 12;
  if (r.messages[0].text != "out of memory while compiling 'big.psh'") return 13;
  ps1x::RunResult run = ps1x::RunReference(*small.shader, huge, {.threads = 1});
  if (run.status != ps1x::RunStatus::kInvalidInput) return 14;
  if (run.error != "out of memory while running the shader on the reference interpreter") return 15;
  if (!ps1x::Compile("ps.1.1\nmov r0, v0\n", "small.psh").ok()) return 16;
  return 0;
}
#endif

TEST(ApiEdgesDeathTest, AllocationFailureBecomesAnError) {
#ifdef PS1X_TEST_ASAN
  GTEST_SKIP() << "the address sanitizer reserves more address space than the limit allows";
#else
  GTEST_FLAG_SET(death_test_style, "threadsafe");  // the process has threads
  EXPECT_EXIT(std::_Exit(RunOutOfMemory()), ::testing::ExitedWithCode(0), "");
#endif
}

// A shader sampling stages the draw binds no texture to: the header says sampling reads
// (0, 0, 0, 1), whatever the coordinate and the stage's sampler state.
class ApiEdgesVulkan : public ::testing::Test {
 protected:
  void SetUp() override {
    created_ = ps1x::CreateDevice();
    if (created_.status == ps1x::RunStatus::kNoDevice)
      GTEST_SKIP() << "no Vulkan device: " << created_.error;
    ASSERT_NE(created_.device, nullptr) << created_.error;
  }
  // Runs `source` on both backends and requires every pixel to be `expected` on each.
  void ExpectBoth(const char* source, const ps1x::CompileOptions& options,
                  const ps1x::DrawInputs& in, std::array<uint8_t, 4> expected) {
    ps1x::CompileResult c = ps1x::Compile(source, "unbound.psh", options);
    ASSERT_TRUE(c.ok()) << c.diagnostics;
    ps1x::RunResult ref = ps1x::RunReference(*c.shader, in);
    ASSERT_TRUE(ref.ok()) << ref.error;
    ps1x::RunResult gpu = ps1x::RunVulkan(*created_.device, *c.shader, in);
    ASSERT_TRUE(gpu.ok()) << gpu.error;
    ASSERT_EQ(gpu.frame.rgba8.size(), ref.frame.rgba8.size());
    for (int y = 0; y < in.height; ++y)
      for (int x = 0; x < in.width; ++x) {
        EXPECT_EQ(ref.frame.Rgba8At(x, y), expected) << "reference (" << x << ", " << y << ")";
        EXPECT_EQ(gpu.frame.Rgba8At(x, y), expected) << "vulkan (" << x << ", " << y << ")";
      }
  }
  ps1x::DeviceResult created_;
};

TEST_F(ApiEdgesVulkan, UnboundStageReadsOpaqueBlackOnBothBackends) {
  // ps.1.4 (fixed12): texld reads (0, 0, 0, 1); adding c0 = (0.25, 0, 0.75, -0.25) gives
  // (0.25, 0, 0.75, 0.75), all multiples of 1/4096, so UNORM8 stores
  // roundEven(0.25 * 255 = 63.75) = 64, 0, roundEven(191.25) = 191, 191.
  ps1x::DrawInputs in;
  in.width = 3;
  in.height = 2;
  in.constants[0] = {0.25f, 0.0f, 0.75f, -0.25f};
  // Coordinates far outside [0, 1] with a white border, linear filtering: all unused.
  in.texcoords[0] = ps1x::Varying::Gradient({-2, -2, 0, 1}, {3, -2, 0, 1}, {-2, 3, 0, 1});
  in.stages[0].address = {ps1x::AddressMode::kBorder, ps1x::AddressMode::kBorder,
                          ps1x::AddressMode::kBorder};
  in.stages[0].border = {1, 1, 1, 1};
  in.stages[0].filter = ps1x::Filter::kLinear;
  ExpectBoth("ps.1.4\ntexld r0, t0\nadd r0, r0, c0\n", {}, in, {64, 0, 191, 191});

  // ps.1.1 (fixed8) with a cube map at stage 1 and a volume at stage 2, neither bound:
  // v0 = (0.2, 0.4, 0.6, 0) quantizes to (51, 102, 153, 0) / 255; t1 + v0 + t2 =
  // (51/255, 102/255, 153/255, 2), whose alpha the [-1, 1] range clamps to 1.
  ps1x::CompileOptions types;
  types.texture_types[1] = ps1x::TextureType::kCube;
  types.texture_types[2] = ps1x::TextureType::k3d;
  ps1x::DrawInputs in2;
  in2.width = 2;
  in2.height = 2;
  in2.colors[0] = ps1x::Varying::Constant({0.2f, 0.4f, 0.6f, 0.0f});
  in2.texcoords[1] = ps1x::Varying::Constant({1.0f, 0.5f, 0.25f, 1.0f});
  in2.texcoords[2] = ps1x::Varying::Gradient({0, 0, 0, 1}, {1, 0, 0.5f, 1}, {0, 1, 1, 1});
  ExpectBoth("ps.1.1\ntex t1\ntex t2\nadd r0, t1, v0\nadd r0, r0, t2\n", types, in2,
             {51, 102, 153, 255});
}

}  // namespace
