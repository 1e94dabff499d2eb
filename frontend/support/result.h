// Errors as values: ps1x::Error (a kind and a one-sentence message), ps1x::Result<T> (a T or an
// Error) and ps1x::Status (success or an Error). None of them throws. Reading the value of a
// failed Result, or the error of a successful one, is a bug and stops the program through
// PS1X_CHECK in every build type.
#pragma once

#include <string>
#include <utility>
#include <variant>

#include "frontend/support/check.h"

namespace ps1x {

/// What went wrong, coarsely enough for a caller to choose an exit code or a retry.
/// The first five enumerators keep the values the Vulkan runtime has always given them.
enum class ErrorKind {
  kNoDevice,        ///< no Vulkan loader, driver or usable device (CLI exit code 4)
  kUnsupported,     ///< the device lacks a format or feature the draw needs
  kInvalidRequest,  ///< the request is inconsistent (sizes, bindings, texel counts)
  kShaderCompile,   ///< an internal GLSL shader failed to compile (a bug)
  kVulkan,          ///< a Vulkan call failed at run time (out of memory, device lost)
  kInvalidInput,    ///< the user's input (a file, a scene, an option) is malformed
  kIo,              ///< a file or stream could not be opened, read or written
  kLimit,           ///< the input exceeds a documented limit (size, count, depth)
  kInternal,        ///< ps1x itself failed in a way that is not the input's fault
};

/// The lower-case name of a kind, e.g. "invalid input".
constexpr const char* ErrorKindName(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kNoDevice:
      return "no device";
    case ErrorKind::kUnsupported:
      return "unsupported";
    case ErrorKind::kInvalidRequest:
      return "invalid request";
    case ErrorKind::kShaderCompile:
      return "shader compile";
    case ErrorKind::kVulkan:
      return "vulkan";
    case ErrorKind::kInvalidInput:
      return "invalid input";
    case ErrorKind::kIo:
      return "i/o";
    case ErrorKind::kLimit:
      return "limit";
    case ErrorKind::kInternal:
      return "internal";
  }
  return "unknown";
}

struct Error {
  ErrorKind kind = ErrorKind::kInternal;
  std::string message;  ///< lower-case, one sentence, no final period
};

/// A value or an Error. Never throws.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : v_(std::move(error)) {}  // NOLINT
  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() & {
    PS1X_CHECK(ok(), "value() of a failed Result");
    return std::get<0>(v_);
  }
  const T& value() const& {
    PS1X_CHECK(ok(), "value() of a failed Result");
    return std::get<0>(v_);
  }
  T&& value() && {
    PS1X_CHECK(ok(), "value() of a failed Result");
    return std::get<0>(std::move(v_));
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  const Error& error() const {
    PS1X_CHECK(!ok(), "error() of a successful Result");
    return std::get<1>(v_);
  }

 private:
  std::variant<T, Error> v_;
};

/// Result<void>: success or an Error.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error e) : error_(std::move(e)), failed_(true) {}  // NOLINT: implicit by design
  bool ok() const { return !failed_; }
  explicit operator bool() const { return ok(); }
  const Error& error() const {
    PS1X_CHECK(failed_, "error() of a successful Status");
    return error_;
  }

 private:
  Error error_;
  bool failed_ = false;
};

}  // namespace ps1x
