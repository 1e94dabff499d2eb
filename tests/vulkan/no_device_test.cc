// With no driver the context reports ErrorKind::kNoDevice (the CLI's exit code 4) instead of
// crashing. The loader reads VK_DRIVER_FILES when the instance is created.
#include <gtest/gtest.h>

#include <cstdlib>

#include "runtime/vulkan/context.h"

namespace ps1x::vulkan {
namespace {

TEST(NoDeviceTest, MissingDriverIsACleanError) {
  ASSERT_EQ(setenv("VK_DRIVER_FILES", "/nonexistent/ps1x_no_such_icd.json", 1), 0);
  ASSERT_EQ(setenv("VK_ICD_FILENAMES", "/nonexistent/ps1x_no_such_icd.json", 1), 0);
  auto ctx = Context::Create({});
  ASSERT_FALSE(ctx.ok());
  EXPECT_EQ(ctx.error().kind, ErrorKind::kNoDevice);
  EXPECT_FALSE(ctx.error().message.empty());
}

TEST(NoDeviceTest, DeviceIndexOutOfRangeIsNoDevice) {
  unsetenv("VK_DRIVER_FILES");
  unsetenv("VK_ICD_FILENAMES");
  ContextOptions options;
  options.device_index = 1000;
  auto ctx = Context::Create(options);
  ASSERT_FALSE(ctx.ok());
  EXPECT_EQ(ctx.error().kind, ErrorKind::kNoDevice);
}

}  // namespace
}  // namespace ps1x::vulkan
