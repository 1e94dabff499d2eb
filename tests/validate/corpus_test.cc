// Every program of the valid corpora (testdata/parse/, written for the parser, and
// testdata/valid/, edge cases of the validator) must compile with no error (testdata/valid/ with no
// warning either).
#include <gtest/gtest.h>

#include "frontend/frontend.h"
#include "tests/support/files.h"
#include "tests/validate/test_files.h"

namespace ps1x {
namespace {

// The parser's corpus may use forms the D9 documentation warns about; ours may not.
void ExpectClean(const std::filesystem::path& path, bool allow_warnings) {
  SourceFile file(path.filename().string(), test::ReadFile(path));
  const FrontendResult result = CompileText(file);
  EXPECT_TRUE(result.program.has_value()) << result.diagnostics.Format(file);
  if (!allow_warnings) {
    EXPECT_EQ(result.diagnostics.warning_count(), 0u) << result.diagnostics.Format(file);
  }
}

TEST(ValidCorpus, ParseCorpusValidates) {
  for (const auto& path : testing::ShaderFiles("testdata/parse")) {
    SCOPED_TRACE(path.string());
    ExpectClean(path, true);
  }
}

TEST(ValidCorpus, ValidatorEdgeCasesValidate) {
  const auto files = testing::ShaderFiles("testdata/valid");
  EXPECT_GE(files.size(), 5u) << "testdata/valid should hold a program for each version";
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    ExpectClean(path, false);
  }
}

}  // namespace
}  // namespace ps1x
