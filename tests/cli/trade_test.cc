// `ps1x trade`: the errors of each profile against the truth, derived by hand, and the shape of
// its JSON and table.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/files.h"
#include "tests/support/process.h"

namespace {

// c0 = (0.06, 0.06, 0.06, 1), c1 = 1; r1 = 4 * c0 * c0, r0 = 4 * r1 * c1. Per colour channel:
//   fixed8 (the truth for ps.1.1): c0 loads as round(15.3) = 15 -> 15/255; c0^2 * 4 =
//     0.0138408 -> round(3.529) = 4 -> 4/255; * 4 = 16/255 -> output code 16.
//   float and clamp: 0.06^2 * 4 * 4 = 0.0576 -> 14.688 -> 15 (every value within [-1, 1]).
//   fixed12: c0 -> round(245.76) = 246/4096; * c0 * 4 = 0.0144272 -> round(59.09) = 59/4096;
//     * 4 = 236/4096 = 0.0576172 -> 14.69 -> 15.
//   alpha: 1 * 1 * 4 clamps to 1 in every profile, then 1 * 4 -> 1: code 255 everywhere.
// So float, clamp and fixed12 differ from the truth by 1 in r, g and b of every pixel: max 1,
// mean 3/4, 100% of the pixels; fixed8 differs nowhere.
constexpr const char* kScene = R"({
  "shader_source": "ps.1.1\ndef c0, 0.06, 0.06, 0.06, 1\ndef c1, 1, 1, 1, 1\nmul_x4 r1, c0, c0\nmul_x4 r0, r1, c1\n",
  "size": [4, 2]
})";

TEST(TradeCommandTest, ErrorsAgainstTheTruthAsDerived) {
  ps1x::test::DefaultToLavapipe();
  ps1x::test::TempDir dir("ps1x_trade");
  dir.Write("s.json", kScene);
  ps1x::test::RunResult r =
      ps1x::test::RunPs1x(PS1X_BINARY, dir.path(), "trade s.json --rounds 1 --repeat 1 --json");
  if (r.exit_code == 4) GTEST_SKIP() << "no Vulkan device: " << r.err;
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["truth"], "default");
  ASSERT_EQ(j["scenes"].size(), 1u);
  const nlohmann::json& s = j["scenes"][0];
  EXPECT_EQ(s["truth"], "fixed8");
  EXPECT_EQ(s["size"], nlohmann::json::array({4, 2}));
  ASSERT_EQ(s["profiles"].size(), 4u);
  for (const nlohmann::json& p : s["profiles"]) {
    const bool truth = p["precision"] == "fixed8";
    EXPECT_EQ(p["error"]["max"], truth ? 0 : 1) << p.dump();
    EXPECT_DOUBLE_EQ(p["error"]["mean"].get<double>(), truth ? 0.0 : 0.75) << p.dump();
    EXPECT_EQ(p["error"]["pixels"], 8);
    EXPECT_EQ(p["error"]["pixels_differing"], truth ? 0 : 8) << p.dump();
    EXPECT_GT(p["time_ms"]["median"].get<double>(), 0.0);
    EXPECT_EQ(p["time_ms"]["runs"], 1);
  }
  EXPECT_EQ(s["profiles"][0]["precision"], "float");
  EXPECT_DOUBLE_EQ(s["profiles"][0]["time_ratio_to_float"].get<double>(), 1.0);
}

TEST(TradeCommandTest, TruthAndProfilesAreChosen) {
  ps1x::test::DefaultToLavapipe();
  ps1x::test::TempDir dir("ps1x_trade");
  dir.Write("s.json", kScene);
  // Against float: float itself is exact, fixed8 is one code off. float is drawn for the time
  // ratio although it is not listed.
  ps1x::test::RunResult r =
      ps1x::test::RunPs1x(PS1X_BINARY, dir.path(),
                          "trade s.json --truth float --profiles fixed8 --rounds 1 --repeat 1");
  if (r.exit_code == 4) GTEST_SKIP() << "no Vulkan device: " << r.err;
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("error against float"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| float | 1.00 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| 0 | 0.0000 | 0.00% |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| 1 | 0.7500 | 100.00% |"), std::string::npos) << r.out;
  // A profile that does not exist: usage error naming it.
  r = ps1x::test::RunPs1x(PS1X_BINARY, dir.path(), "trade s.json --profiles fixed9");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'fixed9'"), std::string::npos) << r.err;
}

}  // namespace
