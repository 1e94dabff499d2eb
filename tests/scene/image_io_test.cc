#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "runtime/scene/image_io.h"
#include "runtime/scene/scene_loader.h"
#include "tests/support/status.h"

namespace ps1x::scene {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("ps1x_scene_test_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

TEST(ImageIoTest, PngAndTgaRoundTripExactly) {
  const uint8_t px[2 * 2 * 4] = {1, 2, 3, 4, 250, 251, 252, 253, 0, 128, 255, 0, 9, 8, 7, 6};
  for (const char* ext : {"png", "tga"}) {
    std::string path = TempPath(std::string("rt.") + ext);
    ASSERT_EQ(test::ErrorOf(WriteRgba8Image(path, 2, 2, px)), "");
    Result<Image> read = ReadImage(path);
    ASSERT_EQ(test::ErrorOf(read), "");
    const Image& img = *read;
    EXPECT_EQ(img.width, 2);
    EXPECT_EQ(img.height, 2);
    EXPECT_TRUE(img.is_8bit);
    ASSERT_EQ(img.rgba8.size(), 16u);
    for (int i = 0; i < 16; ++i) EXPECT_EQ(img.rgba8[i], px[i]) << ext << " " << i;
    EXPECT_EQ(img.rgba[4], 250 / 255.0f);
    std::remove(path.c_str());
  }
}

TEST(ImageIoTest, ExrReadsFloats) {
  // Written as 8-bit codes, read back as float: EXR stores half or float, and 0, 128/255
  // and 1 survive a half round trip within 1/2048.
  const uint8_t px[4] = {0, 128, 255, 255};
  std::string path = TempPath("f.exr");
  ASSERT_EQ(test::ErrorOf(WriteRgba8Image(path, 1, 1, px)), "");
  Result<Image> read = ReadImage(path);
  ASSERT_EQ(test::ErrorOf(read), "");
  const Image& img = *read;
  EXPECT_FALSE(img.is_8bit);
  EXPECT_NEAR(img.rgba[0], 0.0f, 1e-6);
  EXPECT_NEAR(img.rgba[1], 128 / 255.0f, 1.0 / 2048);
  EXPECT_NEAR(img.rgba[2], 1.0f, 1e-6);
  std::remove(path.c_str());
}

TEST(ImageIoTest, MissingFileIsAnError) {
  Result<Image> img = ReadImage("/nonexistent/x.png");
  ASSERT_FALSE(img);
  const std::string& error = img.error().message;
  EXPECT_NE(error.find("cannot read image '/nonexistent/x.png'"), std::string::npos) << error;
}

// A device is refused before any format reader probes it (reading /dev/zero never ends).
TEST(ImageIoTest, DeviceIsNotReadAsAnImage) {
  Result<Image> img = ReadImage("/dev/zero");
  ASSERT_FALSE(img);
  EXPECT_EQ(img.error().message,
            "cannot read image '/dev/zero': it is a device, not a regular file");
}

TEST(ImageIoTest, SceneSamplesAnImageFile) {
  // A 2 x 1 PNG (red, green) as stage 0; pixel x of a 2 x 1 target samples texel x.
  const uint8_t px[8] = {200, 0, 0, 255, 0, 100, 0, 255};
  std::string path = TempPath("tex.png");
  ASSERT_EQ(test::ErrorOf(WriteRgba8Image(path, 2, 1, px)), "");
  LoadOptions options;
  options.read_image = &ReadImage;
  LoadResult r = LoadSceneText("scene.json",
                               R"({"shader_source": "ps.1.1\ntex t0\nmov r0, t0\n",
    "size": [2, 1], "inputs": {"t0": {"top_left": [0, 0], "top_right": [1, 0],
                                      "bottom_left": [0, 1]}},
    "textures": {"0": {"type": "2d", "image": ")" +
                                   path + R"("}}})",
                               options);
  ASSERT_TRUE(r.scene) << r.messages;
  auto model = ResolveNumericModel("fixed8", 11);
  interp::Output out;
  ASSERT_EQ(test::ErrorOf(RenderReference(*r.scene, *model, &out)), "");
  EXPECT_EQ(out.rgba8[0], (std::array<uint8_t, 4>{200, 0, 0, 255}));
  EXPECT_EQ(out.rgba8[1], (std::array<uint8_t, 4>{0, 100, 0, 255}));
  std::remove(path.c_str());
}

TEST(ImageIoTest, SceneWithMissingImageIsAnError) {
  LoadOptions options;
  options.read_image = &ReadImage;
  LoadResult r = LoadSceneText("scene.json", R"({"shader_source": "ps.1.1\ntex t0\nmov r0, t0\n",
    "size": [1, 1], "inputs": {"t0": [0, 0]},
    "textures": {"0": {"type": "2d", "image": "/nonexistent/brick.png"}}})",
                               options);
  EXPECT_FALSE(r.scene);
  EXPECT_NE(r.messages.find("textures.0: cannot read image '/nonexistent/brick.png'"),
            std::string::npos)
      << r.messages;
}

TEST(ImageIoTest, WithoutAReaderImagesAreAnError) {
  LoadResult r = LoadSceneText("scene.json", R"({"shader_source": "ps.1.1\ntex t0\nmov r0, t0\n",
    "size": [1, 1], "inputs": {"t0": [0, 0]},
    "textures": {"0": {"type": "2d", "image": "brick.png"}}})");
  EXPECT_FALSE(r.scene);
  EXPECT_NE(r.messages.find("image textures are not available"), std::string::npos) << r.messages;
}

}  // namespace
}  // namespace ps1x::scene
