// Image files through OpenImageIO. This is the only translation unit of ps1x that includes
// OpenImageIO's headers (they are slow to compile and the library is slow to load), so only
// programs that read or write image files link the `ps1x_image` target.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/scene/image.h"

namespace ps1x::scene {

/// The largest image ReadImage decodes by default: 2048 x 2048 pixels (a scene texture may
/// declare up to 4096 per edge; such an image needs --max-image-pixels and about 1.2 GB). The
/// declared size is checked before any pixel is decoded.
inline constexpr int64_t kDefaultMaxImagePixels = int64_t(2048) * 2048;

/// Reads any format OpenImageIO knows (PNG, TGA, BMP, EXR, ...). Missing channels are filled
/// as a grey image is displayed: one channel is replicated to RGB with alpha 1, two channels
/// are grey and alpha, three channels get alpha 1. Only regular files are read; an image whose
/// header declares more than kDefaultMaxImagePixels pixels is refused before decoding. The
/// decoder's own messages (libpng's warnings) are not printed. On failure an error with a
/// one-sentence message (ErrorKind::kLimit when the image exceeds the budget).
Result<Image> ReadImage(const std::string& path);
/// The same with the pixel budget `max_pixels`.
Result<Image> ReadImageWithin(const std::string& path, int64_t max_pixels);

/// Writes `width` x `height` RGBA8 pixels (row 0 first) to `path`; the format follows the
/// file extension (.png, .tga, .bmp, .exr, ...). Formats without alpha drop it. The file is
/// written completely or not at all (io::WriteFileAtomic); the error names the file and the
/// system's reason.
Status WriteRgba8Image(const std::string& path, int width, int height, const uint8_t* rgba);
/// The same for 1 (grey), 3 (RGB) or 4 (RGBA) channels of 8 bits per pixel.
Status WriteImage8(const std::string& path, int width, int height, int channels,
                   const uint8_t* pixels);

/// Splits RGBA8 pixels into opaque RGB and the alpha channel as a grey image.
void SplitAlpha(const uint8_t* rgba, size_t pixels, std::vector<uint8_t>* rgb,
                std::vector<uint8_t>* alpha);
/// `out.png` -> `out.alpha.png`: where the alpha image of `path` is written.
std::string AlphaImagePath(const std::string& path);

}  // namespace ps1x::scene
