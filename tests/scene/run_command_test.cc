// `ps1x run` end to end: exit codes, failure messages and the JSON object.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

struct Result {
  int code = -1;
  std::string out;
};

std::string WriteScene(const std::string& name, const std::string& json) {
  std::string path = (std::filesystem::temp_directory_path() /
                      ("ps1x_run_test_" + std::to_string(::getpid()) + "_" + name))
                         .string();
  std::ofstream(path) << json;
  return path;
}

// Runs ps1x with `args`, capturing stdout (stderr goes to a file appended to `out`).
Result Ps1x(const std::string& args) {
  std::string err = WriteScene("stderr.txt", "");
  std::string cmd = std::string(PS1X_BINARY) + " " + args + " 2>" + err;
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream e(err);
  r.out += std::string(std::istreambuf_iterator<char>(e), {});
  std::remove(err.c_str());
  return r;
}

// v0 = (0.25, 0.5, 1, 1) everywhere; float output (63.75, 127.5, 255, 255) ->
// round_even -> (64, 128, 255, 255). fixed8 quantizes v0 on load: 0.25 * 255 = 63.75 -> 64,
// 0.5 * 255 = 127.5 -> 128 (tie to even), so both profiles give (64, 128, 255, 255).
constexpr const char* kScene = R"({
  "shader_source": "ps.1.1\nmov r0, v0\n", "size": [2, 2],
  "precisions": ["fixed8", "float"],
  "inputs": {"v0": [0.25, 0.5, 1, 1]},
  "expect": [{"pixel": [1, 0], "rgba8": [64, 128, 255, 255]}]})";

TEST(RunCommandTest, PassingSceneExitsZero) {
  std::string path = WriteScene("pass.json", kScene);
  Result r = Ps1x("run " + path);
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("reference fixed8 2x2: 1 passed, 0 failed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("reference float 2x2: 1 passed, 0 failed"), std::string::npos) << r.out;
  std::remove(path.c_str());
}

TEST(RunCommandTest, JsonObjectFollowsTheContract) {
  std::string path = WriteScene("json.json", kScene);
  Result r = Ps1x("run " + path + " --json --precision float --repeat 3");
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out.substr(0, r.out.find('\n')), nullptr, false);
  ASSERT_TRUE(j.is_object()) << r.out;
  EXPECT_EQ(j["backend"], "reference");
  EXPECT_EQ(j["precision"], "float");
  EXPECT_EQ(j["size"], nlohmann::json::parse("[2, 2]"));
  ASSERT_EQ(j["probes"].size(), 1u);
  EXPECT_EQ(j["probes"][0]["pixel"], nlohmann::json::parse("[1, 0]"));
  EXPECT_EQ(j["probes"][0]["rgba8"], nlohmann::json::parse("[64, 128, 255, 255]"));
  EXPECT_EQ(j["probes"][0]["rgba"][1], 0.5);
  EXPECT_EQ(j["probes"][0]["discarded"], false);
  EXPECT_EQ(j["expect"]["passed"], 1);
  EXPECT_EQ(j["expect"]["failed"], 0);
  EXPECT_EQ(j["timing_ms"]["runs"], 3);
  EXPECT_LE(j["timing_ms"]["min"].get<double>(), j["timing_ms"]["median"].get<double>());
  EXPECT_FALSE(j.contains("runs"));
  std::remove(path.c_str());
}

TEST(RunCommandTest, SeveralProfilesListEachRun) {
  std::string path = WriteScene("multi.json", kScene);
  Result r = Ps1x("run " + path + " --json");
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out.substr(0, r.out.find('\n')), nullptr, false);
  ASSERT_TRUE(j.is_object()) << r.out;
  EXPECT_EQ(j["precision"], "fixed8");
  EXPECT_EQ(j["expect"]["passed"], 2);  // summed over both runs
  ASSERT_EQ(j["runs"].size(), 2u);
  EXPECT_EQ(j["runs"][1]["precision"], "float");
  std::remove(path.c_str());
}

TEST(RunCommandTest, FailingExpectationExitsThree) {
  std::string path = WriteScene("fail.json", R"({
    "shader_source": "ps.1.1\nmov r0, v0\n", "size": [2, 2], "precision": "float",
    "inputs": {"v0": [0.25, 0.5, 1, 1]},
    "expect": [{"pixel": [0, 1], "rgba8": [60, null, 255, 255], "tolerance": 2}]})");
  Result r = Ps1x("run " + path);
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("float: pixel [0, 1]: expected rgba8 [60, null, 255, 255], got "
                       "[64, 128, 255, 255] (tolerance 2)"),
            std::string::npos)
      << r.out;
  std::remove(path.c_str());
}

TEST(RunCommandTest, InvalidSceneExitsOne) {
  std::string path = WriteScene("bad.json", R"({"shader_source": "ps.1.1\nmov r0, v0\n",
    "size": [2, 2]})");
  Result r = Ps1x("run " + path);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("reads colour input v0"), std::string::npos) << r.out;
  std::remove(path.c_str());
}

TEST(RunCommandTest, UsageErrorsExitTwo) {
  EXPECT_EQ(Ps1x("run /nonexistent/scene.json").code, 2);
  std::string path = WriteScene("usage.json", kScene);
  EXPECT_EQ(Ps1x("run " + path + " --precision fixed9").code, 2);
  EXPECT_EQ(Ps1x("run " + path + " --backend metal").code, 2);
  std::remove(path.c_str());
}

TEST(RunCommandTest, WritesOneImagePerProfile) {
  std::string path = WriteScene("img.json", kScene);
  std::string png = WriteScene("img.png", "");
  std::remove(png.c_str());
  Result r = Ps1x("run " + path + " -o " + png);
  ASSERT_EQ(r.code, 0) << r.out;
  std::string base = png.substr(0, png.size() - 4);
  EXPECT_TRUE(std::filesystem::exists(base + ".fixed8.png"));
  EXPECT_TRUE(std::filesystem::exists(base + ".float.png"));
  std::remove((base + ".fixed8.png").c_str());
  std::remove((base + ".float.png").c_str());
  r = Ps1x("run " + path + " --precision float -o " + png);
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(std::filesystem::exists(png));
  std::remove(png.c_str());
  std::remove(path.c_str());
}

}  // namespace
