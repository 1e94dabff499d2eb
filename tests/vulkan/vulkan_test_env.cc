#include "tests/vulkan/vulkan_test_env.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <filesystem>

#include "backend/spirv/compiler.h"

namespace ps1x::vulkan::testing {

std::unique_ptr<Context> VulkanTest::context_;
std::string VulkanTest::skip_reason_;

namespace {

bool ValidationLayerInstalled() {
  uint32_t n = 0;
  vkEnumerateInstanceLayerProperties(&n, nullptr);
  std::vector<VkLayerProperties> layers(n);
  vkEnumerateInstanceLayerProperties(&n, layers.data());
  for (const auto& l : layers)
    if (std::string(l.layerName) == "VK_LAYER_KHRONOS_validation") return true;
  return false;
}

}  // namespace

void VulkanTest::SetUpTestSuite() {
  if (context_) return;
  ContextOptions options;
  options.validation = true;
  auto created = Context::Create(options);
  if (!created) {
    // Only a missing device skips; any other failure is a defect and fails every test.
    skip_reason_ = (created.error().kind == ErrorKind::kNoDevice ? "skip: " : "fail: ") +
                   created.error().message;
    return;
  }
  context_ = std::move(created.value());
}

void VulkanTest::TearDownTestSuite() {}

void VulkanTest::SetUp() {
  if (!context_) {
    if (skip_reason_.rfind("skip: ", 0) == 0) GTEST_SKIP() << skip_reason_;
    FAIL() << skip_reason_;
  }
  ASSERT_EQ(context_->validation_enabled(), ValidationLayerInstalled())
      << "the validation layer is installed but could not be enabled";
  errors_before_ = context_->validation_errors();
}

void VulkanTest::TearDown() {
  if (!context_) return;
  const uint32_t errors = context_->validation_errors() - errors_before_;
  if (errors > 0) {
    std::string all;
    for (const std::string& m : context_->validation_messages()) all += m + "\n";
    ADD_FAILURE() << errors << " validation error(s):\n" << all;
  }
}

std::vector<uint32_t> VulkanTest::Fragment(const std::string& glsl) {
  auto words = spirv::Compile(glsl, {.validate = false});
  EXPECT_TRUE(words.ok()) << (words.ok() ? "" : words.error().message);
  return words.ok() ? words.value() : std::vector<uint32_t>{};
}

DrawResult VulkanTest::MustDraw(const DrawRequest& request) {
  auto r = Draw(*context_, request);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? std::move(r.value()) : DrawResult{};
}

double UlpsAt(double scale) {
  return std::max(std::abs(scale), double(FLT_MIN)) * 0x1p-23;
}

}  // namespace ps1x::vulkan::testing
