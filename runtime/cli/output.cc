#include "runtime/cli/output.h"

#include <CLI/CLI.hpp>

#include <cstdio>

#include "ps1x/ps1x_files.h"

namespace ps1x::cli {

int Fail(int code, const std::string& message) {
  std::string line = "ps1x: error: " + message + "\n";
  std::fwrite(line.data(), 1, line.size(), stderr);
  return code;
}

bool WriteOutput(const std::string& path, std::string_view data) {
  std::string error = files::WriteOutput(path, data);
  if (!error.empty()) Fail(kExitUsage, error);
  return error.empty();
}

bool ReadCommandLineFile(const std::string& path, std::string* text) {
  files::ReadResult read = files::ReadInput(path);
  if (read.ok) {
    *text = std::move(read.text);
    return true;
  }
  text->clear();
  Fail(kExitUsage, (path == "-" ? std::string("cannot read standard input")
                                : "cannot read '" + files::ShowPath(path) + "'") +
                       ": " + read.error);
  return false;
}

void AddBudgetOptions(CLI::App* sub, int64_t* max_frame_pixels, int64_t* max_image_pixels) {
  sub->add_option("--max-frame-pixels", *max_frame_pixels,
                  "largest framebuffer, in pixels (default 2048x2048; the schema allows 4096 "
                  "per edge)")
      ->check(CLI::Range(int64_t(1), int64_t(4096) * 4096));
  sub->add_option("--max-image-pixels", *max_image_pixels,
                  "largest image texture decoded, in pixels (default 2048x2048); checked "
                  "against the file's header before decoding")
      ->check(CLI::Range(int64_t(1), int64_t(1) << 28));
}

}  // namespace ps1x::cli
