// The definitions behind the opaque types of <ps1x/ps1x.h> and the conversions between the
// public structs and the libraries' own types.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "backend/reflection.h"
#include "frontend/ir/program.h"
#include "frontend/semantics/numeric_model.h"
#include "frontend/source.h"
#include "frontend/support/result.h"
#include "ps1x/ps1x.h"
#include "runtime/interpreter/interpreter.h"

namespace ps1x::vulkan {
class Context;
}  // namespace ps1x::vulkan

namespace ps1x {

class Shader {
 public:
  std::shared_ptr<const SourceFile> source;
  ir::Program program;
  NumericModel model;
  backend::SamplerVariant variant;
  std::optional<backend::Reflection> reflection;  ///< when GLSL was generated
  std::vector<uint32_t> spirv;                    ///< when SPIR-V was generated
};

class Device {
 public:
  std::unique_ptr<vulkan::Context> context;
  ~Device();
};

namespace api {

NumericProfile ToPublic(const NumericModel& m);
NumericModel FromPublic(const NumericProfile& p);
Reflection ToPublic(const backend::Reflection& r);

/// The status a call reports for a library error: kNoDevice, kInvalidInput for a request or
/// input the caller can correct, kDeviceError for everything else.
RunStatus RunStatusOf(ErrorKind kind);

/// Builds the interpreter's stage state of `inputs` for `shader`; on failure returns false
/// and sets `error`.
bool MakeStages(const Shader& shader, const DrawInputs& inputs, tex::StageArray* stages,
                std::string* error);

/// The public frame of an interpreter output (rgba8 flattened to 4 bytes a pixel).
Frame ToFrame(interp::Output&& out);

/// "<name> (<driver>)" of a context's device.
std::string DeviceName(const vulkan::Context& context);

}  // namespace api
}  // namespace ps1x
