// Files and temporary folders for tests.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace ps1x::test {

/// The whole file as bytes, or an empty string when it cannot be read.
std::string ReadFile(const std::filesystem::path& path);

/// Writes `text` to `path` as bytes, creating the folders above it.
void WriteFile(const std::filesystem::path& path, std::string_view text);

/// The regular files directly in `dir` (every level below it with `recursive`) whose name ends
/// in `extension` (".psh"), sorted; none when `dir` does not exist.
std::vector<std::filesystem::path> ListFiles(const std::filesystem::path& dir,
                                             std::string_view extension, bool recursive = false);

/// A fresh, empty folder under the system's temporary folder, removed with everything in it
/// when the object goes. Its name holds `prefix`, the process id and the running test's name,
/// so that suites and tests running in parallel do not meet.
class TempDir {
 public:
  explicit TempDir(std::string_view prefix);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::filesystem::path& name) const { return path_ / name; }
  /// Writes `text` to the file `name` inside the folder (folders in `name` are created).
  void Write(const std::filesystem::path& name, std::string_view text) const {
    WriteFile(path_ / name, text);
  }

 private:
  std::filesystem::path path_;
};

}  // namespace ps1x::test
