#include "runtime/cli/output.h"

#include <cstdio>

#include "frontend/source.h"

namespace ps1x::cli {

int Fail(int code, const std::string& message) {
  std::string line = "ps1x: error: " + message + "\n";
  std::fwrite(line.data(), 1, line.size(), stderr);
  return code;
}

bool WriteOutput(const std::string& path, std::string_view data) {
  Status written = path.empty() || path == "-" ? io::WriteStream(stdout, data, "standard output")
                                               : io::WriteFileAtomic(path, data);
  if (!written) Fail(kExitUsage, written.error().message);
  return written.ok();
}

bool ReadCommandLineFile(const std::string& path, std::string* text) {
  Result<std::string> read = ReadInputFile(path);
  if (read) {
    *text = std::move(*read);
    return true;
  }
  text->clear();
  Fail(kExitUsage, (path == "-" ? std::string("cannot read standard input")
                                : "cannot read '" + io::ShowPath(path) + "'") +
                       ": " + read.error().message);
  return false;
}

}  // namespace ps1x::cli
