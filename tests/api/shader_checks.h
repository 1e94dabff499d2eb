// Checks the API tests share: a compiled shader saved and loaded back, and draws of it on the
// reference and on a Vulkan device.
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "ps1x/ps1x.h"

namespace ps1x::test {

/// `compiled` saved and loaded back, expected to give the same GLSL and SPIR-V.
inline CompileResult SavedAndLoaded(const CompileResult& compiled) {
  CompileResult back = LoadCompiled(SaveCompiled(compiled), "saved.bin");
  EXPECT_TRUE(back.ok()) << back.diagnostics;
  EXPECT_EQ(back.glsl, compiled.glsl);
  EXPECT_EQ(back.spirv, compiled.spirv);
  return back;
}

/// How many pixels of the draw differ in their RGBA8 value between RunReference and RunVulkan
/// (-1, with a test failure, when either run fails).
inline int PixelsThatDiffer(Device& device, const Shader& shader, const DrawInputs& in) {
  const RunResult ref = RunReference(shader, in);
  const RunResult gpu = RunVulkan(device, shader, in);
  EXPECT_TRUE(ref.ok()) << ref.error;
  EXPECT_TRUE(gpu.ok()) << gpu.error;
  if (!ref.ok() || !gpu.ok()) return -1;
  int differ = 0;
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) differ += ref.frame.Rgba8At(x, y) != gpu.frame.Rgba8At(x, y);
  return differ;
}

/// Compiles `shader` with `options` under each of `precisions` and expects the draw `in` to
/// give the same pixels on both backends. False when there is no Vulkan device (skip then).
inline bool ExpectTheDeviceAgrees(const char* shader, CompileOptions options, const DrawInputs& in,
                                  std::initializer_list<const char*> precisions) {
  DeviceResult created = CreateDevice();
  if (!created.device) return false;
  for (const char* precision : precisions) {
    options.precision = precision;
    const CompileResult compiled = Compile(shader, "device.psh", options);
    EXPECT_TRUE(compiled.ok()) << compiled.diagnostics;
    if (compiled.ok()) {
      EXPECT_EQ(PixelsThatDiffer(*created.device, *compiled.shader, in), 0) << precision;
    }
  }
  return true;
}

}  // namespace ps1x::test
