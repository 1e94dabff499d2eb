// Golden files: generated text kept beside its input and compared on every run.
//
// PS1X_UPDATE_GOLDENS=1 in the environment rewrites the golden files from the current
// output instead of comparing (review the diff before committing it).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace ps1x::test {

/// Whether PS1X_UPDATE_GOLDENS=1 is set.
bool UpdateGoldens();

/// A line diff of `expected` against `actual`: the lines only in `expected` prefixed "-", the
/// lines only in `actual` prefixed "+", each with its line number, at most `max_lines` lines.
std::string LineDiff(const std::string& expected, const std::string& actual, size_t max_lines = 40);

/// Compares `actual` with the golden file (a missing file reads as empty) and prints a line
/// diff when they differ; with UpdateGoldens() it rewrites the file and succeeds.
::testing::AssertionResult MatchesGolden(const std::filesystem::path& golden,
                                         const std::string& actual);

}  // namespace ps1x::test
