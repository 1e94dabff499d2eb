// <ps1x/ps1x_fuzz.h>: a campaign on the device checks every program in every profile, the seed
// fixes the programs, the options are checked, and without a device the campaign stops with
// kNoDevice.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <mutex>
#include <string>
#include <vector>

#include "ps1x/ps1x.h"
#include "ps1x/ps1x_fuzz.h"

namespace {

TEST(FuzzApiTest, RejectsBadOptionsWithASentence) {
  auto error_of = [](auto change) {
    ps1x::FuzzOptions o;
    change(o);
    ps1x::FuzzResult r = ps1x::RunFuzzCampaign(o, nullptr);
    EXPECT_EQ(r.status, ps1x::RunStatus::kInvalidInput);
    EXPECT_EQ(r.programs, 0u);
    return r.error;
  };
  EXPECT_NE(error_of([](auto& o) { o.count = 0; }).find("count"), std::string::npos);
  EXPECT_NE(error_of([](auto& o) { o.precisions.clear(); }).find("precision"), std::string::npos);
  EXPECT_NE(error_of([](auto& o) {
              o.precisions = {"fixed8", "bogus"};
            }).find("'bogus'"),
            std::string::npos);
  EXPECT_NE(error_of([](auto& o) { o.jobs = 0; }).find("jobs"), std::string::npos);
  EXPECT_NE(error_of([](auto& o) { o.variants = 17; }).find("variants"), std::string::npos);
  EXPECT_NE(error_of([](auto& o) { o.max_version = 15; }).find("versions"), std::string::npos);
  EXPECT_NE(error_of([](auto& o) {
              o.min_version = 13;
              o.max_version = 12;
            }).find("versions"),
            std::string::npos);
  EXPECT_NE(error_of([](auto& o) { o.width = 0; }).find("framebuffer"), std::string::npos);
  EXPECT_NE(error_of([](auto& o) { o.linear_percent = 101; }).find("linear"), std::string::npos);
  EXPECT_NE(error_of([](auto& o) { o.time_limit_s = -1; }).find("time limit"), std::string::npos);
}

TEST(FuzzApiTest, WithoutADeviceTheCampaignStopsAtItsFirstCheck) {
  ps1x::FuzzOptions o;
  o.count = 50;
  ps1x::FuzzResult r = ps1x::RunFuzzCampaign(o, nullptr);
  EXPECT_EQ(r.status, ps1x::RunStatus::kNoDevice);
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.error, "no usable Vulkan device");
  EXPECT_LT(r.programs, 50u);
  nlohmann::json j = nlohmann::json::parse(r.summary_json);
  EXPECT_EQ(j["error"], "no usable Vulkan device");
  EXPECT_EQ(j["requested"], 50);
}

TEST(FuzzApiTest, ChecksEveryProgramInEveryProfileOnTheDevice) {
  ps1x::DeviceResult dev = ps1x::CreateDevice();
  if (!dev.device) GTEST_SKIP() << "no Vulkan device: " << dev.error;
  ps1x::FuzzOptions o;
  o.count = 25;
  o.seed = 7;
  o.precisions = {"fixed8", "float"};
  o.min_version = o.max_version = 14;
  o.width = o.height = 4;
  std::mutex lines_mutex;
  std::vector<std::string> lines;
  o.progress = [&](const std::string& line) {
    std::lock_guard<std::mutex> lock(lines_mutex);
    lines.push_back(line);
  };
  ps1x::FuzzResult r = ps1x::RunFuzzCampaign(o, dev.device.get());
  ASSERT_TRUE(r.passed()) << r.error << "\n" << r.summary_json;
  EXPECT_EQ(r.programs, 25u);
  EXPECT_EQ(r.mismatched, 0u);
  EXPECT_EQ(r.generator_bugs, 0u);
  EXPECT_FALSE(r.time_limit_reached);
  EXPECT_FALSE(r.device.empty());
  nlohmann::json j = nlohmann::json::parse(r.summary_json);
  EXPECT_EQ(j["programs"], 25);
  EXPECT_EQ(j["profiles"]["fixed8"]["checked"], 25);
  EXPECT_EQ(j["profiles"]["float"]["checked"], 25);
  EXPECT_EQ(j["versions"], (nlohmann::json{{"1.4", 25}}));
  EXPECT_EQ(j["passed"], true);
  EXPECT_EQ(j["device"], r.device);
  // The progress line after the 25th program.
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back().rfind("ps1x fuzz: 25/25 programs, ", 0), 0u) << lines.back();

  // The same seed gives the same programs, whatever the number of workers.
  o.progress = nullptr;
  o.jobs = 3;
  ps1x::FuzzResult again = ps1x::RunFuzzCampaign(o, dev.device.get());
  ASSERT_TRUE(again.passed()) << again.error;
  nlohmann::json k = nlohmann::json::parse(again.summary_json);
  EXPECT_EQ(k["instructions"], j["instructions"]);
  o.seed = 8;
  nlohmann::json other =
      nlohmann::json::parse(ps1x::RunFuzzCampaign(o, dev.device.get()).summary_json);
  EXPECT_NE(other["instructions"], j["instructions"]);
}

}  // namespace
