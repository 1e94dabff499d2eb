// Shared pieces of the GPU benchmarks: ps.1.x text to validated SPIR-V through the whole ps1x
// pipeline, one shared headless Vulkan context, timed draws, and the statistics and machine
// description printed with every table.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "backend/reflection.h"
#include "frontend/ir/program.h"
#include "frontend/semantics/numeric_model.h"
#include "runtime/vulkan/context.h"
#include "runtime/vulkan/draw.h"

namespace ps1x::bench {

/// A ps.1.x shader translated for one precision profile and sampler variant.
struct TranslatedShader {
  ir::Program program;
  NumericModel model;
  std::string glsl;
  backend::Reflection reflection;
  std::vector<uint32_t> spirv;
};

/// Parses and validates `text`, resolves `precision` for its version, writes the GLSL (with
/// the value analysis unless `optimize` is off) and compiles it to validated SPIR-V. On
/// failure returns nullopt and sets `error` to the formatted diagnostics.
std::optional<TranslatedShader> Translate(std::string_view name, std::string_view text,
                                          std::string_view precision,
                                          const backend::SamplerVariant& variant,
                                          std::string* error, bool optimize = true);

/// Parses and validates `text` only (for the reference interpreter).
std::optional<ir::Program> Parse(std::string_view name, std::string_view text, std::string* error);

/// The process's Vulkan context, created on first use; null (with `error` set) when there is
/// no usable device.
vulkan::Context* SharedContext(std::string* error);

/// Frame times of one request: one warm-up draw (the pipeline is compiled by the driver at
/// the first draw), then `repeat` timed draws. Appends each timed draw to `samples_ms`.
bool TimeDraw(vulkan::DrawRequest request, uint32_t repeat, std::vector<double>* samples_ms,
              std::string* source, std::string* error);

/// Median of `v` (mean of the two middle values for an even count); 0 for an empty vector.
double Median(std::vector<double> v);

/// "llvmpipe (LLVM 15.0.6, 256 bits) (Mesa 22.3.6), driver llvmpipe"-style device text.
std::string DeviceDescription(const vulkan::Context& context);

/// CPU model and logical core count of this machine, and the 1-minute load average.
std::string HostDescription();

/// The current UTC time as "2024-05-01 12:00 UTC".
std::string UtcNow();

}  // namespace ps1x::bench
