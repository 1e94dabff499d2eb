// Golden tests of the GLSL writer: every testdata/glsl/NAME.psh is translated under each of
// its profiles and compared with NAME.psh.<profile>.glsl (and its reflection with
// NAME.psh.reflect.json); every generated shader is also compiled by glslang and validated by
// SPIRV-Tools. With PS1X_UPDATE_GOLDENS=1 the files are rewritten instead of compared (review
// the diff).
//
// Directives in the shader's comments:
//   ; glsl-profiles: float clamp fixed8 fixed12 LABEL:custom-spec   (default: the four)
//   ; glsl-sampler: 1=cube 2=3d                                     (default: all 2d)
//   ; glsl-projected: 0=4                                           (default: none)
//   ; glsl-post: alpha=greater fog=linear                           (default: both off)
//
// A second test translates every valid shader of the whole testdata/ tree under every profile
// and several sampler variants and compiles the result, without goldens.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "backend/glsl/writer.h"
#include "backend/spirv/compiler.h"
#include "frontend/frontend.h"
#include "tests/support/files.h"
#include "tests/support/golden.h"

namespace ps1x {
namespace {

namespace fs = std::filesystem;
using test::ReadFile;

struct Profile {
  std::string label;
  std::string spec;
};

struct GoldenCase {
  fs::path shader;
  std::vector<Profile> profiles;
  backend::SamplerVariant variant;
  backend::PostShader post;
};

std::vector<std::string> Words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

GoldenCase ParseDirectives(const fs::path& shader) {
  GoldenCase c;
  c.shader = shader;
  std::istringstream in(ReadFile(shader));
  for (std::string line; std::getline(in, line);) {
    auto take = [&](const std::string& key) -> std::optional<std::vector<std::string>> {
      const std::string prefix = "; " + key + ":";
      if (line.rfind(prefix, 0) != 0) return std::nullopt;
      return Words(line.substr(prefix.size()));
    };
    if (auto w = take("glsl-profiles")) {
      for (const std::string& p : *w) {
        auto colon = p.find(':');
        c.profiles.push_back(colon == std::string::npos
                                 ? Profile{p, p}
                                 : Profile{p.substr(0, colon), p.substr(colon + 1)});
      }
    } else if (auto w2 = take("glsl-sampler")) {
      for (const std::string& p : *w2) {
        auto t = ps1x::ParseTextureType(p.substr(2));
        EXPECT_TRUE(p.size() > 2 && p[1] == '=' && t) << shader << ": bad sampler " << p;
        if (t) c.variant.type[p[0] - '0'] = *t;
      }
    } else if (auto w4 = take("glsl-post")) {
      for (const std::string& p : *w4) {
        auto eq = p.find('=');
        const std::string key = p.substr(0, eq), value = eq == p.npos ? "" : p.substr(eq + 1);
        auto alpha = backend::ParseAlphaFunc(value);
        auto fog = backend::ParseFogMode(value);
        EXPECT_TRUE((key == "alpha" && alpha) || (key == "fog" && fog))
            << shader << ": bad post-shader step " << p;
        if (key == "alpha" && alpha) c.post.alpha = *alpha;
        if (key == "fog" && fog) c.post.fog = *fog;
      }
    } else if (auto w3 = take("glsl-projected")) {
      for (const std::string& p : *w3) {
        EXPECT_TRUE(p.size() == 3 && p[1] == '=') << shader << ": bad projection " << p;
        c.variant.projected[p[0] - '0'] = uint8_t(p[2] - '0');
      }
    }
  }
  if (c.profiles.empty())
    c.profiles = {
        {"float", "float"}, {"clamp", "clamp"}, {"fixed8", "fixed8"}, {"fixed12", "fixed12"}};
  return c;
}

std::vector<fs::path> Shaders(const fs::path& dir, bool recursive) {
  return test::ListFiles(dir, ".psh", recursive);
}

const fs::path kRoot = PS1X_SOURCE_DIR;

std::optional<ir::Program> Parse(const fs::path& path, std::string* errors) {
  SourceFile file(path.filename().string(), ReadFile(path));
  FrontendResult r = CompileText(file);
  *errors = r.diagnostics.Format(file);
  return r.program;
}

void CompareOrUpdate(const fs::path& golden, const std::string& actual) {
  EXPECT_TRUE(test::MatchesGolden(golden, actual));
}

class GlslGolden : public testing::TestWithParam<fs::path> {};

TEST_P(GlslGolden, MatchesAndCompiles) {
  const GoldenCase c = ParseDirectives(GetParam());
  std::string errors;
  std::optional<ir::Program> program = Parse(c.shader, &errors);
  ASSERT_TRUE(program) << "the golden input must be a valid shader:\n" << errors;
  for (size_t i = 0; i < c.profiles.size(); ++i) {
    const Profile& p = c.profiles[i];
    SCOPED_TRACE("profile " + p.label);
    auto model = ResolveNumericModel(p.spec, program->version.code());
    ASSERT_TRUE(model) << model.error().message;
    glsl::Options options{*model, c.variant};
    options.post = c.post;
    Diagnostics diags;
    auto out = glsl::Generate(*program, options, diags);
    ASSERT_TRUE(out) << diags.Format(SourceFile("x", ""));
    fs::path golden = c.shader;
    golden += "." + p.label + ".glsl";
    CompareOrUpdate(golden, out->glsl);
    if (i == 0) {
      fs::path json = c.shader;
      json += ".reflect.json";
      CompareOrUpdate(json, backend::ReflectionToJson(out->reflection));
    }
    Diagnostics spv_diags;
    auto words = spirv::CompileFragment(out->glsl, {}, spv_diags);
    EXPECT_TRUE(words) << spv_diags.Format(SourceFile("generated.frag", out->glsl));
  }
}

std::string CaseName(const testing::TestParamInfo<fs::path>& info) {
  std::string s = info.param.stem().string();
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Testdata, GlslGolden,
                         testing::ValuesIn(Shaders(kRoot / "testdata" / "glsl", false)), CaseName);

TEST(GlslGoldenSet, IsNotEmptyAndEveryGoldenHasAShader) {
  const fs::path dir = kRoot / "testdata" / "glsl";
  EXPECT_GE(Shaders(dir, false).size(), 10u);
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    auto psh = name.find(".psh.");
    if (psh == std::string::npos) continue;
    EXPECT_TRUE(fs::exists(dir / name.substr(0, psh + 4))) << name << " has no shader";
  }
}

// Every valid shader in testdata/ (the parse corpus, the validator's valid cases, the
// goldens, the scenes) translates and compiles under every profile and sampler dimension.
TEST(GlslCorpus, EveryValidShaderCompilesForEveryProfileAndVariant) {
  int compiled = 0;
  for (const fs::path& path : Shaders(kRoot / "testdata", true)) {
    if (path.string().find("/errors/") != std::string::npos) continue;
    std::string errors;
    std::optional<ir::Program> program = Parse(path, &errors);
    if (!program) continue;  // invalid on purpose; the frontend tests cover it
    SCOPED_TRACE(path.string());
    for (const char* profile : {"float", "clamp", "fixed8", "fixed12"}) {
      for (TextureType type :
           {TextureType::k2d, TextureType::kCube, TextureType::k3d, TextureType::k1d}) {
        SCOPED_TRACE(std::string(profile) + " " + std::string(ps1x::TextureTypeName(type)));
        glsl::Options options;
        options.model = *ResolveNumericModel(profile, program->version.code());
        options.variant.type.fill(type);
        options.variant.projected.fill(type == TextureType::k2d ? 4 : 0);
        Diagnostics diags;
        auto out = glsl::Generate(*program, options, diags);
        ASSERT_TRUE(out) << diags.Format(SourceFile(path.string(), ReadFile(path)));
        auto words = spirv::CompileFragment(out->glsl, {}, diags);
        ASSERT_TRUE(words) << diags.Format(SourceFile("generated.frag", out->glsl));
        ++compiled;
      }
    }
  }
  EXPECT_GT(compiled, 100);
}

}  // namespace
}  // namespace ps1x
