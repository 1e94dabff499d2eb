// PS1X_CHECK / PS1X_UNREACHABLE report and abort in every build type, and Result<T> / Status
// hold a value or an Error, with misuse caught by the checks.
//
// NDEBUG is forced on so that these tests show the checks do not depend on assert().
#ifndef NDEBUG
#define NDEBUG
#endif

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "frontend/support/check.h"
#include "frontend/support/result.h"

namespace ps1x {
namespace {

TEST(CheckDeathTest, FailedCheckReportsFileLineMessageAndCondition) {
  const int two = 2;
  EXPECT_DEATH(PS1X_CHECK(two == 3, "two is not three"),
               "support_test\\.cc:[0-9]+: internal error: two is not three "
               "\\(check failed: two == 3\\)");
}

TEST(CheckDeathTest, UnreachableReportsFileLineAndMessage) {
  EXPECT_DEATH(PS1X_UNREACHABLE("an impossible register file"),
               "support_test\\.cc:[0-9]+: internal error: an impossible register file\n");
}

TEST(CheckTest, PassingCheckEvaluatesItsConditionOnceAndContinues) {
  int evaluated = 0;
  PS1X_CHECK(++evaluated == 1, "not reached");
  EXPECT_EQ(evaluated, 1);
}

TEST(CheckTest, UnreachableEndsAFunctionWithoutAReturn) {
  // PS1X_UNREACHABLE is [[noreturn]]: a non-void function may end with it (-Wreturn-type).
  auto f = [](int x) -> int {
    if (x >= 0) return x;
    PS1X_UNREACHABLE("negative");
  };
  EXPECT_EQ(f(4), 4);
}

Result<int> Half(int x) {
  if (x % 2 != 0) return Error{ErrorKind::kInvalidInput, std::to_string(x) + " is odd"};
  return x / 2;
}

TEST(ResultTest, HoldsAValue) {
  Result<int> r = Half(8);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(bool(r));
  EXPECT_EQ(r.value(), 4);
  EXPECT_EQ(*r, 4);
}

TEST(ResultTest, HoldsAnError) {
  Result<int> r = Half(7);
  ASSERT_FALSE(r.ok());
  EXPECT_FALSE(bool(r));
  EXPECT_EQ(r.error().kind, ErrorKind::kInvalidInput);
  EXPECT_EQ(r.error().message, "7 is odd");
}

TEST(ResultTest, MovesAMoveOnlyValueOut) {
  Result<std::unique_ptr<int>> r = std::make_unique<int>(5);
  std::unique_ptr<int> p = std::move(r).value();
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(*p, 5);
}

TEST(ResultTest, ArrowReachesMembers) {
  Result<std::vector<int>> r = std::vector<int>{1, 2, 3};
  EXPECT_EQ(r->size(), 3u);
}

TEST(ResultDeathTest, ValueOfAFailedResultAborts) {
  Result<int> r = Half(3);
  EXPECT_DEATH((void)r.value(), "internal error: value\\(\\) of a failed Result");
}

TEST(ResultDeathTest, ErrorOfASuccessfulResultAborts) {
  Result<int> r = Half(2);
  EXPECT_DEATH((void)r.error(), "internal error: error\\(\\) of a successful Result");
}

Status Even(int x) {
  if (x % 2 != 0) return Error{ErrorKind::kLimit, "odd"};
  return {};
}

TEST(StatusTest, SuccessAndFailure) {
  EXPECT_TRUE(Even(2).ok());
  Status s = Even(1);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::kLimit);
  EXPECT_EQ(s.error().message, "odd");
}

TEST(StatusDeathTest, ErrorOfASuccessfulStatusAborts) {
  Status s = Even(4);
  EXPECT_DEATH((void)s.error(), "internal error: error\\(\\) of a successful Status");
}

TEST(ErrorKindTest, VulkanKindsKeepTheirValues) {
  // Callers and tests compare these as integers; the shared enum must not renumber them.
  EXPECT_EQ(int(ErrorKind::kNoDevice), 0);
  EXPECT_EQ(int(ErrorKind::kUnsupported), 1);
  EXPECT_EQ(int(ErrorKind::kInvalidRequest), 2);
  EXPECT_EQ(int(ErrorKind::kShaderCompile), 3);
  EXPECT_EQ(int(ErrorKind::kVulkan), 4);
}

TEST(ErrorKindTest, Names) {
  EXPECT_STREQ(ErrorKindName(ErrorKind::kInvalidInput), "invalid input");
  EXPECT_STREQ(ErrorKindName(ErrorKind::kIo), "i/o");
  EXPECT_STREQ(ErrorKindName(ErrorKind::kNoDevice), "no device");
}

}  // namespace
}  // namespace ps1x
