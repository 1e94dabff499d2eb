// <ps1x/ps1x_cache.h>: ShaderKey, ShaderCache (memory and folder) and SaveCompiled /
// LoadCompiled, through the public headers only.
#define XXH_INLINE_ALL
#include <xxhash.h>

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ps1x/ps1x.h"
#include "ps1x/ps1x_cache.h"

namespace {

namespace fs = std::filesystem;

constexpr const char* kShader =
    "ps.1.1\n"
    "def c1, 0.5, 0.25, 0.75, 1\n"
    "tex t0\n"
    "mul r0, t0, c1\n";

// W1027 (`def` without a comma) on line 2.
constexpr const char* kWarningShader =
    "ps.1.1\n"
    "def c0  0.2, 0.4,0.6 ,1.0\n"
    "mov r0, c0\n";

// Everything a caller can observe of a result, compared field by field.
void ExpectSameResult(const ps1x::CompileResult& a, const ps1x::CompileResult& b) {
  EXPECT_EQ(a.ok(), b.ok());
  EXPECT_EQ(a.version_code, b.version_code);
  EXPECT_EQ(a.ir, b.ir);
  EXPECT_EQ(a.glsl, b.glsl);
  EXPECT_EQ(a.spirv, b.spirv);
  EXPECT_EQ(a.reflection_json, b.reflection_json);
  EXPECT_EQ(a.bytecode, b.bytecode);
  EXPECT_EQ(a.comments, b.comments);
  EXPECT_EQ(a.diagnostics, b.diagnostics);
  EXPECT_EQ(a.errors, b.errors);
  EXPECT_EQ(a.warnings, b.warnings);
  ASSERT_EQ(a.messages.size(), b.messages.size());
  for (size_t i = 0; i < a.messages.size(); ++i) {
    EXPECT_EQ(a.messages[i].code, b.messages[i].code);
    EXPECT_EQ(a.messages[i].file, b.messages[i].file);
    EXPECT_EQ(a.messages[i].line, b.messages[i].line);
    EXPECT_EQ(a.messages[i].column, b.messages[i].column);
    EXPECT_EQ(a.messages[i].begin, b.messages[i].begin);
    EXPECT_EQ(a.messages[i].end, b.messages[i].end);
    EXPECT_EQ(a.messages[i].text, b.messages[i].text);
    EXPECT_EQ(a.messages[i].notes.size(), b.messages[i].notes.size());
  }
  EXPECT_EQ(a.numeric.name, b.numeric.name);
  EXPECT_EQ(a.numeric.scale, b.numeric.scale);
  EXPECT_EQ(a.reflection.precision, b.reflection.precision);
  EXPECT_EQ(a.shader != nullptr, b.shader != nullptr);
}

// ---------------------------------------------------------------------------------------------
// ShaderKey

TEST(ShaderKeyTest, DefaultOptionsHaveTheDocumentedText) {
  // Each field is `name=LENGTH:VALUE`, one a line, after the format line.
  const std::string expected =
      "ps1x-shader-key 1\n"
      "precision=7:default\n"
      "texture_types=17:2d,2d,2d,2d,2d,2d\n"
      "projected=11:0,0,0,0,0,0\n"
      "flags=52:strict=0 glsl=1 spirv=1 validate=1 skip_validation=0\n"
      "include=11:file system\n";
  ps1x::ShaderKey key = ps1x::ShaderKey::Of({});
  EXPECT_EQ(key.text(), expected);
  EXPECT_EQ(key.hash(), XXH3_64bits(expected.data(), expected.size()));
}

TEST(ShaderKeyTest, AlphaTestAndFogAddTheirNumbersToTheKey) {
  // D3DCMP_GREATER is 5 and D3DFOG_LINEAR 3; with both off the text is the default one above.
  ps1x::CompileOptions o;
  o.alpha_func = ps1x::AlphaFunc::kGreater;
  o.fog = ps1x::FogMode::kLinear;
  const std::string text = ps1x::ShaderKey::Of(o).text();
  EXPECT_NE(text.find("include=11:file system\nalpha_func=1:5\nfog=1:3\n"), std::string::npos)
      << text;
}

TEST(ShaderKeyTest, EveryFieldThatChangesTheOutputChangesTheKey) {
  std::vector<ps1x::CompileOptions> variants(1);
  auto add = [&](auto change) {
    ps1x::CompileOptions o;
    change(o);
    variants.push_back(o);
  };
  add([](auto& o) { o.precision = "fixed8"; });
  add([](auto& o) { o.numeric = ps1x::NumericProfile{}; });
  add([](auto& o) {
    o.numeric = ps1x::NumericProfile{};
    o.numeric->scale = 255;
  });
  add([](auto& o) {
    o.numeric = ps1x::NumericProfile{};
    o.numeric->range_min = -1;
  });
  add([](auto& o) {
    o.numeric = ps1x::NumericProfile{};
    o.numeric->quantize_texcoords = true;
  });
  add([](auto& o) {
    o.numeric = ps1x::NumericProfile{};
    o.numeric->quirk_texbeml_clamp_luminance = true;
  });
  add([](auto& o) {
    o.numeric = ps1x::NumericProfile{};
    o.numeric->rounding = ps1x::RoundingMode::kFloor;
  });
  for (int s = 0; s < ps1x::kNumStages; ++s) {
    add([s](auto& o) { o.texture_types[size_t(s)] = ps1x::TextureType::kCube; });
    add([s](auto& o) { o.projected[size_t(s)] = 3; });
  }
  add([](auto& o) { o.strict = true; });
  add([](auto& o) { o.emit_glsl = false; });
  add([](auto& o) { o.emit_spirv = false; });
  add([](auto& o) { o.validate_spirv = false; });
  add([](auto& o) { o.skip_validation = true; });
  add([](auto& o) { o.optimize = false; });
  add([](auto& o) { o.layout.textures[5] = {1, 5}; });
  add([](auto& o) { o.layout.uniforms = {0, 9}; });
  add([](auto& o) { o.layout.push_constants = true; });
  add([](auto& o) { o.layout.push_constants = o.layout.bump_in_push_constants = true; });
  add([](auto& o) { o.layout.push_constant_offset = 16; });
  add([](auto& o) { o.layout.max_push_constant_size = 256; });
  add([](auto& o) { o.layout.input_location_base = 2; });
  add([](auto& o) { o.layout.flat_colors = true; });
  add([](auto& o) { o.layout.output = ps1x::OutputConversion::kNone; });
  // Each alpha-test function and fog mode is its own key.
  for (int f = 1; f <= 8; ++f) add([f](auto& o) { o.alpha_func = ps1x::AlphaFunc(f); });
  for (int m = 1; m <= 4; ++m) add([m](auto& o) { o.fog = ps1x::FogMode(m); });
  add([](auto& o) {
    o.alpha_func = ps1x::AlphaFunc::kGreater;
    o.fog = ps1x::FogMode::kLinear;
  });
  add([](auto& o) { o.defines = {{"A", "1"}}; });
  add([](auto& o) { o.defines = {{"A", "2"}}; });
  // Two lists that concatenate to the same characters.
  add([](auto& o) { o.defines = {{"A", "1"}, {"B", "1"}}; });
  add([](auto& o) { o.defines = {{"A", "1\ndefine=1:B"}}; });
  add([](auto& o) { o.include_dirs = {"inc"}; });
  add([](auto& o) { o.include_dirs = {"in", "c"}; });
  add([](auto& o) {
    o.include = [](const std::string&, bool, const std::string&, std::string*, std::string*,
                   std::string*) { return false; };
  });
  for (size_t i = 0; i < variants.size(); ++i) {
    for (size_t j = 0; j < variants.size(); ++j) {
      ps1x::ShaderKey a = ps1x::ShaderKey::Of(variants[i]), b = ps1x::ShaderKey::Of(variants[j]);
      EXPECT_EQ(a == b, i == j) << i << " vs " << j << ":\n" << a.text() << "---\n" << b.text();
    }
  }
  // Equal options, equal keys and hashes.
  ps1x::CompileOptions a, b;
  a.defines = b.defines = {{"X", "2"}};
  EXPECT_TRUE(ps1x::ShaderKey::Of(a) == ps1x::ShaderKey::Of(b));
  EXPECT_EQ(ps1x::ShaderKeyHash{}(ps1x::ShaderKey::Of(a)),
            ps1x::ShaderKeyHash{}(ps1x::ShaderKey::Of(b)));
}

// A new CompileOptions field must be added to ShaderKey::Of (and to the list of the test
// above); this size is that of the fields keyed today on x86-64 with libstdc++.
TEST(ShaderKeyTest, KeysEveryCompileOptionsField) {
#if defined(__x86_64__) && defined(__GLIBCXX__)
  EXPECT_EQ(sizeof(ps1x::CompileOptions), 760u)
      << "CompileOptions changed: key the new field in ShaderKey::Of";
#else
  GTEST_SKIP() << "the size is known for x86-64 libstdc++ only";
#endif
}

// ---------------------------------------------------------------------------------------------
// ShaderCache in memory

TEST(ShaderCacheTest, CompilesEachInputOnceAndGivesCompilesResult) {
  ps1x::ShaderCache cache;
  ps1x::CompileResult direct = ps1x::Compile(kWarningShader, "w.psh");
  ASSERT_TRUE(direct.ok()) << direct.diagnostics;
  ASSERT_EQ(direct.warnings, 1u);
  EXPECT_EQ(direct.messages[0].code, "W1027");
  EXPECT_EQ(direct.messages[0].line, 2u);

  ps1x::CompileResult first = cache.Compile(kWarningShader, "w.psh");
  ps1x::CompileResult second = cache.Compile(kWarningShader, "w.psh");
  ExpectSameResult(first, direct);
  ExpectSameResult(second, direct);
  ps1x::ShaderCache::Stats st = cache.stats();
  EXPECT_EQ(st.compiles, 1u);
  EXPECT_EQ(st.memory_hits, 1u);
  EXPECT_EQ(st.entries, 1u);

  // Another name, text or key is another input.
  cache.Compile(kWarningShader, "other.psh");
  cache.Compile(kShader, "w.psh");
  ps1x::CompileOptions float_model;  // ps.1.1's default is fixed8
  float_model.precision = "float";
  ps1x::CompileResult f = cache.Compile(kShader, "w.psh", float_model);
  EXPECT_EQ(cache.stats().compiles, 4u);
  EXPECT_EQ(cache.stats().entries, 4u);
  EXPECT_NE(f.glsl, cache.Compile(kShader, "w.psh").glsl);
  EXPECT_EQ(cache.stats().compiles, 4u);

  cache.Clear();
  EXPECT_EQ(cache.stats().entries, 0u);
  cache.Compile(kShader, "w.psh");
  EXPECT_EQ(cache.stats().compiles, 5u);
}

TEST(ShaderCacheTest, FailedCompilesAreNotKeptAndKeepTheirDiagnostics) {
  ps1x::ShaderCache cache;
  const char* bad = "ps.1.1\nmov r0, r9\n";
  ps1x::CompileResult direct = ps1x::Compile(bad, "bad.psh");
  ASSERT_FALSE(direct.ok());
  for (int i = 0; i < 2; ++i) ExpectSameResult(cache.Compile(bad, "bad.psh"), direct);
  EXPECT_EQ(cache.stats().entries, 0u);
  EXPECT_EQ(cache.stats().memory_hits, 0u);
}

TEST(ShaderCacheTest, AChangedIncludeIsCompiledAgain) {
  std::map<std::string, std::string> files{{"consts.inc", "def c1, 0.5, 0.5, 0.5, 0.5\n"}};
  std::mutex files_mutex;
  ps1x::CompileOptions options;
  options.include = [&](const std::string& name, bool, const std::string&, std::string* path,
                        std::string* text, std::string* error) {
    std::lock_guard lock(files_mutex);
    auto it = files.find(name);
    if (it == files.end()) {
      *error = "no such file";
      return false;
    }
    *path = name;
    *text = it->second;
    return true;
  };
  const char* shader = "ps.1.1\n#include \"consts.inc\"\nmov r0, c1\n";
  ps1x::ShaderCache cache;
  ps1x::CompileResult a = cache.Compile(shader, "inc.psh", options);
  ASSERT_TRUE(a.ok()) << a.diagnostics;
  EXPECT_NE(a.ir.find("def c1, 0.5, 0.5, 0.5, 0.5"), std::string::npos) << a.ir;
  cache.Compile(shader, "inc.psh", options);
  EXPECT_EQ(cache.stats().memory_hits, 1u);

  files["consts.inc"] = "def c1, 0.25, 0.25, 0.25, 0.25\n";
  ps1x::CompileResult b = cache.Compile(shader, "inc.psh", options);
  ASSERT_TRUE(b.ok()) << b.diagnostics;
  EXPECT_NE(b.ir.find("def c1, 0.25, 0.25, 0.25, 0.25"), std::string::npos) << b.ir;
  ExpectSameResult(b, ps1x::Compile(shader, "inc.psh", options));
  EXPECT_EQ(cache.stats().stale, 1u);
  EXPECT_EQ(cache.stats().compiles, 2u);

  // A removed include: the compile fails as Compile() does.
  files.clear();
  ps1x::CompileResult c = cache.Compile(shader, "inc.psh", options);
  EXPECT_FALSE(c.ok());
  ExpectSameResult(c, ps1x::Compile(shader, "inc.psh", options));
}

TEST(ShaderCacheTest, ThreadsAskingTogetherShareOneCompile) {
  ps1x::ShaderCache cache;
  constexpr int kThreads = 8;
  std::vector<ps1x::CompileResult> results(kThreads);
  std::atomic<int> ready{0};
  std::vector<std::thread> threads;
  for (int i = 0; i < kThreads; ++i)
    threads.emplace_back([&, i] {
      ++ready;
      while (ready.load() < kThreads) std::this_thread::yield();
      results[size_t(i)] = cache.Compile(kShader, "t.psh");
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(cache.stats().compiles, 1u);
  EXPECT_EQ(cache.stats().memory_hits, uint64_t(kThreads - 1));
  for (const ps1x::CompileResult& r : results) ExpectSameResult(r, results[0]);
}

TEST(ShaderCacheTest, KeepsAtMostMaxEntriesDroppingTheLeastRecentlyUsed) {
  ps1x::ShaderCache cache({.directory = "", .max_entries = 2});
  cache.Compile(kShader, "a.psh");
  cache.Compile(kShader, "b.psh");
  cache.Compile(kShader, "a.psh");  // a is now the most recent
  cache.Compile(kShader, "c.psh");  // drops b
  EXPECT_EQ(cache.stats().entries, 2u);
  EXPECT_EQ(cache.stats().compiles, 3u);
  cache.Compile(kShader, "a.psh");
  EXPECT_EQ(cache.stats().compiles, 3u);
  cache.Compile(kShader, "b.psh");
  EXPECT_EQ(cache.stats().compiles, 4u);
}

TEST(ShaderCacheTest, BytecodeInputIsCachedToo) {
  ps1x::CompileResult text = ps1x::Compile(kShader, "s.psh");
  ASSERT_TRUE(text.ok());
  ps1x::ShaderCache cache;
  ps1x::CompileResult a = cache.CompileBytecode(text.bytecode, "s.pso");
  ps1x::CompileResult b = cache.CompileBytecode(text.bytecode, "s.pso");
  ExpectSameResult(a, ps1x::CompileBytecode(text.bytecode, "s.pso"));
  ExpectSameResult(b, a);
  EXPECT_EQ(cache.stats().compiles, 1u);
  EXPECT_EQ(a.glsl, text.glsl);
}

// ---------------------------------------------------------------------------------------------
// The cache folder

fs::path FreshFolder(const std::string& name) {
  fs::path dir = fs::temp_directory_path() /
                 ("ps1x_cache_test_" + name + "_" +
                  std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(dir);
  return dir;
}

std::vector<fs::path> Entries(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".ps1xc") out.push_back(e.path());
  return out;
}

TEST(ShaderCacheFolderTest, AnotherCacheOnTheFolderCompilesNothing) {
  fs::path dir = FreshFolder("share");
  ps1x::CompileResult direct = ps1x::Compile(kWarningShader, "w.psh");
  {
    ps1x::ShaderCache writer({.directory = dir.string()});
    ExpectSameResult(writer.Compile(kWarningShader, "w.psh"), direct);
    EXPECT_EQ(writer.stats().disk_writes, 1u);
  }
  ASSERT_EQ(Entries(dir).size(), 1u);
  ps1x::ShaderCache reader({.directory = dir.string()});
  ps1x::CompileResult r = reader.Compile(kWarningShader, "w.psh");
  ExpectSameResult(r, direct);
  EXPECT_EQ(reader.stats().disk_hits, 1u);
  EXPECT_EQ(reader.stats().compiles, 0u);
  // The loaded shader runs as the compiled one.
  ps1x::DrawInputs in;
  in.width = 2;
  in.height = 2;
  ps1x::RunResult x = ps1x::RunReference(*r.shader, in);
  ps1x::RunResult y = ps1x::RunReference(*direct.shader, in);
  ASSERT_EQ(x.status, ps1x::RunStatus::kOk) << x.error;
  EXPECT_EQ(x.frame.rgba8, y.frame.rgba8);
  fs::remove_all(dir);
}

TEST(ShaderCacheFolderTest, KeepsEveryFieldOfACustomPrecision) {
  // The filter keys of a custom precision are not NumericProfile fields: the saved form keeps
  // the whole precision text.
  fs::path dir = FreshFolder("custom");
  ps1x::CompileOptions o;
  o.precision = "range=8,step=1/4096,filter=fixed,subtexel=4";
  ps1x::CompileResult direct = ps1x::Compile(kShader, "s.psh", o);
  ASSERT_TRUE(direct.ok()) << direct.diagnostics;
  EXPECT_NE(direct.reflection.precision.find("filter=fixed"), std::string::npos)
      << direct.reflection.precision;
  ps1x::ShaderCache({.directory = dir.string()}).Compile(kShader, "s.psh", o);
  ps1x::ShaderCache reader({.directory = dir.string()});
  ExpectSameResult(reader.Compile(kShader, "s.psh", o), direct);
  EXPECT_EQ(reader.stats().disk_hits, 1u);
  EXPECT_EQ(reader.stats().disk_problems, 0u) << reader.stats().last_disk_problem;
  fs::remove_all(dir);
}

TEST(ShaderCacheFolderTest, AnEntryWhoseIncludeChangedIsCompiledAgain) {
  fs::path dir = FreshFolder("include");
  fs::create_directories(dir / "src");
  std::ofstream(dir / "src" / "c.inc") << "def c1, 0.5, 0.5, 0.5, 0.5\n";
  ps1x::CompileOptions o;
  o.include_dirs = {(dir / "src").string()};
  const char* shader = "ps.1.1\n#include \"c.inc\"\nmov r0, c1\n";
  const std::string cache_dir = (dir / "cache").string();
  ps1x::ShaderCache({.directory = cache_dir}).Compile(shader, "i.psh", o);
  std::ofstream(dir / "src" / "c.inc") << "def c1, 0.25, 0.25, 0.25, 0.25\n";
  ps1x::ShaderCache reader({.directory = cache_dir});
  ps1x::CompileResult r = reader.Compile(shader, "i.psh", o);
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  EXPECT_NE(r.ir.find("def c1, 0.25, 0.25, 0.25, 0.25"), std::string::npos) << r.ir;
  EXPECT_EQ(reader.stats().disk_hits, 0u);
  EXPECT_EQ(reader.stats().stale, 1u);
  EXPECT_EQ(reader.stats().compiles, 1u);
  EXPECT_EQ(reader.stats().disk_problems, 0u) << reader.stats().last_disk_problem;
  fs::remove_all(dir);
}

TEST(ShaderCacheFolderTest, ADamagedEntryIsReportedAndReplaced) {
  fs::path dir = FreshFolder("damaged");
  {
    ps1x::ShaderCache writer({.directory = dir.string()});
    writer.Compile(kShader, "s.psh");
  }
  std::vector<fs::path> entries = Entries(dir);
  ASSERT_EQ(entries.size(), 1u);
  {
    std::fstream f(entries[0], std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(100);
    f.put('\x7f');
  }
  ps1x::ShaderCache reader({.directory = dir.string()});
  ps1x::CompileResult r = reader.Compile(kShader, "s.psh");
  ExpectSameResult(r, ps1x::Compile(kShader, "s.psh"));
  ps1x::ShaderCache::Stats st = reader.stats();
  EXPECT_EQ(st.disk_hits, 0u);
  EXPECT_EQ(st.compiles, 1u);
  EXPECT_EQ(st.disk_problems, 1u);
  EXPECT_NE(st.last_disk_problem.find("damaged (checksum mismatch)"), std::string::npos)
      << st.last_disk_problem;
  EXPECT_EQ(st.disk_writes, 1u);
  ps1x::ShaderCache again({.directory = dir.string()});
  again.Compile(kShader, "s.psh");
  EXPECT_EQ(again.stats().disk_hits, 1u);
  fs::remove_all(dir);
}

TEST(ShaderCacheFolderTest, AFolderThatCannotBeWrittenOnlyCostsTheCaching) {
  fs::path base = FreshFolder("file");
  fs::create_directories(base);
  fs::path file = base / "not_a_folder";
  std::ofstream(file) << "x";
  ps1x::ShaderCache cache({.directory = (file / "cache").string()});
  ps1x::CompileResult r = cache.Compile(kShader, "s.psh");
  ExpectSameResult(r, ps1x::Compile(kShader, "s.psh"));
  EXPECT_EQ(cache.stats().disk_writes, 0u);
  EXPECT_EQ(cache.stats().disk_problems, 1u);
  EXPECT_NE(cache.stats().last_disk_problem.find("not_a_folder"), std::string::npos)
      << cache.stats().last_disk_problem;
  fs::remove_all(base);
}

// ---------------------------------------------------------------------------------------------
// SaveCompiled / LoadCompiled

// The saved format: "PS1XSHD1", then the ps1x version as a u64 length and its bytes, ...,
// and an XXH3-64 of everything before it in the last 8 bytes (little-endian).
void Reseal(std::vector<std::byte>* data) {
  const size_t body = data->size() - 8;
  uint64_t sum = XXH3_64bits(data->data(), body);
  for (int i = 0; i < 8; ++i) (*data)[body + size_t(i)] = std::byte((sum >> (8 * i)) & 0xFF);
}

TEST(SavedShaderTest, LoadGivesBackTheSavedResult) {
  for (const char* text : {kShader, kWarningShader}) {
    for (const char* precision :
         {"float", "fixed8", "fixed12", "range=8,step=1/4096,filter=fixed,subtexel=4"}) {
      ps1x::CompileOptions o;
      o.precision = precision;
      o.texture_types[0] = ps1x::TextureType::kCube;
      ps1x::CompileResult r = ps1x::Compile(text, "s.psh", o);
      ASSERT_TRUE(r.ok());
      std::vector<std::byte> saved = ps1x::SaveCompiled(r);
      ASSERT_GT(saved.size(), 16u);
      EXPECT_EQ(std::memcmp(saved.data(), "PS1XSHD1", 8), 0);
      ps1x::CompileResult loaded = ps1x::LoadCompiled(saved, "s.psh");
      ASSERT_TRUE(loaded.ok()) << loaded.diagnostics;
      ExpectSameResult(loaded, r);
    }
  }
  // A layout other than the default: moved descriptors, push constants, inputs from
  // location 4, flat colours, no output rounding.
  {
    ps1x::CompileOptions o;
    o.precision = "fixed8";
    o.layout.textures[0] = {2, 7};
    o.layout.push_constants = true;
    o.layout.input_location_base = 4;
    o.layout.flat_colors = true;
    o.layout.output = ps1x::OutputConversion::kSaturate;
    ps1x::CompileResult r = ps1x::Compile("ps.1.1\ntex t0\nmad r0, t0, c0, v0\n", "l.psh", o);
    ASSERT_TRUE(r.ok()) << r.diagnostics;
    ps1x::CompileResult loaded = ps1x::LoadCompiled(ps1x::SaveCompiled(r), "l.psh");
    ASSERT_TRUE(loaded.ok()) << loaded.diagnostics;
    ExpectSameResult(loaded, r);
    ASSERT_NE(loaded.reflection.FindStage(0), nullptr);
    EXPECT_EQ(loaded.reflection.FindStage(0)->set, 2u);
    EXPECT_EQ(loaded.reflection.FindStage(0)->binding, 7u);
  }
  // The alpha test and fog change the code, so a saved shader keeps them.
  for (ps1x::FogMode fog : {ps1x::FogMode::kOff, ps1x::FogMode::kExp2, ps1x::FogMode::kFactor}) {
    ps1x::CompileOptions o;
    o.alpha_func = ps1x::AlphaFunc::kGreaterEqual;
    o.fog = fog;
    ps1x::CompileResult r = ps1x::Compile("ps.1.1\ntex t0\nmul r0, t0, v0\n", "a.psh", o);
    ASSERT_TRUE(r.ok()) << r.diagnostics;
    ps1x::CompileResult loaded = ps1x::LoadCompiled(ps1x::SaveCompiled(r), "a.psh");
    ASSERT_TRUE(loaded.ok()) << loaded.diagnostics;
    ExpectSameResult(loaded, r);
    EXPECT_EQ(loaded.reflection.alpha_func, ps1x::AlphaFunc::kGreaterEqual);
    EXPECT_EQ(loaded.reflection.fog, fog);
  }
  // Front end only, and a program read without validation.
  ps1x::CompileOptions front;
  front.emit_glsl = false;
  front.skip_validation = true;
  ps1x::CompileResult raw = ps1x::Compile("ps.1.1\nmov r0, c0\nmov r0, c1\n", "raw.psh", front);
  ASSERT_TRUE(raw.ok()) << raw.diagnostics;
  ps1x::CompileResult loaded = ps1x::LoadCompiled(ps1x::SaveCompiled(raw), "raw.psh");
  ASSERT_TRUE(loaded.ok()) << loaded.diagnostics;
  ExpectSameResult(loaded, raw);
  // A failed compile saves nothing.
  EXPECT_TRUE(ps1x::SaveCompiled(ps1x::Compile("ps.1.1\nmov r0, r9\n", "bad.psh")).empty());
}

TEST(SavedShaderTest, BadBytesAreRejectedWithASentence) {
  ps1x::CompileResult r = ps1x::Compile(kShader, "s.psh");
  std::vector<std::byte> saved = ps1x::SaveCompiled(r);
  auto error_of = [](const std::vector<std::byte>& bytes) {
    ps1x::CompileResult l = ps1x::LoadCompiled(bytes, "cache.bin");
    EXPECT_FALSE(l.ok());
    EXPECT_EQ(l.errors, 1u);
    if (l.messages.empty()) return std::string();
    EXPECT_EQ(l.messages[0].code, "E5020");
    EXPECT_EQ(l.messages[0].file, "cache.bin");
    return l.messages[0].text;
  };
  EXPECT_EQ(error_of({}),
            "cannot load the saved shader: it is not a shader saved by ps1x::SaveCompiled");
  std::vector<std::byte> text(20, std::byte('x'));
  EXPECT_EQ(error_of(text),
            "cannot load the saved shader: it is not a shader saved by ps1x::SaveCompiled");
  // Every truncation and a flipped bit in every byte.
  for (size_t n = 8; n < saved.size(); n += 1) {
    std::vector<std::byte> cut(saved.begin(), saved.begin() + std::ptrdiff_t(n));
    EXPECT_FALSE(ps1x::LoadCompiled(cut, "cut").ok()) << n;
  }
  for (size_t i = 8; i < saved.size(); ++i) {
    std::vector<std::byte> flipped = saved;
    flipped[i] ^= std::byte(0x10);
    EXPECT_EQ(error_of(flipped), "cannot load the saved shader: it is damaged (checksum mismatch)")
        << i;
  }
  // Another build: the build text follows the magic (a u64 length, then "ps1x 0.1.0 glslang
  // ..."); its first version digit is at byte 8 + 8 + 5.
  std::vector<std::byte> other = saved;
  const std::string build = "ps1x " + std::string(ps1x::VersionString()) + " glslang ";
  ASSERT_EQ(std::string(reinterpret_cast<const char*>(other.data()) + 16, build.size()), build);
  other[21] = std::byte('9');
  Reseal(&other);
  const std::string message = error_of(other);
  EXPECT_EQ(message.find("cannot load the saved shader: it was saved by ps1x 9" +
                         std::string(ps1x::VersionString()).substr(1) + " glslang "),
            0u)
      << message;
  EXPECT_NE(message.find(", not by this build (" + build), std::string::npos) << message;
  EXPECT_NE(message.find("); compile the shader again"), std::string::npos) << message;
  // GLSL that this build does not generate (as a changed writer would have saved).
  std::vector<std::byte> changed = saved;
  std::string bytes(reinterpret_cast<const char*>(changed.data()), changed.size());
  size_t at = bytes.find("void main()");
  ASSERT_NE(at, std::string::npos);
  changed[at] = std::byte('V');
  Reseal(&changed);
  EXPECT_NE(error_of(changed).find("this build generates different GLSL for it"),
            std::string::npos);
  // Valid framing around SPIR-V that is not valid.
  std::vector<std::byte> spirv = saved;
  std::string magic("\x03\x02\x23\x07", 4);
  at = bytes.find(magic);
  ASSERT_NE(at, std::string::npos);
  spirv[at + 4] = std::byte(0xFF);  // the version word
  Reseal(&spirv);
  EXPECT_NE(error_of(spirv).find("its SPIR-V is invalid"), std::string::npos);
}

}  // namespace
