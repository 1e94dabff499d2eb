#include "runtime/scene/image_io.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>

#include "runtime/io/file_io.h"

namespace ps1x::scene {
namespace {

// Silences standard error (file descriptor 2) while a decoder runs: libpng prints its warnings
// there itself. Decoding is serialized so the descriptor is restored before another thread
// looks at it.
class QuietStderr {
 public:
  QuietStderr() : lock_(Mutex()) {
    std::fflush(stderr);
    saved_ = ::dup(2);
    int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved_ >= 0 && null >= 0) ::dup2(null, 2);
    if (null >= 0) ::close(null);
  }
  ~QuietStderr() {
    if (saved_ >= 0) {
      ::dup2(saved_, 2);
      ::close(saved_);
    }
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  static std::mutex& Mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  int saved_ = -1;
};

// OpenImageIO's messages may span lines ("PNG read error: ...\nPNG library error"); a
// diagnostic is one line, so they are joined with "; ".
std::string OneLine(std::string e) {
  while (!e.empty() && (e.back() == '\n' || e.back() == ' ')) e.pop_back();
  for (size_t at; (at = e.find('\n')) != std::string::npos;) e.replace(at, 1, "; ");
  return e;
}

std::string LastError() {
  return OneLine(OIIO::geterror());
}

}  // namespace

Result<Image> ReadImage(const std::string& path) {
  return ReadImageWithin(path, kDefaultMaxImagePixels);
}

Result<Image> ReadImageWithin(const std::string& path, int64_t max_pixels) {
  // Texels are data, not pictures: keep the stored (unassociated) alpha instead of letting
  // the PNG and TGA readers premultiply colour by alpha.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  // A device or pipe could be read forever while the format readers probe it.
  const std::string shown = io::ShowPath(path);
  {
    if (path.find('\0') != std::string::npos) {
      return Error{ErrorKind::kIo,
                   "cannot read image '" + shown + "': the path contains a NUL byte"};
    }
    struct stat st;
    if (::stat(path.c_str(), &st) != 0) {
      int err = errno;
      return Error{
          ErrorKind::kIo,
          "cannot read image '" + shown + "': " +
              (err == ELOOP ? "a loop of symbolic links (too many levels of symbolic links)"
                            : std::strerror(err))};
    }
    if (!S_ISREG(st.st_mode)) {
      const char* why = S_ISDIR(st.st_mode)    ? "it is a directory"
                        : S_ISFIFO(st.st_mode) ? "it is a FIFO (named pipe), not a regular file"
                        : S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)
                            ? "it is a device, not a regular file"
                            : "it is not a regular file";
      return Error{ErrorKind::kIo, "cannot read image '" + shown + "': " + why};
    }
  }
  QuietStderr quiet;
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) {
    std::string why = LastError();
    return Error{ErrorKind::kIo,
                 "cannot read image '" + shown + "'" + (why.empty() ? "" : ": " + why)};
  }
  // The declared size is checked before anything is decoded.
  const OIIO::ImageSpec& spec = in->spec();
  int w = spec.width, h = spec.height, n = spec.nchannels;
  if (w <= 0 || h <= 0 || n <= 0 || spec.depth > 1) {
    return Error{ErrorKind::kInvalidInput, "image '" + shown + "' has an unsupported size " +
                                               std::to_string(w) + "x" + std::to_string(h)};
  }
  if (int64_t(w) * h > max_pixels) {
    return Error{ErrorKind::kLimit, "image '" + shown + "' declares " + std::to_string(w) + "x" +
                                        std::to_string(h) + " pixels, more than the budget of " +
                                        std::to_string(max_pixels) +
                                        " pixels (--max-image-pixels raises it)"};
  }
  if (n > 4) n = 4;  // extra channels are not read
  bool is_8bit = spec.format == OIIO::TypeDesc::UINT8;
  for (const OIIO::TypeDesc& t : spec.channelformats)
    if (t != OIIO::TypeDesc::UINT8) is_8bit = false;

  size_t count = size_t(w) * size_t(h) * size_t(n);
  std::vector<float> raw;
  std::vector<uint8_t> raw8;
  bool ok;
  if (is_8bit) {
    raw8.resize(count);
    ok = in->read_image(0, 0, 0, n, OIIO::TypeDesc::UINT8, raw8.data());
  } else {
    raw.resize(count);
    ok = in->read_image(0, 0, 0, n, OIIO::TypeDesc::FLOAT, raw.data());
  }
  std::string why = ok ? std::string() : in->geterror();
  in->close();
  if (!ok) {
    why = why.empty() ? LastError() : OneLine(why);
    return Error{ErrorKind::kIo,
                 "cannot decode image '" + shown + "'" + (why.empty() ? "" : ": " + why)};
  }

  Image image;
  image.width = w;
  image.height = h;
  image.is_8bit = is_8bit;
  size_t pixels = size_t(w) * size_t(h);
  image.rgba.assign(pixels * 4, 0.0f);
  image.rgba8.assign(pixels * 4, 0);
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
      image.rgba[p * 4 + c] = v;
      if (is_8bit) {
        image.rgba8[p * 4 + c] = map[c] < 0 ? 255 : uint8_t(code(map[c]));
      } else {
        float clamped = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
        image.rgba8[p * 4 + c] = uint8_t(std::lround(clamped * 255.0f));
      }
    }
  }
  return image;
}

