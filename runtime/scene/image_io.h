// Image files through OpenImageIO. This is the only translation unit of ps1x that includes
// OpenImageIO's headers (they are slow to compile and the library is slow to load), so only
// programs that read or write image files link the `ps1x_image` target.
#pragma once

#include <cstdint>
#include <string>

#include "runtime/scene/image.h"

namespace ps1x::scene {

/// Reads any format OpenImageIO knows (PNG, TGA, BMP, EXR, ...). Missing channels are filled
/// as a grey image is displayed: one channel is replicated to RGB with alpha 1, two channels
/// are grey and alpha, three channels get alpha 1. On failure returns false and sets `error`
/// to a one-sentence message.
bool ReadImage(const std::string& path, Image* image, std::string* error);

/// Writes `width` x `height` RGBA8 pixels (row 0 first) to `path`; the format follows the
/// file extension (.png, .tga, .bmp, .exr, ...). Formats without alpha drop it.
bool WriteRgba8Image(const std::string& path, int width, int height, const uint8_t* rgba,
                     std::string* error);

}  // namespace ps1x::scene
