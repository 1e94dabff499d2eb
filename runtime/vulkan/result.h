// Errors of the Vulkan runtime are values: an Error (kind + one-sentence message) or a T.
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace ps1x::vulkan {

enum class ErrorKind {
  kNoDevice,        ///< no Vulkan loader, driver or usable device (CLI exit code 4)
  kUnsupported,     ///< the device lacks a format or feature the draw needs
  kInvalidRequest,  ///< the draw request is inconsistent (sizes, bindings, texel counts)
  kShaderCompile,   ///< an internal GLSL shader failed to compile (a bug)
  kVulkan,          ///< a Vulkan call failed at run time (out of memory, device lost)
};

struct Error {
  ErrorKind kind = ErrorKind::kVulkan;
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
  T& value() {
    assert(ok());
    return std::get<0>(v_);
  }
  const T& value() const {
    assert(ok());
    return std::get<0>(v_);
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() { return value(); }
  const Error& error() const {
    assert(!ok());
    return std::get<1>(v_);
  }

 private:
  std::variant<T, Error> v_;
};

/// Result<void>: success or an Error.
struct Status {
  Status() = default;
  Status(Error e) : error_(std::move(e)), failed_(true) {}  // NOLINT
  bool ok() const { return !failed_; }
  explicit operator bool() const { return ok(); }
  const Error& error() const { return error_; }

 private:
  Error error_;
  bool failed_ = false;
};

}  // namespace ps1x::vulkan