Status WriteRgba8Image(const std::string& path, int width, int height, const uint8_t* rgba) {
  return WriteImage8(path, width, height, 4, rgba);
}

Status WriteImage8(const std::string& path, int width, int height, int channels,
                   const uint8_t* pixels) {
  const std::string shown = io::ShowPath(path);
  if (width <= 0 || height <= 0) {
    return Error{ErrorKind::kInvalidRequest, "cannot write an empty image to '" + shown + "'"};
  }
  if (path.find('\0') != std::string::npos) {
    return Error{ErrorKind::kIo, "cannot write '" + shown + "': the path contains a NUL byte"};
  }
  OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
  if (channels == 4) {
    spec.alpha_channel = 3;
    spec.attribute("oiio:UnassociatedAlpha", 1);  // the codes are written as given
  }
  // Encodes into `target` (a temporary file, or memory through `proxy`).
  auto encode = [&](const std::string& target, OIIO::Filesystem::IOProxy* proxy, std::string* why) {
    auto out = OIIO::ImageOutput::create(path, proxy);
    if (!out) {
      *why = LastError();
      return false;
    }
    if (!out->open(target, spec)) {
      *why = OneLine(out->geterror());
      return false;
    }
    bool ok = out->write_image(OIIO::TypeDesc::UINT8, pixels);
    *why = ok ? std::string() : OneLine(out->geterror());
    ok = out->close() && ok;
    if (!ok && why->empty()) *why = OneLine(out->geterror());
    return ok;
  };
  auto probe = OIIO::ImageOutput::create(path);
  if (!probe) {
    std::string why = LastError();
    return Error{ErrorKind::kIo,
                 "cannot write image '" + shown + "'" + (why.empty() ? "" : ": " + why) +
                     " (the file extension selects the format, for example .png, .tga or .exr)"};
  }
  if (probe->supports("ioproxy")) {
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput proxy(bytes);
    std::string why;
    if (!encode(path, &proxy, &why)) {
      return Error{ErrorKind::kIo,
                   "cannot encode image '" + shown + "'" + (why.empty() ? "" : ": " + why)};
    }
    return io::WriteFileAtomic(
        path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  }
  return io::WriteFileAtomicWith(path, [&](const std::string& temp) -> Status {
    std::string why;
    if (encode(temp, nullptr, &why)) return {};
    return Error{ErrorKind::kIo, why};
  });
}

void SplitAlpha(const uint8_t* rgba, size_t pixels, std::vector<uint8_t>* rgb,
                std::vector<uint8_t>* alpha) {
  rgb->resize(pixels * 3);
  alpha->resize(pixels);
  for (size_t p = 0; p < pixels; ++p) {
    for (int c = 0; c < 3; ++c) (*rgb)[p * 3 + c] = rgba[p * 4 + c];
    (*alpha)[p] = rgba[p * 4 + 3];
  }
}

std::string AlphaImagePath(const std::string& path) {
  size_t slash = path.find_last_of('/');
  size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash) ||
      dot == (slash == std::string::npos ? 0 : slash + 1))
    return path + ".alpha";
  return path.substr(0, dot) + ".alpha" + path.substr(dot);
}

}  // namespace ps1x::scene
