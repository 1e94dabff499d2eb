// Shared fixture of the Vulkan tests: one Context per test binary, with the Khronos
// validation layer whenever it is installed. A test is skipped only when no Vulkan device
// exists, and fails when the validation layer reported any error during it.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runtime/vulkan/context.h"
#include "runtime/vulkan/draw.h"

namespace ps1x::vulkan::testing {

class VulkanTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite();
  static void TearDownTestSuite();
  void SetUp() override;
  void TearDown() override;

  Context& ctx() { return *context_; }
  /// Compiles a hand-written GLSL fragment shader (fails the test on error).
  static std::vector<uint32_t> Fragment(const std::string& glsl);
  /// Runs a draw and fails the test on error.
  DrawResult MustDraw(const DrawRequest& request);

  static std::unique_ptr<Context> context_;
  static std::string skip_reason_;
  uint32_t errors_before_ = 0;
};

/// Distance in units in the last place of float32 at magnitude `scale` (2^-23 * scale, with
/// scale at least the smallest normal).
double UlpsAt(double scale);

}  // namespace ps1x::vulkan::testing
