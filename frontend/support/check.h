// Internal invariants: PS1X_CHECK(cond, message) and PS1X_UNREACHABLE(message).
//
// A failed check is a bug in ps1x, never a property of the input: bad input is reported through
// diagnostics or an Error. Unlike assert(), both macros stay in every build type (Release,
// RelWithDebInfo, Debug): they print "<file>:<line>: internal error: <message>" to stderr, with
// the failed condition for PS1X_CHECK, and abort.
#pragma once

#include <cstdio>
#include <cstdlib>

namespace ps1x::support {

/// Prints the report of a failed invariant to stderr and aborts. `condition` may be null.
[[noreturn]] inline void CheckFailed(const char* file, int line, const char* condition,
                                     const char* message) {
  if (condition != nullptr)
    std::fprintf(stderr, "%s:%d: internal error: %s (check failed: %s)\n", file, line, message,
                 condition);
  else
    std::fprintf(stderr, "%s:%d: internal error: %s\n", file, line, message);
  std::fflush(stderr);
  std::abort();
}

}  // namespace ps1x::support

/// Aborts with a report when `cond` is false. `message` is a string literal or a const char*.
#define PS1X_CHECK(cond, message)                                                    \
  do {                                                                               \
    if (!(cond)) ::ps1x::support::CheckFailed(__FILE__, __LINE__, #cond, (message)); \
  } while (false)

/// Marks code that no valid state reaches; aborts with a report when reached.
#define PS1X_UNREACHABLE(message) \
  ::ps1x::support::CheckFailed(__FILE__, __LINE__, nullptr, (message))
