// The preprocessor in front of the parser: when it runs, what it expands, where diagnostics
// land (the file, line and column they were written at, with "included from" notes), and
// that hostile input ends with a diagnostic instead of a crash or a hang.
#include "frontend/preprocess.h"

#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <random>
#include <string>

#include "frontend/frontend.h"
#include "frontend/ir/printer.h"
#include "frontend/parser_codes.h"

namespace ps1x {
namespace {

namespace pc = parse_codes;

// In-memory include files by name.
IncludeHandler Files(std::map<std::string, std::string> files) {
  return [files = std::move(files)](const std::string& name, bool,
                                    const std::string&) -> Result<IncludedFile> {
    auto it = files.find(name);
    if (it == files.end()) return Error{ErrorKind::kIo, "not in the test's files"};
    return IncludedFile{it->first, it->second};
  };
}

struct Compiled {
  FrontendResult result;
  std::string formatted;
  std::string program;  // canonical text when it compiled
  // "FILE:LINE:COL CODE" of every diagnostic, in the order reported.
  std::string positions;
};

Compiled Pre(const std::string& text, PreprocessOptions options = {}, bool validate = false) {
  SourceFile file("main.psh", text);
  FrontendOptions fo;
  fo.skip_validation = !validate;
  fo.preprocess = std::move(options);
  Compiled c;
  c.result = CompileText(file, fo);
  const SourceFile& spans = c.result.SpanFile(file);
  c.formatted = c.result.diagnostics.Format(spans);
  if (c.result.program) c.program = ir::Print(*c.result.program);
  for (const Diagnostic& d : c.result.diagnostics.list()) {
    SourceOrigin o = spans.Origin(d.span.begin);
    LineCol lc = o.file->Locate(o.offset);
    c.positions += o.file->name() + ":" + std::to_string(lc.line) + ":" +
                   std::to_string(lc.column) + " " + CodeName(d) + "\n";
  }
  return c;
}

TEST(PreprocessTest, RunsOnlyWhenThereIsWork) {
  PreprocessOptions none;
  EXPECT_FALSE(NeedsPreprocessing("ps.1.1\nmov r0, v0\n", none));
  EXPECT_FALSE(NeedsPreprocessing("ps.1.1 ; #define X\n// #if 0\n/*\n#endif */\n", none));
  EXPECT_FALSE(NeedsPreprocessing("ps.1.1\nmov r0, v0 # not a directive\n", none));
  EXPECT_TRUE(NeedsPreprocessing("ps.1.1\n  #define X r0\n", none));
  EXPECT_TRUE(NeedsPreprocessing("\t# if 1\n", none));
  PreprocessOptions defines;
  defines.defines.push_back({"X", "1"});
  EXPECT_TRUE(NeedsPreprocessing("ps.1.1\n", defines));
  // Without directives the text goes to the parser as it is.
  Compiled c = Pre("ps.1.1\nmov r0, v0\n");
  EXPECT_EQ(c.result.preprocessed, nullptr);
}

TEST(PreprocessTest, ConditionalsAndMacros) {
  const char* text =
      "#define COLOUR v0\n"
      "#define MODULATE(d, a, b) mul d, a, b\n"
      "ps.1.1\n"
      "#if defined(BRIGHT) && BRIGHT > 1\n"
      "MODULATE(r0, COLOUR, c1)\n"
      "#elif defined(BRIGHT)\n"
      "mov r0, c1\n"
      "#else\n"
      "mov r0, COLOUR ; an assembler comment with an apostrophe: it's fine\n"
      "#endif\n";
  Compiled plain = Pre(text);
  ASSERT_TRUE(plain.result.program) << plain.formatted;
  EXPECT_EQ(plain.program, "ps.1.1\nmov r0, v0\n");
  PreprocessOptions one;
  one.defines.push_back({"BRIGHT", "1"});
  Compiled b1 = Pre(text, one);
  ASSERT_TRUE(b1.result.program) << b1.formatted;
  EXPECT_EQ(b1.program, "ps.1.1\nmov r0, c1\n");
  PreprocessOptions two;
  two.defines.push_back({"BRIGHT", "2"});
  Compiled b2 = Pre(text, two);
  ASSERT_TRUE(b2.result.program) << b2.formatted;
  EXPECT_EQ(b2.program, "ps.1.1\nmul r0, v0, c1\n");
}

TEST(PreprocessTest, DefinesApplyWithoutDirectives) {
  PreprocessOptions o;
  o.defines.push_back({"SRC", "c3"});
  Compiled c = Pre("ps.1.1\nmov r0, SRC\n", o);
  ASSERT_TRUE(c.result.program) << c.formatted;
  EXPECT_EQ(c.program, "ps.1.1\nmov r0, c3\n");
}

TEST(PreprocessTest, DiagnosticsStayOnTheirOriginalLines) {
  // Lines 1-3 are directives; the broken register is on line 5, column 9.
  Compiled c = Pre("#define A 1\n#if A\n#endif\nps.1.1\nmov r0, r999\n");
  EXPECT_EQ(c.positions, "main.psh:5:9 E1013\n");
  EXPECT_NE(c.formatted.find("main.psh:5:9: error:"), std::string::npos) << c.formatted;
  EXPECT_NE(c.formatted.find(" 5 | mov r0, r999\n"), std::string::npos) << c.formatted;
  // Tabs and a one-line shader after a directive keep their columns.
  Compiled tab = Pre("#define X\nps.1.1\ttex t0\tmov r0, t9x\n");
  EXPECT_EQ(tab.positions, "main.psh:2:23 E1012\n");
  // A token that comes from a macro is reported where the macro is used.
  Compiled macro = Pre("#define BAD r999\nps.1.1\nmov r0,   BAD\n");
  EXPECT_EQ(macro.positions, "main.psh:3:11 E1013\n");
  // #line has no effect on the lines diagnostics name.
  Compiled line = Pre("ps.1.1\n#line 100 \"other.psh\"\nfoo\n");
  EXPECT_EQ(line.positions, "main.psh:3:1 E1007\n");
}

TEST(PreprocessTest, IncludedFilesAndNotes) {
  PreprocessOptions o;
  o.include = Files({{"lib.inc", "#pragma once\n#define LIGHT c2\nmov r1, LIGHT\nmov r2, r777\n"},
                     {"guarded.inc", "#ifndef G\n#define G\nmov r3, v0\n#endif\n"}});
  Compiled c =
      Pre("ps.1.1\n#include \"lib.inc\"\n#include \"lib.inc\"\n#include \"guarded.inc\"\n"
          "  #include <guarded.inc>\nmov r0, LIGHT\n",
          o);
  // The error is in lib.inc, line 4 column 9, included from main.psh line 2.
  EXPECT_EQ(c.positions, "lib.inc:4:9 E1013\n");
  EXPECT_NE(c.formatted.find("lib.inc:4:9: error: register number '777' is out of range"),
            std::string::npos)
      << c.formatted;
  EXPECT_NE(c.formatted.find(" 4 | mov r2, r777\n"), std::string::npos) << c.formatted;
  EXPECT_NE(c.formatted.find("main.psh:2:1: note: in the file included from here\n"
                             " 2 | #include \"lib.inc\"\n"),
            std::string::npos)
      << c.formatted;
  // Without the error: #pragma once and the guard include each file once.
  o.include = Files({{"lib.inc", "#pragma once\n#define LIGHT c2\nmov r1, LIGHT\n"},
                     {"guarded.inc", "#ifndef G\n#define G\nmov r3, v0\n#endif\n"}});
  Compiled ok =
      Pre("ps.1.1\n#include \"lib.inc\"\n#include \"lib.inc\"\n#include \"guarded.inc\"\n"
          "  #include <guarded.inc>\nmov r0, LIGHT\n",
          o);
  ASSERT_TRUE(ok.result.program) << ok.formatted;
  EXPECT_EQ(ok.program, "ps.1.1\nmov r1, c2\nmov r3, v0\nmov r0, c2\n");
}

TEST(PreprocessTest, NestedIncludeNotesNameEveryLevel) {
  PreprocessOptions o;
  o.include = Files({{"a.inc", "\n#include \"b.inc\"\n"}, {"b.inc", "mov r0, q0\n"}});
  Compiled c = Pre("ps.1.1\n#include \"a.inc\"\n", o);
  EXPECT_EQ(c.positions, "b.inc:1:9 E1012\n");
  size_t b = c.formatted.find("b.inc:1:9: error:");
  size_t a = c.formatted.find("a.inc:2:1: note: in the file included from here");
  size_t m = c.formatted.find("main.psh:2:1: note: in the file included from here");
  ASSERT_NE(b, std::string::npos) << c.formatted;
  ASSERT_NE(a, std::string::npos) << c.formatted;
  ASSERT_NE(m, std::string::npos) << c.formatted;
  EXPECT_LT(b, a);
  EXPECT_LT(a, m);
}

TEST(PreprocessTest, ErrorsAreDiagnostics) {
  PreprocessOptions o;
  o.include = Files({});
  Compiled missing = Pre("ps.1.1\n\n#include \"nowhere.inc\"\nmov r0, v0\n", o);
  EXPECT_EQ(missing.positions, "main.psh:3:1 E1031\n");
  EXPECT_NE(missing.formatted.find("cannot include 'nowhere.inc': not in the test's files"),
            std::string::npos)
      << missing.formatted;
  EXPECT_EQ(Pre("ps.1.1\n#error the lighting model is not chosen\n").positions,
            "main.psh:2:1 E1033\n");
  EXPECT_NE(Pre("ps.1.1\n#error the lighting model is not chosen\n")
                .formatted.find("#error: the lighting model is not chosen"),
            std::string::npos);
  Compiled warn = Pre("ps.1.1\n#warning old path\nmov r0, v0\n");
  EXPECT_EQ(warn.positions, "main.psh:2:1 W1034\n");
  EXPECT_TRUE(warn.result.program) << warn.formatted;
  EXPECT_EQ(Pre("ps.1.1\n#if 1\nmov r0, v0\n").positions.substr(0, 9), "main.psh:");
  EXPECT_FALSE(Pre("ps.1.1\n#if 1\nmov r0, v0\n").result.program);
  EXPECT_FALSE(Pre("ps.1.1\n#endif\n").result.program);
  EXPECT_FALSE(Pre("ps.1.1\n#if (1 +\n#endif\n").result.program);
  EXPECT_FALSE(Pre("ps.1.1\n#define F(a) a\nF(r0\n").result.program);
  // A bad -D is reported, not thrown.
  PreprocessOptions bad;
  bad.defines.push_back({"1X", "2"});
  EXPECT_FALSE(Pre("ps.1.1\n", bad).result.program);
}

TEST(PreprocessTest, HostileInputEndsWithADiagnostic) {
  auto quick = [](const std::string& text, PreprocessOptions o, uint16_t code) {
    auto t0 = std::chrono::steady_clock::now();
    Compiled c = Pre(text, std::move(o));
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(s, 20.0) << text.substr(0, 80);
    EXPECT_FALSE(c.result.program);
    bool found = false;
    for (const Diagnostic& d : c.result.diagnostics.list()) found |= d.code == code;
    EXPECT_TRUE(found) << c.formatted;
  };
  // A file that includes itself, once or twice per level.
  PreprocessOptions loop;
  loop.include = Files({{"self.inc", "#include \"self.inc\"\n"},
                        {"two.inc", "#include \"two.inc\"\n#include \"two.inc\"\n"}});
  quick("ps.1.1\n#include \"self.inc\"\n", loop, pc::kIncludeLimit);
  quick("ps.1.1\n#include \"two.inc\"\n", loop, pc::kIncludeLimit);
  // Exponential expansion: each level doubles the tokens.
  std::string doubling = "ps.1.1\n#define M0 nop\n";
  for (int i = 1; i <= 40; ++i)
    doubling += "#define M" + std::to_string(i) + " M" + std::to_string(i - 1) + " M" +
                std::to_string(i - 1) + "\n";
  doubling += "M40\n";
  quick(doubling, {}, pc::kExpansionLimit);
  // Deep parentheses (the library's expression parser recurses on them).
  quick("ps.1.1\n#if " + std::string(100000, '(') + "1\n#endif\n", {}, pc::kExpansionLimit);
  quick("ps.1.1\n#define F(x) x\n" + std::string(5000, 'F') + "\n" + std::string(100000, '('), {},
        pc::kExpansionLimit);
}

TEST(PreprocessTest, RandomBytesAfterADirectiveNeverCrash) {
  std::mt19937 rng(1234);
  const std::string alphabet = "#ifdefineluc()\"<>\\/*;,.+-_ \n\trvct0123'?\x01\xff";
  for (int i = 0; i < 300; ++i) {
    std::string text = "#define A(x) x\n";
    int n = int(rng() % 200);
    for (int k = 0; k < n; ++k) text += alphabet[rng() % alphabet.size()];
    PreprocessOptions o;
    o.include = Files({{"x", "#include \"x\"\n"}});
    Compiled c = Pre(text, o);
    (void)c;
  }
}

}  // namespace
}  // namespace ps1x
