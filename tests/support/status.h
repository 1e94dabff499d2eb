// Failed Status and Result values in test expectations.
#pragma once

#include <string>

#include "frontend/support/result.h"

namespace ps1x::test {

/// The error's message of a failed Status or Result<T>, "" for a success, so that
/// `EXPECT_EQ(test::ErrorOf(s), "")` prints what went wrong.
template <typename R>
std::string ErrorOf(const R& r) {
  return r.ok() ? std::string() : r.error().message;
}

}  // namespace ps1x::test
