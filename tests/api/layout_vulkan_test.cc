// RunVulkan follows the layout the reflection reports: a shader compiled with moved
// descriptors, a moved input base, push constants (with the bump data in the uniform block or
// in the push constants), flat colours or another output conversion draws the same pixels as
// RunReference. Skipped where no Vulkan device exists.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "ps1x/ps1x.h"

namespace {

// Phase 1 samples stage 0 and applies stage 1's bump matrix arithmetically (bem reads the
// matrix of the stage its destination names, r1 -> stage 1); phase 2 mixes in v0 and c2.
constexpr const char* kShader =
    "ps.1.4\n"
    "texld r0, t0\n"
    "bem r1.rg, c1, r0\n"
    "phase\n"
    "mul r3, v0, c2\n"
    "add r0.rg, r1, r3\n"
    "mov r0.ba, r3\n";

constexpr int kW = 8;
constexpr int kH = 4;

// t0 spans [0, 1] across the target, so the point-sampled 4x2 texture is read at u * 4 =
// (x + 0.5) / 2 and v * 2 = (y + 0.5) / 2: never on a texel edge. v0 is constant and on the
// 1/255 grid; every product of two such values is k * m / 65025, never a rounding tie of the
// 1/255 or 1/4096 grid (an odd denominator), so a rasterizer's last-bit differences in the
// inputs cannot move a pixel.
ps1x::DrawInputs Inputs() {
  ps1x::DrawInputs in;
  in.width = kW;
  in.height = kH;
  in.texcoords[0] = ps1x::Varying::Gradient({0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1});
  in.colors[0] = ps1x::Varying::Constant({51 / 255.0f, 153 / 255.0f, 102 / 255.0f, 204 / 255.0f});
  in.constants[1] = {0.25f, -0.5f, 0, 0};
  in.constants[2] = {0.5f, 0.75f, 1.0f, 0.5f};
  auto tex = std::make_shared<ps1x::TextureImage>();
  tex->width = 4;
  tex->height = 2;
  tex->codes = {255, 0,  0,   255, 17,  34,  51,  68,  200, 100, 50, 25,  0,   255, 0,   255,
                90,  45, 180, 10,  128, 128, 128, 128, 7,   250, 60, 120, 255, 255, 255, 0};
  in.stages[0].texture = tex;
  in.stages[1].bumpenv = {0.25f, -0.5f, 0.75f, 0.125f};
  return in;
}

class LayoutVulkan : public ::testing::Test {
 protected:
  void SetUp() override {
    created_ = ps1x::CreateDevice();
    if (created_.status == ps1x::RunStatus::kNoDevice)
      GTEST_SKIP() << "no Vulkan device: " << created_.error;
    ASSERT_NE(created_.device, nullptr) << created_.error;
  }

  // The number of pixels whose RGBA8 code differs between the reference (default layout) and
  // the Vulkan draw of the shader compiled with `layout`; -1 when the device lacks what the
  // layout needs (`skipped` says why).
  int DifferingPixels(const ps1x::ResourceLayout& layout, const std::string& precision,
                      std::string* skipped = nullptr) {
    ps1x::CompileOptions reference_options;
    reference_options.precision = precision;
    ps1x::CompileResult ref_shader = ps1x::Compile(kShader, "layout.psh", reference_options);
    EXPECT_TRUE(ref_shader.ok()) << ref_shader.diagnostics;
    ps1x::CompileOptions options = reference_options;
    options.layout = layout;
    ps1x::CompileResult shader = ps1x::Compile(kShader, "layout.psh", options);
    EXPECT_TRUE(shader.ok()) << shader.diagnostics;
    if (!ref_shader.ok() || !shader.ok()) return -2;
    ps1x::RunResult ref = ps1x::RunReference(*ref_shader.shader, Inputs());
    EXPECT_TRUE(ref.ok()) << ref.error;
    ps1x::RunResult gpu = ps1x::RunVulkan(*created_.device, *shader.shader, Inputs());
    if (gpu.status == ps1x::RunStatus::kDeviceError && skipped &&
        gpu.error.find("beyond the device's") != std::string::npos) {
      *skipped = gpu.error;
      return -1;
    }
    EXPECT_TRUE(gpu.ok()) << gpu.error;
    if (!ref.ok() || !gpu.ok()) return -2;
    int differing = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) differing += ref.frame.Rgba8At(x, y) != gpu.frame.Rgba8At(x, y);
    return differing;
  }

  ps1x::DeviceResult created_;
};

const char* const kProfiles[] = {"fixed8", "fixed12", "clamp"};

TEST_F(LayoutVulkan, MovedDescriptorsAndInputs) {
  ps1x::ResourceLayout layout;
  layout.textures[0] = {1, 2};
  layout.textures[1] = {0, 0};  // stage 1 is not sampled; its slot is unused
  layout.uniforms = {2, 7};
  layout.input_location_base = 3;
  for (const char* p : kProfiles) EXPECT_EQ(DifferingPixels(layout, p), 0) << p;
}

TEST_F(LayoutVulkan, PushConstantsWithTheBumpDataInTheUniformBlock) {
  ps1x::ResourceLayout layout;
  layout.push_constants = true;
  layout.uniforms = {1, 0};
  for (const char* p : kProfiles) EXPECT_EQ(DifferingPixels(layout, p), 0) << p;
}

TEST_F(LayoutVulkan, PushConstantsAtAnOffset) {
  // The 128 bytes Vulkan guarantees hold c0..c7 only at offset 0, so this range [16, 144)
  // needs a device with more; lavapipe has it, others may not.
  ps1x::ResourceLayout layout;
  layout.push_constants = true;
  layout.push_constant_offset = 16;
  layout.max_push_constant_size = 144;
  std::string skipped;
  for (const char* p : kProfiles) {
    int d = DifferingPixels(layout, p, &skipped);
    if (d == -1) GTEST_SKIP() << skipped;
    EXPECT_EQ(d, 0) << p;
  }
}

TEST_F(LayoutVulkan, BumpDataInPushConstants) {
  ps1x::ResourceLayout layout;
  layout.push_constants = true;
  layout.bump_in_push_constants = true;
  layout.max_push_constant_size = 320;
  std::string skipped;
  for (const char* p : kProfiles) {
    int d = DifferingPixels(layout, p, &skipped);
    if (d == -1) GTEST_SKIP() << skipped;
    EXPECT_EQ(d, 0) << p;
  }
}

TEST_F(LayoutVulkan, FlatConstantColours) {
  // A constant colour is the same flat or interpolated.
  ps1x::ResourceLayout layout;
  layout.flat_colors = true;
  for (const char* p : kProfiles) EXPECT_EQ(DifferingPixels(layout, p), 0) << p;
}

TEST_F(LayoutVulkan, OutputConversionLeftToTheTarget) {
  // fixed8 values are multiples of 1/255, which the UNORM8 target's conversion to nearest
  // returns as exactly the code the shader's own rounding gives; kNone's values outside
  // [0, 1] are clamped by the conversion as Saturate does.
  for (ps1x::OutputConversion c :
       {ps1x::OutputConversion::kSaturate, ps1x::OutputConversion::kNone}) {
    ps1x::ResourceLayout layout;
    layout.output = c;
    EXPECT_EQ(DifferingPixels(layout, "fixed8"), 0) << int(c);
  }
}

}  // namespace
