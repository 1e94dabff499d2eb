// The interpreter's textures of a scene: texels, solid colours, image files and the
// procedural generators (normalization cube, checker, pow table).
#include <cmath>
#include <string>
#include <vector>

#include "runtime/scene/scene_loader.h"

namespace ps1x::scene {

tex::Texture GenerateNormalizeCube(int size, TexelFormat format) {
  const bool signed_format = format == TexelFormat::kQ8w8v8u8;
  const int n = size;
  std::vector<double> codes;
  codes.reserve(size_t(n) * n * 6 * 4);
  for (int face = 0; face < 6; ++face) {
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        // Vulkan cube addressing (spec "Cube Map Face Selection"): for face +X the texel at
        // (s, t) lies in direction (1, -tc, -sc) with sc = 2s - 1, tc = 2t - 1, and so on.
        double sc = 2.0 * (x + 0.5) / n - 1.0, tc = 2.0 * (y + 0.5) / n - 1.0;
        double d[3];
        switch (face) {
          case 0:
            d[0] = 1, d[1] = -tc, d[2] = -sc;
            break;  // +X
          case 1:
            d[0] = -1, d[1] = -tc, d[2] = sc;
            break;  // -X
          case 2:
            d[0] = sc, d[1] = 1, d[2] = tc;
            break;  // +Y
          case 3:
            d[0] = sc, d[1] = -1, d[2] = -tc;
            break;  // -Y
          case 4:
            d[0] = sc, d[1] = -tc, d[2] = 1;
            break;  // +Z
          default:
            d[0] = -sc, d[1] = -tc, d[2] = -1;
            break;  // -Z
        }
        double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        for (int c = 0; c < 3; ++c) {
          double v = d[c] / len;
          codes.push_back(signed_format ? std::round(v * 127.0)
                                        : std::round((v * 0.5 + 0.5) * 255.0));
        }
        codes.push_back(signed_format ? 127 : 255);
      }
    }
  }
  return *tex::MakeTexture(TextureType::kCube, n, n, 1,
                           signed_format ? TexelFormat::kQ8w8v8u8 : TexelFormat::kRgba8,
                           std::move(codes));
}

tex::Texture GenerateChecker(const Texture& t) {
  std::vector<double> codes;
  codes.reserve(t.TexelCount() * 4);
  for (int y = 0; y < t.size[1]; ++y)
    for (int x = 0; x < t.size[0]; ++x) {
      int which = (x / t.cell[0] + y / t.cell[1]) % 2;
      for (int c = 0; c < 4; ++c) codes.push_back(t.colors[which][c]);
    }
  return *tex::MakeTexture(TextureType::k2d, t.size[0], t.size[1], 1, TexelFormat::kRgba8,
                           std::move(codes));
}

tex::Texture GeneratePow(const Texture& t) {
  const int n = t.size[0];
  std::vector<double> codes;
  for (int i = 0; i < n; ++i) {
    double y = std::pow((i + 0.5) / n, t.exponent);
    if (t.bits == 16) {
      codes.push_back(std::round(y * 65535.0));
    } else {
      double k = std::round(y * 255.0);
      codes.insert(codes.end(), {k, k, k, 255.0});
    }
  }
  return *tex::MakeTexture(t.type == TextureType::k2d ? TextureType::k2d : TextureType::k1d, n, 1,
                           1, t.bits == 16 ? TexelFormat::kL16 : TexelFormat::kRgba8,
                           std::move(codes));
}

Result<tex::Texture> BuildTexture(const Texture& t, const ImageReader& read_image) {
  std::optional<tex::Texture> out;
  switch (t.source) {
    case TextureSource::kNone:
      return Error{ErrorKind::kInvalidInput, "stage " + std::to_string(t.stage) + " has no texels"};
    case TextureSource::kTexels:
      out = tex::MakeTexture(t.type, t.size[0], t.size[1], t.size[2], t.format, t.codes);
      break;
    case TextureSource::kSolid: {
      size_t n = t.type == TextureType::kCube ? 6 : 1;
      out = tex::MakeFloatTexture(t.type, 1, 1, 1, std::vector<tex::Float4>(n, t.solid));
      break;
    }
    case TextureSource::kImage: {
      if (!read_image) {
        return Error{ErrorKind::kUnsupported,
                     "image textures are not available in this program (no image reader)"};
      }
      Result<Image> read = read_image(t.image);
      if (!read) return read.error();
      const Image& image = *read;
      if (t.type == TextureType::k1d && image.height != 1) {
        return Error{ErrorKind::kInvalidInput, "image '" + t.image +
                                                   "' of a 1d texture must be one row high, not " +
                                                   std::to_string(image.height)};
      }
      if (image.is_8bit) {
        std::vector<double> codes(image.rgba8.begin(), image.rgba8.end());
        out = tex::MakeTexture(t.type, image.width, image.height, 1, TexelFormat::kRgba8,
                               std::move(codes));
      } else {
        std::vector<tex::Float4> texels(size_t(image.width) * image.height);
        for (size_t i = 0; i < texels.size(); ++i)
          for (int c = 0; c < 4; ++c) texels[i][c] = image.rgba[i * 4 + c];
        out = tex::MakeFloatTexture(t.type, image.width, image.height, 1, std::move(texels));
      }
      break;
    }
    case TextureSource::kGenerate:
      switch (t.generator) {
        case Generator::kNormalize:
          out = GenerateNormalizeCube(t.size[0], t.format);
          break;
        case Generator::kChecker:
          out = GenerateChecker(t);
          break;
        case Generator::kPow:
          out = GeneratePow(t);
          break;
      }
      break;
  }
  if (!out) {
    return Error{ErrorKind::kInvalidInput,
                 "the texture of stage " + std::to_string(t.stage) + " has an invalid shape"};
  }
  return std::move(*out);
}

}  // namespace ps1x::scene
