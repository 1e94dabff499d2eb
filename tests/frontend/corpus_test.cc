// The testdata corpus: golden canonical text, print/parse round trip, validity, coverage.
//
// testdata/parse/NAME.psh is compared with NAME.psh.expected (its canonical printed IR); run
// with PS1X_UPDATE_GOLDENS=1 to rewrite the expected files, then review them with git diff.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "frontend/frontend.h"
#include "frontend/ir/printer.h"
#include "frontend/ir/verify.h"
#include "tests/support/files.h"
#include "tests/support/golden.h"

namespace ps1x {
namespace {

namespace fs = std::filesystem;
using test::ReadFile;

fs::path Root() {
  return fs::path(PS1X_SOURCE_DIR) / "testdata";
}

std::vector<fs::path> ParseCorpus() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(Root() / "parse"))
    if (e.path().extension() == ".psh") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Every .psh below testdata/ except testdata/errors/ (files meant to fail).
std::vector<fs::path> AllShaders() {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(Root())) {
    if (!e.is_regular_file() || e.path().extension() != ".psh") continue;
    fs::path rel = fs::relative(e.path(), Root());
    if (*rel.begin() == "errors") continue;
    out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

FrontendResult Compile(const fs::path& p, bool validate, std::string* formatted = nullptr) {
  SourceFile file(p.string(), ReadFile(p));
  FrontendOptions options;
  options.skip_validation = !validate;
  FrontendResult r = CompileText(file, options);
  if (formatted) *formatted = r.diagnostics.Format(file);
  return r;
}

TEST(CorpusTest, CorpusIsNotEmpty) {
  EXPECT_GE(ParseCorpus().size(), 30u);
}

TEST(CorpusTest, Goldens) {
  for (const fs::path& p : ParseCorpus()) {
    std::string diags;
    FrontendResult r = Compile(p, /*validate=*/false, &diags);
    ASSERT_TRUE(r.program) << diags;
    std::string text = ir::Print(*r.program);
    fs::path expected = p.string() + ".expected";
    EXPECT_TRUE(test::MatchesGolden(expected, text)) << p;
  }
}

TEST(CorpusTest, ParseCorpusValidates) {
  for (const fs::path& p : ParseCorpus()) {
    std::string diags;
    FrontendResult r = Compile(p, /*validate=*/true, &diags);
    EXPECT_TRUE(r.program.has_value()) << p << "\n" << diags;
    EXPECT_FALSE(r.diagnostics.HasErrors()) << diags;
  }
}

TEST(CorpusTest, PrintParseRoundTrip) {
  int checked = 0;
  for (const fs::path& p : AllShaders()) {
    FrontendResult r = Compile(p, /*validate=*/true);
    if (!r.program) continue;  // only programs that parse and validate
    ++checked;
    EXPECT_TRUE(ir::Verify(*r.program).empty()) << p;
    std::string printed = ir::Print(*r.program);
    SourceFile again("printed", printed);
    FrontendResult r2 = CompileText(again);
    ASSERT_TRUE(r2.program) << p << "\n" << r2.diagnostics.Format(again) << printed;
    EXPECT_TRUE(*r2.program == *r.program) << p << "\n" << printed;
    EXPECT_EQ(ir::Print(*r2.program), printed) << p;
  }
  EXPECT_GE(checked, 30);
}

// The corpus uses every instruction in every version where the opcode table has it, every
// source modifier and result modifier, co-issue and phase.
TEST(CorpusTest, CoversEveryInstructionInEveryVersion) {
  std::map<int, std::set<ir::Opcode>> used;  // version code -> opcodes
  std::set<ir::SrcMod> mods;
  std::set<int> shifts;
  bool sat = false, coissue = false, phase = false;
  for (const fs::path& p : ParseCorpus()) {
    FrontendResult r = Compile(p, /*validate=*/false);
    ASSERT_TRUE(r.program) << p;
    const ir::Program& prog = *r.program;
    phase |= prog.phase_index >= 0;
    for (const ir::Instruction& i : prog.instructions) {
      used[prog.version.code()].insert(i.op);
      shifts.insert(i.shift);
      sat |= i.saturate;
      coissue |= i.coissue;
      for (int s = 0; s < i.num_src; ++s) mods.insert(i.src[s].mod);
    }
  }
  for (int v = 10; v <= 14; ++v) {
    for (size_t op = 0; op < ir::kOpcodeCount; ++op) {
      const ir::OpcodeInfo& info = ir::Info(static_cast<ir::Opcode>(op));
      if (v < info.min_version || v > info.max_version) continue;
      EXPECT_TRUE(used[v].count(info.op))
          << info.mnemonic << " missing for ps." << v / 10 << "." << v % 10;
    }
  }
  for (int m = 0; m <= static_cast<int>(ir::SrcMod::kDw); ++m)
    EXPECT_TRUE(mods.count(static_cast<ir::SrcMod>(m))) << "source modifier " << m;
  for (int s = -3; s <= 3; ++s) EXPECT_TRUE(shifts.count(s)) << "shift " << s;
  EXPECT_TRUE(sat);
  EXPECT_TRUE(coissue);
  EXPECT_TRUE(phase);
}

}  // namespace
}  // namespace ps1x
