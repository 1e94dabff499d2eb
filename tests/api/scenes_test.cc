// Every scene of testdata/scenes through the embedding API, against the command line: for
// each scene, ps1x::CheckScene gives, profile by profile, the very JSON object that one
// `ps1x check --json` run over the whole directory reports; ps1x::RunScene passes every
// expectation in each of those profiles on the reference interpreter and on the Vulkan
// device, and for the scenes with a mesh or an image texture its probes are those
// `ps1x run --json` prints on both backends. Skipped without a Vulkan device.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "ps1x/ps1x.h"

namespace {

struct CliRun {
  int rc = -1;
  std::string out;
};

CliRun RunPs1x(const std::string& args) {
  std::string cmd = std::string("'") + PS1X_BINARY + "' " + args + " 2>/dev/null";
  CliRun r;
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::vector<std::string> Scenes() {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(
           std::filesystem::path(PS1X_SOURCE_DIR) / "testdata/scenes", ec))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// What `ps1x check --json` reports for one scene in one profile.
struct CliCheck {
  size_t pixels = 0;
  size_t mismatched = 0;
  bool error = false;
  nlohmann::json entry;
};

// The probes of a RunScene result in the fields `ps1x run --json` documents.
nlohmann::json ProbesJson(const ps1x::SceneResult& r, bool geometry) {
  nlohmann::json probes = nlohmann::json::array();
  for (const ps1x::Probe& p : r.probes) {
    nlohmann::json j;
    j["pixel"] = {p.pixel[0], p.pixel[1]};
    j["rgba8"] = {p.rgba8[0], p.rgba8[1], p.rgba8[2], p.rgba8[3]};
    j["rgba"] = {p.rgba[0], p.rgba[1], p.rgba[2], p.rgba[3]};
    if (p.depth) j["depth"] = *p.depth;
    j["discarded"] = p.discarded;
    if (geometry) j["covered"] = p.covered;
    j["checked"] = p.applies;
    if (p.applies) j["passed"] = p.passed;
    probes.push_back(std::move(j));
  }
  return probes;
}

// Whether the scene file draws a mesh or samples an image file (the cases whose GPU draw has
// its own path).
bool HasMeshOrImage(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  std::string text;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
  std::fclose(f);
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) return false;
  if (j.contains("geometry")) return true;
  for (const auto& t : j.value("textures", nlohmann::json::array()))
    if (t.is_object() && t.contains("image")) return true;
  return false;
}

TEST(ApiScenesTest, EverySceneGivesTheCommandLinesResults) {
  if (!std::getenv("VK_DRIVER_FILES") && !std::getenv("VK_ICD_FILENAMES"))
    setenv("VK_DRIVER_FILES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json", 0);
  ps1x::DeviceResult created = ps1x::CreateDevice();
  if (created.status == ps1x::RunStatus::kNoDevice) GTEST_SKIP() << created.error;
  ASSERT_TRUE(created.device) << created.error;

  const std::vector<std::string> scenes = Scenes();
  ASSERT_GT(scenes.size(), 100u);
  std::string args = "check --json";
  for (const std::string& s : scenes) args += " '" + s + "'";
  const CliRun cli = RunPs1x(args);
  ASSERT_EQ(cli.rc, 0) << "ps1x check fails on the corpus";
  const auto j = nlohmann::json::parse(cli.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << cli.out;
  // scene -> precision -> result, in the order ps1x check ran the profiles.
  std::map<std::string, std::vector<std::pair<std::string, CliCheck>>> expected;
  for (const auto& e : j["scenes"]) {
    CliCheck c;
    c.pixels = e.value("pixels", size_t(0));
    c.mismatched = e.value("mismatched", size_t(0));
    c.error = e.contains("error");
    c.entry = e;
    expected[e["scene"].get<std::string>()].push_back({e.value("precision", ""), c});
  }

  size_t checks = 0, runs = 0;
  for (const std::string& path : scenes) {
    SCOPED_TRACE(path);
    const auto it = expected.find(path);
    ASSERT_NE(it, expected.end()) << "ps1x check reported nothing for the scene";
    const auto& want = it->second;

    std::vector<ps1x::CheckResult> got = ps1x::CheckScene(path, {}, created.device.get());
    ASSERT_EQ(got.size(), want.size());
    for (size_t i = 0; i < got.size(); ++i) {
      const ps1x::CheckResult& r = got[i];
      EXPECT_EQ(r.precision, want[i].first);
      EXPECT_EQ(r.passed(), !want[i].second.error && want[i].second.mismatched == 0)
          << r.precision << ": " << r.error << r.diagnostics;
      EXPECT_EQ(r.pixels, want[i].second.pixels) << r.precision;
      EXPECT_EQ(r.mismatched, want[i].second.mismatched) << r.precision;
      if (!want[i].second.error) {
        const auto api = nlohmann::json::parse(r.json, nullptr, false);
        EXPECT_EQ(api, want[i].second.entry) << r.precision;
      }
      ++checks;
    }

    const bool vulkan_cli = HasMeshOrImage(path);
    std::map<std::string, nlohmann::json> cli_probes[2];  // [backend][precision]
    for (int b = 0; vulkan_cli && b < 2; ++b) {
      const CliRun run = RunPs1x(std::string("run --json --backend ") +
                                 (b ? "vulkan" : "reference") + " '" + path + "'");
      const auto top = nlohmann::json::parse(run.out, nullptr, false);
      ASSERT_FALSE(top.is_discarded()) << run.out;
      for (const auto& one : top.contains("runs") ? top["runs"] : nlohmann::json::array({top}))
        cli_probes[b][one.value("precision", "")] = one["probes"];
    }
    const ps1x::SceneLoad load = ps1x::LoadScene(path);
    ASSERT_TRUE(load.scene) << load.error;
    const bool geometry = load.info.has_geometry;

    for (const auto& [precision, unused] : want) {
      for (ps1x::Backend backend : {ps1x::Backend::kReference, ps1x::Backend::kVulkan}) {
        ps1x::SceneOptions options;
        options.precision = precision;
        options.backend = backend;
        ps1x::SceneResult r = ps1x::RunScene(path, options, created.device.get());
        EXPECT_TRUE(r.ok()) << precision << (backend == ps1x::Backend::kVulkan ? " vulkan" : "")
                            << ": " << r.error << r.diagnostics;
        EXPECT_EQ(r.failed, 0u) << precision;
        EXPECT_EQ(r.precision, precision);
        const int b = backend == ps1x::Backend::kVulkan ? 1 : 0;
        if (cli_probes[b].count(precision)) {
          EXPECT_EQ(ProbesJson(r, geometry), cli_probes[b][precision]) << precision << " " << b;
        }
        ++runs;
      }
    }
  }
  std::printf("%zu scenes: %zu checks and %zu runs through the API\n", scenes.size(), checks, runs);
}

}  // namespace
