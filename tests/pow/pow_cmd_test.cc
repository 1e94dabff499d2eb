// `ps1x pow ...` through the real command definition (runtime/cli/pow_cmd.cc) on a CLI11 app
// shaped like the ps1x root, with standard output captured.
#include <gtest/gtest.h>
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "runtime/cli/commands.h"

namespace ps1x::cli {
namespace {

struct Result {
  int rc = -1;
  std::string out;
  std::string err;
};

// Parses and runs like main(): parse errors other than --help are usage errors (2).
Result RunPow(std::vector<std::string> args) {
  CLI::App app{"ps1x", "ps1x"};
  app.require_subcommand(1);
  Action action = AddPowCommand(app);
  std::vector<const char*> argv{"ps1x", "pow"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  Result r;
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
    r.rc = action();
  } catch (const CLI::ParseError& e) {
    r.rc = app.exit(e) == 0 ? kExitOk : kExitUsage;
  }
  r.out = testing::internal::GetCapturedStdout();
  r.err = testing::internal::GetCapturedStderr();
  return r;
}

std::vector<std::string> Keys(const nlohmann::json& j) {
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  return keys;
}

// fit --json: exactly the keys n, m, A, B, k, max_error, x_at_max (two positions); the
// chapter's m = 2, n = 18 values.
TEST(PowCli, FitJson) {
  Result r = RunPow({"fit", "--n", "18", "--m", "2", "--json"});
  ASSERT_EQ(r.rc, 0) << r.out;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(Keys(j), (std::vector<std::string>{"A", "B", "k", "m", "max_error", "n", "x_at_max"}));
  EXPECT_EQ(j["n"], 18.0);
  EXPECT_EQ(j["m"], 2);
  EXPECT_NEAR(j["A"].get<double>(), 6.645, 5e-4);
  EXPECT_NEAR(j["A"].get<double>() + j["B"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(j["max_error"].get<double>(), 0.063146, 2e-5);
  ASSERT_EQ(j["x_at_max"].size(), 2u);
  EXPECT_LT(j["x_at_max"][0].get<double>(), j["k"].get<double>());
  EXPECT_GT(j["x_at_max"][1].get<double>(), j["k"].get<double>());
}

// The human-readable form is an aligned table: every row has its value at the same column.
TEST(PowCli, FitTable) {
  Result r = RunPow({"fit", "--n", "16", "--m", "4"});
  ASSERT_EQ(r.rc, 0);
  std::istringstream in(r.out);
  std::string line;
  size_t column = 0, rows = 0;
  while (std::getline(in, line)) {
    size_t key_end = line.find(' ');
    size_t value = line.find_first_not_of(' ', key_end);
    ASSERT_NE(value, std::string::npos) << line;
    if (rows++ == 0) column = value;
    EXPECT_EQ(value, column) << line;
  }
  EXPECT_GE(rows, 7u);
  EXPECT_NE(r.out.find("max_error"), std::string::npos);
}

// range --json: keys m, modifiers, K, ab_range, max_n (plus peak_intermediate); all _x4 with
// m = 2 is K = 64, range 8, max_n about 21.8.
TEST(PowCli, RangeJson) {
  Result r = RunPow({"range", "--m", "2", "--modifiers", "x4,x4", "--json"});
  ASSERT_EQ(r.rc, 0) << r.out;
  nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"m", "modifiers", "K", "ab_range", "max_n"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["m"], 2);
  EXPECT_EQ(j["modifiers"], (nlohmann::json{"x4", "x4"}));
  EXPECT_EQ(j["K"], 64.0);
  EXPECT_EQ(j["ab_range"], 8.0);
  EXPECT_NEAR(j["max_n"].get<double>(), 21.8, 0.05);

  // A range below 1/2 admits nothing: max_n is null.
  r = RunPow({"range", "--modifiers", "d2,d2", "--json"});
  ASSERT_EQ(r.rc, 0);
  EXPECT_TRUE(nlohmann::json::parse(r.out)["max_n"].is_null());
}

// emit writes a program to standard output or -o; a too-large exponent exits 1 with the
// largest n; malformed arguments exit 2.
TEST(PowCli, Emit) {
  Result r = RunPow({"emit", "--n", "18", "--m", "2", "--version", "ps.1.1", "--input", "t0"});
  ASSERT_EQ(r.rc, 0);
  EXPECT_EQ(r.out.rfind("ps.1.1\n", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("mad_x4_sat r0, c0, t0, c1"), std::string::npos) << r.out;

  std::string path = testing::TempDir() + "pow_emit_test.psh";
  r = RunPow({"emit", "--m", "4", "--version", "ps.1.4", "--input", "t0", "--per-pixel", "t1.a",
              "-o", path});
  ASSERT_EQ(r.rc, 0);
  EXPECT_EQ(r.out, "");
  std::ifstream f(path);
  std::stringstream text;
  text << f.rdbuf();
  EXPECT_NE(text.str().find("-r1.a, 1-r0, c0"), std::string::npos) << text.str();
  std::remove(path.c_str());

  EXPECT_EQ(RunPow({"emit", "--n", "30", "--m", "2", "--version", "ps.1.1", "--input", "t0"}).rc,
            kExitInvalidInput);
  EXPECT_EQ(RunPow({"emit", "--n", "18", "--m", "2", "--version", "ps.1.1", "--input", "t0",
                    "--modifiers", "x8,x8"})
                .rc,
            kExitUsage);
  EXPECT_EQ(RunPow({"emit", "--n", "18", "--m", "2", "--version", "ps.3.0", "--input", "t0"}).rc,
            kExitUsage);
  EXPECT_EQ(RunPow({"emit", "--n", "18", "--m", "2", "--version", "ps.1.1", "--input", "r0"}).rc,
            kExitUsage);
  EXPECT_EQ(RunPow({"emit", "--m", "2", "--version", "ps.1.1", "--input", "t0"}).rc, kExitUsage);
  EXPECT_EQ(RunPow({"emit", "--n", "18", "--m", "2", "--version", "ps.1.1", "--input", "t0", "-o",
                    "/nonexistent-dir/x.psh"})
                .rc,
            kExitUsage);
}

// optimize --json reports the real-number and the optimized constants side by side.
TEST(PowCli, OptimizeJson) {
  Result r = RunPow(
      {"optimize", "--n", "18", "--m", "2", "--precision", "fixed8", "--window", "2", "--json"});
  ASSERT_EQ(r.rc, 0) << r.out;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["precision"], "fixed8");
  for (const char* side : {"emitted", "optimized"})
    for (const char* key : {"modifiers", "A_prime", "B_prime", "measured_error", "worst_x"})
      EXPECT_TRUE(j[side].contains(key)) << side << "." << key;
  EXPECT_LE(j["optimized"]["measured_error"].get<double>(),
            j["emitted"]["measured_error"].get<double>());
  EXPECT_NEAR(j["fit_error"].get<double>(), 0.063146, 2e-5);
  EXPECT_EQ(RunPow({"optimize", "--n", "30", "--m", "2"}).rc, kExitInvalidInput);
}

TEST(PowCli, UsageErrors) {
  EXPECT_EQ(RunPow({"fit", "--n", "18", "--m", "3"}).rc, kExitUsage);
  EXPECT_EQ(RunPow({"fit", "--n", "1", "--m", "2"}).rc, kExitUsage);
  EXPECT_EQ(RunPow({"fit", "--n", "abc", "--m", "2"}).rc, kExitUsage);
  EXPECT_EQ(RunPow({"fit", "--m", "2"}).rc, kExitUsage);
  EXPECT_EQ(RunPow({"range", "--m", "4", "--modifiers", "x4,x4"}).rc, kExitUsage);
  // An m outside 1, 2, ..., 128 is named as such, not as a count of multipliers.
  Result big_m = RunPow({"range", "--m", "1024", "--modifiers", "x4"});
  EXPECT_EQ(big_m.rc, kExitUsage);
  EXPECT_EQ(big_m.err, "ps1x: error: m must be a power of two from 1 to 128 (got 1024)\n");
  EXPECT_EQ(RunPow({"range", "--modifiers", "x9"}).rc, kExitUsage);
  EXPECT_EQ(RunPow({"range", "--modifiers", "x8,x8", "--version", "ps.1.3"}).rc, kExitUsage);
  EXPECT_EQ(RunPow({}).rc, kExitUsage);
}

}  // namespace
}  // namespace ps1x::cli
