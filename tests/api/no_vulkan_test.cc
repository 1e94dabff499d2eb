// Compile() creates no Vulkan object: this binary defines vkCreateInstance itself, so every
// instance the process tries to create (through the loader's exported symbol, which the
// executable's definition interposes) is counted and refused. Compiling, reflecting and
// producing SPIR-V must not call it; CreateDevice must (which shows the interposition works)
// and must then report kNoDevice. VK_DRIVER_FILES also points at a file that does not exist.
// The definition has default visibility: a shared build compiles with hidden visibility, and a
// hidden definition would not be exported to take the place of the loader's for libps1x.so.
#include <gtest/gtest.h>
#include <vulkan/vulkan_core.h>

#include <atomic>
#include <cstdlib>

#include "ps1x/ps1x.h"

namespace {
std::atomic<int> g_create_instance_calls{0};
}  // namespace

extern "C" __attribute__((visibility("default"))) VKAPI_ATTR VkResult VKAPI_CALL
vkCreateInstance(const VkInstanceCreateInfo*, const VkAllocationCallbacks*, VkInstance*) {
  ++g_create_instance_calls;
  return VK_ERROR_INITIALIZATION_FAILED;
}

namespace {

TEST(ApiNoVulkan, CompileNeedsNoDevice) {
  setenv("VK_DRIVER_FILES", "/nonexistent/ps1x_icd.json", 1);
  setenv("VK_ICD_FILENAMES", "/nonexistent/ps1x_icd.json", 1);
  ps1x::CompileResult r = ps1x::Compile("ps.1.4\ntexld r0, t0\nmul r0, r0, c2\n", "shader.psh");
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  ASSERT_FALSE(r.spirv.empty());
  EXPECT_EQ(r.spirv[0], 0x07230203u);
  EXPECT_TRUE(r.reflection.ReadsConstant(2));
  ps1x::RunResult run = ps1x::RunReference(*r.shader, {});
  EXPECT_TRUE(run.ok()) << run.error;
  EXPECT_EQ(g_create_instance_calls.load(), 0);

  ps1x::DeviceResult d = ps1x::CreateDevice();
  EXPECT_EQ(d.device, nullptr);
  EXPECT_EQ(d.status, ps1x::RunStatus::kNoDevice) << d.error;
  EXPECT_FALSE(d.error.empty());
  EXPECT_GE(g_create_instance_calls.load(), 1);
}

}  // namespace
