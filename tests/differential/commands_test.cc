// `ps1x devices`, `--device` / PS1X_DEVICE on run and check, and `ps1x fuzz` as programs.
// Skipped where the binary reports no Vulkan device (exit code 4).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/process.h"

namespace {

using ps1x::test::RunResult;

// Runs `ENV ps1x ARGS` in the current folder.
RunResult RunPs1x(const std::string& args, const std::string& env = "") {
  ps1x::test::DefaultToLavapipe();
  return ps1x::test::RunShell(std::filesystem::current_path(),
                              env + " '" + std::string(PS1X_BINARY) + "' " + args);
}

const std::string kScene = std::string(PS1X_SOURCE_DIR) + "/testdata/scenes/1.1_add.json";

TEST(DevicesCommandTest, ListsTheDevicesAndRunsPickOne) {
  const RunResult list = RunPs1x("devices --json");
  if (list.exit_code == 4) GTEST_SKIP() << "no Vulkan device";
  ASSERT_EQ(list.exit_code, 0) << list.out;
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
    const RunResult run = RunPs1x("run '" + kScene + "' --backend vulkan --json " + args, env);
    ASSERT_EQ(run.exit_code, 0) << args << env << run.out;
    const auto rj = nlohmann::json::parse(run.out, nullptr, false);
    ASSERT_FALSE(rj.is_discarded()) << run.out;
    EXPECT_EQ(rj["device_info"]["name"], name);
    EXPECT_EQ(rj["device_info"]["driver_version"], d["driver_version"]);
    EXPECT_NE(rj["device"].get<std::string>().find(name), std::string::npos);
    const RunResult check = RunPs1x("check '" + kScene + "' --json " + args, env);
    ASSERT_EQ(check.exit_code, 0) << check.out;
    const auto cj = nlohmann::json::parse(check.out, nullptr, false);
    EXPECT_EQ(cj["device_info"]["name"], name);
  }
}

TEST(DevicesCommandTest, AnUnknownDeviceIsExitCode4) {
  if (RunPs1x("devices").exit_code == 4) GTEST_SKIP() << "no Vulkan device";
  EXPECT_EQ(RunPs1x("run '" + kScene + "' --backend vulkan --device 99").exit_code, 4);
  EXPECT_EQ(RunPs1x("check '" + kScene + "' --device no-such-gpu").exit_code, 4);
  EXPECT_EQ(RunPs1x("check '" + kScene + "'", "PS1X_DEVICE=no-such-gpu").exit_code, 4);
  EXPECT_EQ(RunPs1x("fuzz --count 1 --device no-such-gpu").exit_code, 4);
}

TEST(FuzzCommandTest, SummaryAndUsage) {
  const RunResult r = RunPs1x("fuzz --count 3 --seed 8 --precision fixed8,float --quiet");
  if (r.exit_code == 4) GTEST_SKIP() << "no Vulkan device";
  EXPECT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.out;
  EXPECT_EQ(j["programs"], 3);
  EXPECT_EQ(j["mismatched"], 0);
  EXPECT_TRUE(j["profiles"].contains("fixed8") && j["profiles"].contains("float"));
  EXPECT_FALSE(j["profiles"].contains("clamp"));
  EXPECT_FALSE(j["device"].get<std::string>().empty());
  EXPECT_EQ(RunPs1x("fuzz --count 1 --precision nosuch").exit_code, 2);
  EXPECT_EQ(RunPs1x("fuzz --count 1 --versions 2.0").exit_code, 2);
  EXPECT_EQ(RunPs1x("fuzz --count 0").exit_code, 2);
}

}  // namespace
