#include "runtime/scene/image_io.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

namespace ps1x::scene {
namespace {

// Largest image accepted, so a corrupt header cannot request gigabytes.
constexpr int64_t kMaxPixels = int64_t(1) << 26;

std::string LastError() {
  std::string e = OIIO::geterror();
  while (!e.empty() && (e.back() == '\n' || e.back() == ' ')) e.pop_back();
  return e;
}

}  // namespace

bool ReadImage(const std::string& path, Image* image, std::string* error) {
  // Texels are data, not pictures: keep the stored (unassociated) alpha instead of letting
  // the PNG and TGA readers premultiply colour by alpha.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  // A device or pipe could be read forever while the format readers probe it.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    *error = "cannot read image '" + path +
             "': " + (std::filesystem::exists(path, ec) ? "not a regular file" : "no such file");
    return false;
  }
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) {
    std::string why = LastError();
    *error = "cannot read image '" + path + "'" + (why.empty() ? "" : ": " + why);
    return false;
  }
  const OIIO::ImageSpec& spec = in->spec();
  int w = spec.width, h = spec.height, n = spec.nchannels;
  if (w <= 0 || h <= 0 || n <= 0 || int64_t(w) * h > kMaxPixels) {
    *error = "image '" + path + "' has an unsupported size " + std::to_string(w) + "x" +
             std::to_string(h);
    return false;
  }
  bool is_8bit = spec.format == OIIO::TypeDesc::UINT8;
  for (const OIIO::TypeDesc& t : spec.channelformats)
    if (t != OIIO::TypeDesc::UINT8) is_8bit = false;

  size_t count = size_t(w) * size_t(h) * size_t(n);
  std::vector<float> raw(count);
  std::vector<uint8_t> raw8;
  bool ok;
  if (is_8bit) {
    raw8.resize(count);
    ok = in->read_image(0, 0, 0, n, OIIO::TypeDesc::UINT8, raw8.data());
  } else {
    ok = in->read_image(0, 0, 0, n, OIIO::TypeDesc::FLOAT, raw.data());
  }
  in->close();
  if (!ok) {
    std::string why = LastError();
    *error = "cannot decode image '" + path + "'" + (why.empty() ? "" : ": " + why);
    return false;
  }

  image->width = w;
  image->height = h;
  image->is_8bit = is_8bit;
  size_t pixels = size_t(w) * size_t(h);
  image->rgba.assign(pixels * 4, 0.0f);
  image->rgba8.assign(pixels * 4, 0);
  for (size_t p = 0; p < pixels; ++p) {
    // Value of channel c of pixel p in the file, as float and (when 8-bit) as a code.
    auto code = [&](int c) -> int { return raw8[p * n + c]; };
    auto value = [&](int c) -> float { return is_8bit ? float(code(c)) / 255.0f : raw[p * n + c]; };
    int map[4];  // source channel of R, G, B, A; -1 = alpha default 1
    if (n == 1)
      map[0] = map[1] = map[2] = 0, map[3] = -1;
    else if (n == 2)
      map[0] = map[1] = map[2] = 0, map[3] = 1;
    else if (n == 3)
      map[0] = 0, map[1] = 1, map[2] = 2, map[3] = -1;
    else
      map[0] = 0, map[1] = 1, map[2] = 2, map[3] = 3;
    for (int c = 0; c < 4; ++c) {
      float v = map[c] < 0 ? 1.0f : value(map[c]);
      image->rgba[p * 4 + c] = v;
      if (is_8bit) {
        image->rgba8[p * 4 + c] = map[c] < 0 ? 255 : uint8_t(code(map[c]));
      } else {
        float clamped = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
        image->rgba8[p * 4 + c] = uint8_t(std::lround(clamped * 255.0f));
      }
    }
  }
  return true;
}

bool WriteRgba8Image(const std::string& path, int width, int height, const uint8_t* rgba,
                     std::string* error) {
  if (width <= 0 || height <= 0) {
    *error = "cannot write an empty image to '" + path + "'";
    return false;
  }
  auto out = OIIO::ImageOutput::create(path);
  if (!out) {
    std::string why = LastError();
    *error = "cannot write image '" + path + "'" + (why.empty() ? "" : ": " + why) +
             " (the file extension selects the format, for example .png, .tga or .exr)";
    return false;
  }
  OIIO::ImageSpec spec(width, height, 4, OIIO::TypeDesc::UINT8);
  spec.alpha_channel = 3;
  spec.attribute("oiio:UnassociatedAlpha", 1);  // the codes are written as given
  if (!out->open(path, spec)) {
    std::string why = out->geterror();
    *error = "cannot create image '" + path + "'" + (why.empty() ? "" : ": " + why);
    return false;
  }
  bool ok = out->write_image(OIIO::TypeDesc::UINT8, rgba);
  std::string why = ok ? std::string() : out->geterror();
  ok = out->close() && ok;
  if (!ok) {
    *error = "cannot write image '" + path + "'" + (why.empty() ? "" : ": " + why);
    return false;
  }
  return true;
}

}  // namespace ps1x::scene
