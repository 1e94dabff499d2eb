// Runs every testdata/errors/*.psh through ps1x::CompileText and compares the diagnostics with
// the expectations written inline in the file.
//
// Convention (one expectation per comment, anywhere in the file):
//
//   ; expect-error LINE:COL CODE      an error with this code at this 1-based line and column
//   ; expect-warning LINE:COL CODE    the same for a warning
//   ; options: strict-d9              validate with ValidateOptions::strict_d9
//
// LINE is a number, or `.` for the line the comment is on (so an expectation can sit at the
// end of the offending line). CODE is written as printed: E2010, W2700. The file passes when
// the set of (severity, line, column, code) of its diagnostics, notes excluded, equals the set
// of expectations exactly. A file without any expectation fails: every file here is invalid.
//
// A second test checks that every code of frontend/validate/codes.h appears in some file.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "frontend/frontend.h"
#include "frontend/validate/codes.h"
#include "tests/support/files.h"
#include "tests/validate/test_files.h"

namespace ps1x {
namespace {

using Key = std::tuple<std::string, uint32_t, uint32_t, std::string>;  // severity line col code

struct Expectations {
  std::multiset<Key> keys;
  bool strict_d9 = false;
};

Expectations ParseExpectations(const std::string& text) {
  Expectations out;
  static const std::regex kExpect(R"(;\s*expect-(error|warning)\s+(\.|\d+):(\d+)\s+([EW]\d{4}))");
  static const std::regex kOptions(R"(;\s*options:\s*strict-d9)");
  std::istringstream in(text);
  std::string line;
  uint32_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (std::regex_search(line, kOptions)) out.strict_d9 = true;
    for (std::sregex_iterator it(line.begin(), line.end(), kExpect), end; it != end; ++it) {
      const std::smatch& m = *it;
      const uint32_t l = m[2] == "." ? number : static_cast<uint32_t>(std::stoul(m[2]));
      out.keys.insert({m[1], l, static_cast<uint32_t>(std::stoul(m[3])), m[4]});
    }
  }
  return out;
}

std::string Describe(const std::multiset<Key>& keys) {
  std::string s;
  for (const auto& [sev, line, col, code] : keys)
    s += "  " + sev + " " + std::to_string(line) + ":" + std::to_string(col) + " " + code + "\n";
  return s.empty() ? "  (none)\n" : s;
}

std::string TestName(const ::testing::TestParamInfo<std::filesystem::path>& info) {
  std::string name = info.param.stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

class ErrorFileTest : public ::testing::TestWithParam<std::filesystem::path> {};

TEST_P(ErrorFileTest, ReportsExactlyTheExpectedDiagnostics) {
  const std::string text = test::ReadFile(GetParam());
  const Expectations want = ParseExpectations(text);
  ASSERT_FALSE(want.keys.empty()) << "no expect-error/expect-warning comment in the file";
  SourceFile file(GetParam().filename().string(), text);
  FrontendOptions options;
  options.validate.strict_d9 = want.strict_d9;
  const FrontendResult result = CompileText(file, options);
  std::multiset<Key> got;
  for (const Diagnostic& d : result.diagnostics.list()) {
    const LineCol lc = file.Locate(d.span.begin);
    got.insert(
        {d.severity == Severity::kWarning ? "warning" : "error", lc.line, lc.column, CodeName(d)});
  }
  EXPECT_EQ(got, want.keys) << "expected:\n"
                            << Describe(want.keys) << "got:\n"
                            << Describe(got) << "diagnostics:\n"
                            << result.diagnostics.Format(file);
}

INSTANTIATE_TEST_SUITE_P(Errors, ErrorFileTest,
                         ::testing::ValuesIn(testing::ShaderFiles("testdata/errors")), TestName);

TEST(ErrorFileCoverage, EveryValidatorCodeHasAnErrorFile) {
  std::set<std::string> seen;
  for (const auto& path : testing::ShaderFiles("testdata/errors"))
    for (const Key& k : ParseExpectations(test::ReadFile(path)).keys) seen.insert(std::get<3>(k));
  for (const validate_codes::CodeInfo& c : validate_codes::kAllCodes) {
    // The parser accepts only ps.1.0-1.4, so this one is reachable from hand-built IR only
    // (validate_test.cc covers it).
    if (c.number == validate_codes::kUnsupportedVersion) continue;
    char name[8];
    std::snprintf(name, sizeof name, "%c%04u", c.warning ? 'W' : 'E', unsigned(c.number));
    EXPECT_TRUE(seen.count(name)) << name << " (" << c.name << ") has no file in testdata/errors";
  }
}

TEST(ErrorFileCoverage, CodesAreUnique) {
  std::set<uint16_t> numbers;
  for (const validate_codes::CodeInfo& c : validate_codes::kAllCodes)
    EXPECT_TRUE(numbers.insert(c.number).second) << c.name;
}

}  // namespace
}  // namespace ps1x
