// `ps1x devices`, `--device` / PS1X_DEVICE on run and check, and `ps1x fuzz` as programs.
// Skipped where the binary reports no Vulkan device (exit code 4).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

namespace {

struct Result {
  int rc = -1;
  std::string out;
};

Result RunPs1x(const std::string& args, const std::string& env = "") {
  if (!std::getenv("VK_DRIVER_FILES") && !std::getenv("VK_ICD_FILENAMES"))
    setenv("VK_DRIVER_FILES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json", 0);
  const std::string cmd = env + " '" + std::string(PS1X_BINARY) + "' " + args + " 2>/dev/null";
  Result r;
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

const std::string kScene = std::string(PS1X_SOURCE_DIR) + "/testdata/scenes/1.1_add.json";

TEST(DevicesCommandTest, ListsTheDevicesAndRunsPickOne) {
  const Result list = RunPs1x("devices --json");
  if (list.rc == 4) GTEST_SKIP() << "no Vulkan device";
  ASSERT_EQ(list.rc, 0) << list.out;
  const auto j = nlohmann::json::parse(list.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << list.out;
  ASSERT_GE(j["devices"].size(), 1u);
  const auto& d = j["devices"][0];
  EXPECT_EQ(d["index"], 0);
  EXPECT_TRUE(d["usable"].get<bool>());
  for (const char* key : {"name", "vendor", "driver", "driver_version", "api_version"})
    EXPECT_FALSE(d[key].get<std::string>().empty()) << key;
  const std::string name = d["name"].get<std::string>();

  // By index, by part of the name, and through the environment: the same device, named in
  // the JSON with its driver version.
  for (const auto& [args, env] : {std::pair<std::string, std::string>{"--device 0", ""},
                                  {"--device '" + name.substr(0, 4) + "'", ""},
                                  {"", "PS1X_DEVICE=0"}}) {
    const Result run = RunPs1x("run '" + kScene + "' --backend vulkan --json " + args, env);
    ASSERT_EQ(run.rc, 0) << args << env << run.out;
    const auto rj = nlohmann::json::parse(run.out, nullptr, false);
    ASSERT_FALSE(rj.is_discarded()) << run.out;
    EXPECT_EQ(rj["device_info"]["name"], name);
    EXPECT_EQ(rj["device_info"]["driver_version"], d["driver_version"]);
    EXPECT_NE(rj["device"].get<std::string>().find(name), std::string::npos);
    const Result check = RunPs1x("check '" + kScene + "' --json " + args, env);
    ASSERT_EQ(check.rc, 0) << check.out;
    const auto cj = nlohmann::json::parse(check.out, nullptr, false);
    EXPECT_EQ(cj["device_info"]["name"], name);
  }
}

TEST(DevicesCommandTest, AnUnknownDeviceIsExitCode4) {
  if (RunPs1x("devices").rc == 4) GTEST_SKIP() << "no Vulkan device";
  EXPECT_EQ(RunPs1x("run '" + kScene + "' --backend vulkan --device 99").rc, 4);
  EXPECT_EQ(RunPs1x("check '" + kScene + "' --device no-such-gpu").rc, 4);
  EXPECT_EQ(RunPs1x("check '" + kScene + "'", "PS1X_DEVICE=no-such-gpu").rc, 4);
  EXPECT_EQ(RunPs1x("fuzz --count 1 --device no-such-gpu").rc, 4);
}

TEST(FuzzCommandTest, SummaryAndUsage) {
  const Result r = RunPs1x("fuzz --count 3 --seed 8 --precision fixed8,float --quiet");
  if (r.rc == 4) GTEST_SKIP() << "no Vulkan device";
  EXPECT_EQ(r.rc, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.out;
  EXPECT_EQ(j["programs"], 3);
  EXPECT_EQ(j["mismatched"], 0);
  EXPECT_TRUE(j["profiles"].contains("fixed8") && j["profiles"].contains("float"));
  EXPECT_FALSE(j["profiles"].contains("clamp"));
  EXPECT_FALSE(j["device"].get<std::string>().empty());
  EXPECT_EQ(RunPs1x("fuzz --count 1 --precision nosuch").rc, 2);
  EXPECT_EQ(RunPs1x("fuzz --count 1 --versions 2.0").rc, 2);
  EXPECT_EQ(RunPs1x("fuzz --count 0").rc, 2);
}

}  // namespace
