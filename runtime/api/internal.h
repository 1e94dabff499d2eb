// The definitions behind the opaque types of <ps1x/ps1x.h> and the conversions between the
// public structs and the libraries' own types.
#pragma once

#include <exception>
#include <memory>
#include <mutex>
#include <new>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "backend/reflection.h"
#include "frontend/ir/program.h"
#include "frontend/semantics/numeric_model.h"
#include "frontend/source.h"
#include "frontend/support/result.h"
#include "ps1x/ps1x.h"
#include "runtime/interpreter/interpreter.h"

namespace ps1x::vulkan {
class Context;
struct DeviceListing;
}  // namespace ps1x::vulkan

namespace ps1x {

class Shader {
 public:
  std::shared_ptr<const SourceFile> source;
  ir::Program program;
  NumericModel model;
  backend::SamplerVariant variant;
  ResourceLayout layout;     ///< CompileOptions::layout (SaveCompiled)
  bool optimize = true;      ///< CompileOptions::optimize (SaveCompiled)
  backend::PostShader post;  ///< CompileOptions::alpha_func, fog
  std::array<std::optional<std::array<float, 4>>, 8> constants{};  ///< CompileOptions::constants
  /// CompileOptions::known_colors, known_texcoords, known_stages.
  std::array<std::optional<Float4>, kNumColors> known_colors{};
  std::array<std::optional<Float4>, kNumTexcoords> known_texcoords{};
  std::array<std::optional<KnownStage>, kNumStages> known_stages{};
  std::optional<backend::Reflection> reflection;  ///< when GLSL was generated
  std::vector<uint32_t> spirv;                    ///< when SPIR-V was generated
};

class Device {
 public:
  std::unique_ptr<vulkan::Context> context;
  std::mutex mutex;  ///< held while a call draws on the device (calls from threads serialize)
  ~Device();
};

namespace api {

/// The sampler state of a public filter, address modes and border colour.
inline tex::SamplerState ToSampler(Filter filter, const std::array<AddressMode, 3>& address,
                                   const Float4& border) {
  tex::SamplerState s;
  s.filter = filter == Filter::kLinear ? tex::Filter::kLinear : tex::Filter::kPoint;
  for (size_t a = 0; a < 3; ++a) s.address[a] = tex::AddressMode(address[a]);
  s.border = border;
  return s;
}

/// What stopped a guarded call: an allocation failure, or another exception (one thrown by an
/// include callback, or an internal error).
struct Failure {
  bool out_of_memory = false;
  std::string sentence;  ///< "out of memory while compiling 'water.psh'"
};

/// Every public entry point runs its body through Guard: an exception that leaves `body`
/// becomes `on_error(failure)`, and should that throw too (memory still exhausted),
/// `fallback()`, which must not allocate. `action()` says what the call was doing
/// ("compiling 'water.psh'"); it runs only when something was thrown.
template <typename Action, typename Body, typename OnError, typename Fallback>
auto Guard(Action&& action, Body&& body, OnError&& on_error, Fallback&& fallback) noexcept
    -> decltype(body()) {
  Failure failure;
  std::string what;
  try {
    return body();
  } catch (const std::bad_alloc&) {
    failure.out_of_memory = true;
  } catch (const std::exception& e) {
    try {
      what = e.what();
    } catch (...) {
      failure.out_of_memory = true;
    }
  } catch (...) {
  }
  // Built outside the handlers, once the exception and what the body allocated are gone.
  try {
    failure.sentence = std::string(failure.out_of_memory ? "out of memory while "
                                                         : "unexpected exception while ") +
                       action();
    if (!what.empty()) failure.sentence += ": " + what;
    return on_error(std::move(failure));
  } catch (...) {
    return fallback();
  }
}

NumericProfile ToPublic(const NumericModel& m);
NumericModel FromPublic(const NumericProfile& p);
/// The model of an explicit profile for a shader of `version_code`, or nullopt with a
/// sentence naming the offending field in `error`. A profile whose fields differ from those
/// of the profile its name gives is named "custom", so reflection describes what it does.
std::optional<NumericModel> CheckedModel(const NumericProfile& p, int version_code,
                                         std::string* error);
Reflection ToPublic(const backend::Reflection& r);
backend::Layout FromPublic(const ResourceLayout& l);

/// The status a call reports for a library error: kNoDevice, kInvalidInput for a request or
/// input the caller can correct, kDeviceError for everything else.
RunStatus RunStatusOf(ErrorKind kind);

/// Builds the interpreter's stage state of `inputs` for `shader`; on failure returns false
/// and sets `error`.
bool MakeStages(const Shader& shader, const DrawInputs& inputs, tex::StageArray* stages,
                std::string* error);

/// The public frame of an interpreter output (rgba8 flattened to 4 bytes a pixel).
Frame ToFrame(interp::Output&& out);

/// The public listing of a device.
DeviceListing ToPublic(const vulkan::DeviceListing& d);

/// "<name> (<driver>)" of a context's device.
std::string DeviceName(const vulkan::Context& context);

}  // namespace api
}  // namespace ps1x
