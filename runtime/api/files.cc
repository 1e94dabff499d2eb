// <ps1x/ps1x_files.h> over the front end's input reader and runtime/io's atomic writer.
#include <cstdio>
#include <string>
#include <string_view>

#include "frontend/source.h"
#include "ps1x/ps1x_files.h"
#include "runtime/api/internal.h"
#include "runtime/io/file_io.h"

namespace ps1x::files {

static_assert(kMaxInputBytes == ps1x::kMaxInputBytes);

ReadResult ReadInput(const std::string& path) noexcept {
  return api::Guard([&] { return "reading '" + io::ShowPath(path) + "'"; },
                    [&] {
                      ReadResult r;
                      Result<std::string> read = ReadInputFile(path);
                      r.ok = read.ok();
                      if (read)
                        r.text = std::move(*read);
                      else
                        r.error = read.error().message;
                      return r;
                    },
                    [](api::Failure f) {
                      ReadResult r;
                      r.error = std::move(f.sentence);
                      return r;
                    },
                    [] { return ReadResult(); });
}

std::string WriteOutput(const std::string& path, std::string_view data) noexcept {
  return api::Guard([&] { return "writing '" + io::ShowPath(path) + "'"; },
                    [&] {
                      Status written = path.empty() || path == "-"
                                           ? io::WriteStream(stdout, data, "standard output")
                                           : io::WriteFileAtomic(path, data);
                      return written ? std::string() : written.error().message;
                    },
                    [](api::Failure f) { return std::move(f.sentence); },
                    [] { return std::string("out of memory"); });
}

std::string ShowPath(std::string_view path) noexcept {
  return api::Guard([] { return std::string("showing a path"); },
                    [&] { return io::ShowPath(path); },
                    [](api::Failure) { return std::string("?"); }, [] { return std::string("?"); });
}

}  // namespace ps1x::files
