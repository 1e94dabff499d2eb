// Running a command as a child process and capturing what it prints.
#pragma once

#include <filesystem>
#include <string>

namespace ps1x::test {

struct RunResult {
  int exit_code = -1;  ///< -1 when the command did not exit normally
  std::string out;     ///< standard output
  std::string err;     ///< standard error
};

/// Runs the shell command `command` in the folder `dir`, standard input from `stdin_path`,
/// and captures standard output and standard error (through files outside `dir`, so the
/// folder holds only what the command itself wrote).
RunResult RunShell(const std::filesystem::path& dir, const std::string& command,
                   const std::string& stdin_path = "/dev/null");

/// Runs the ps1x program `exe` with the shell words `args` in `dir`, for at most 60 seconds.
RunResult RunPs1x(const std::string& exe, const std::filesystem::path& dir, const std::string& args,
                  const std::string& stdin_path = "/dev/null");

/// Points the Vulkan loader at lavapipe (Mesa's software device) unless VK_DRIVER_FILES or
/// VK_ICD_FILENAMES already names a driver; child processes inherit the setting.
void DefaultToLavapipe();

}  // namespace ps1x::test
