// Every valid program of testdata/ through the token stream: text -> tokens -> IR equals
// text -> IR, tokens -> IR -> tokens is the identity, and the GLSL generated from the token
// input is the GLSL generated from the text. Also the golden token lists beside the parse
// corpus (testdata/parse/NAME.psh + NAME.pso.hex); PS1X_UPDATE_GOLDENS=1 rewrites them for
// review with git diff.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iostream>

#include "backend/glsl/writer.h"
#include "frontend/bytecode/input.h"
#include "frontend/bytecode/reader.h"
#include "frontend/bytecode/writer.h"
#include "frontend/frontend.h"
#include "frontend/ir/printer.h"
#include "frontend/parser_codes.h"
#include "frontend/semantics/numeric_model.h"
#include "tests/bytecode/test_corpus.h"
#include "tests/support/files.h"
#include "tests/support/golden.h"

namespace ps1x {
namespace {

namespace fs = std::filesystem;

std::optional<std::string> Glsl(const ir::Program& program) {
  glsl::Options options;
  Result<NumericModel> model = ResolveNumericModel("default", program.version.code());
  if (!model) return std::nullopt;
  options.model = *model;
  Diagnostics diags;
  std::optional<glsl::Output> out = glsl::Generate(program, options, diags);
  if (!out) return std::nullopt;
  return out->glsl;
}

TEST(RoundTripTest, EveryValidProgramOfTheCorpus) {
  int valid = 0, glsl = 0;
  for (const testing::CorpusShader& s : testing::CorpusShaders()) {
    SourceFile file(s.name, s.text);
    FrontendResult text = CompileText(file);
    if (!text.program) continue;
    ++valid;
    const std::vector<uint32_t> tokens = bytecode::Write(*text.program);
    bytecode::ReadResult read = bytecode::Read(s.name + ".pso", tokens);
    ASSERT_TRUE(read.program) << s.name << "\n" << read.diagnostics.Format(*read.listing);
    EXPECT_TRUE(*read.program == *text.program) << s.name;
    EXPECT_EQ(ir::Print(*read.program), ir::Print(*text.program)) << s.name;
    EXPECT_EQ(bytecode::Write(*read.program), tokens) << s.name;
    // The same warnings, except those about how the text spells a statement (W1027).
    size_t spelling = 0;
    for (const Diagnostic& d : text.diagnostics.list())
      spelling += d.severity == Severity::kWarning && d.code == parse_codes::kDefWithoutComma;
    EXPECT_EQ(read.diagnostics.warning_count(), text.diagnostics.warning_count() - spelling)
        << s.name;
    // The binary form reads the same.
    bytecode::ReadResult bytes = bytecode::ReadBytes(s.name + ".pso", bytecode::ToBytes(tokens));
    ASSERT_TRUE(bytes.program) << s.name;
    EXPECT_TRUE(*bytes.program == *text.program) << s.name;
    std::optional<std::string> from_text = Glsl(*text.program);
    std::optional<std::string> from_tokens = Glsl(*read.program);
    ASSERT_TRUE(from_text && from_tokens) << s.name;
    EXPECT_EQ(*from_tokens, *from_text) << s.name;
    ++glsl;
  }
  std::cout << "round-tripped " << valid << " valid programs through the token stream, " << glsl
            << " with identical GLSL\n";
  EXPECT_GT(valid, 200);
}

TEST(RoundTripTest, ProgramsThatOnlyParseRoundTripWithoutValidation) {
  // --skip-validation: well formed programs that break per-version rules still round-trip.
  FrontendOptions skip;
  skip.skip_validation = true;
  int count = 0;
  for (const auto& e : fs::directory_iterator(testing::TestdataRoot() / "errors")) {
    if (e.path().extension() != ".psh") continue;
    SourceFile file(e.path().filename().string(), test::ReadFile(e.path()));
    FrontendResult text = CompileText(file, skip);
    if (!text.program) continue;
    if (!bytecode::EncodingProblem(*text.program).empty()) {
      // tex/texld or texcoord/texcrd in the other version: the opcode number would read back
      // as the other instruction.
      bool shared = false;
      for (const ir::Instruction& ins : text.program->instructions)
        shared |= ins.op == ir::Opcode::kTex || ins.op == ir::Opcode::kTexld ||
                  ins.op == ir::Opcode::kTexcoord || ins.op == ir::Opcode::kTexcrd;
      EXPECT_TRUE(shared) << file.name();
      continue;
    }
    const std::vector<uint32_t> tokens = bytecode::Write(*text.program);
    bytecode::ReadResult read = bytecode::Read("x.pso", tokens, skip);
    if (!read.program) {
      // Only a register beyond every ps.1.x register file cannot be a token.
      bool beyond = false;
      for (const Diagnostic& d : read.diagnostics.list()) beyond |= d.code == 6010;
      EXPECT_TRUE(beyond) << file.name() << read.diagnostics.Format(*read.listing);
      continue;
    }
    EXPECT_TRUE(*read.program == *text.program) << file.name();
    EXPECT_EQ(bytecode::Write(*read.program), tokens) << file.name();
    // With validation the token input is rejected as the text is.
    bytecode::ReadResult validated = bytecode::Read("x.pso", tokens);
    FrontendResult text_validated = CompileText(file);
    EXPECT_EQ(validated.program.has_value(), text_validated.program.has_value()) << file.name();
    ++count;
  }
  EXPECT_GT(count, 50);
}

TEST(RoundTripTest, GoldenTokenListsOfTheParseCorpus) {
  int count = 0;
  for (const auto& e : fs::directory_iterator(testing::TestdataRoot() / "parse")) {
    if (e.path().extension() != ".psh") continue;
    SourceFile file(e.path().filename().string(), test::ReadFile(e.path()));
    FrontendOptions skip;
    skip.skip_validation = true;
    FrontendResult text = CompileText(file, skip);
    ASSERT_TRUE(text.program) << file.name();
    const std::string hex = bytecode::ToHex(bytecode::Write(*text.program));
    const fs::path golden = e.path().string().substr(0, e.path().string().size() - 4) + ".pso.hex";
    EXPECT_TRUE(test::MatchesGolden(golden, hex));
    // The golden list reads back to the text's program.
    bytecode::CompiledInput in =
        bytecode::CompileInput(golden.filename().string(), hex, bytecode::InputFormat::kAuto, skip);
    EXPECT_EQ(in.format, bytecode::InputFormat::kHex);
    ASSERT_TRUE(in.program) << in.Format();
    EXPECT_TRUE(*in.program == *text.program) << golden;
    ++count;
  }
  EXPECT_GE(count, 40);
}

}  // namespace
}  // namespace ps1x
