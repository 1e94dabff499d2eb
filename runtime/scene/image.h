// A decoded image file (see image_io.h, the only code that reads files through OpenImageIO).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "frontend/support/result.h"

namespace ps1x::scene {

/// An image as four channels per pixel, row 0 (the top row) first.
struct Image {
  int width = 0;
  int height = 0;
  /// True when every channel of the file is 8-bit unsigned: then `rgba8` holds the file's codes
  /// exactly and `rgba` holds code / 255.
  bool is_8bit = false;
  std::vector<uint8_t> rgba8;  ///< width * height * 4 codes (rounded from `rgba` otherwise)
  std::vector<float> rgba;     ///< width * height * 4 values as stored in the file
};

/// Reads an image file; ReadImage (image_io.h, library ps1x_image) is the implementation.
using ImageReader = std::function<Result<Image>(const std::string& path)>;

}  // namespace ps1x::scene
