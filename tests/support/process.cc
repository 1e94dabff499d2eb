#include "tests/support/process.h"

#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <system_error>

#include "tests/support/files.h"

namespace ps1x::test {

namespace fs = std::filesystem;

namespace {

// Single-quotes `s` for the shell.
std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

RunResult RunShell(const fs::path& dir, const std::string& command, const std::string& stdin_path) {
  std::string capture = (fs::temp_directory_path() / "ps1x_run_XXXXXX").string();
  RunResult r;
  if (!::mkdtemp(capture.data())) {
    r.err = "cannot create a temporary folder for the output";
    return r;
  }
  const fs::path out = fs::path(capture) / "stdout", err = fs::path(capture) / "stderr";
  const std::string cmd = "cd " + ShellQuote(dir.string()) + " && (" + command + ") <" +
                          stdin_path + " >" + ShellQuote(out.string()) + " 2>" +
                          ShellQuote(err.string());
  const int status = std::system(cmd.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadFile(out);
  r.err = ReadFile(err);
  std::error_code ec;
  fs::remove_all(capture, ec);
  return r;
}

RunResult RunPs1x(const std::string& exe, const fs::path& dir, const std::string& args,
                  const std::string& stdin_path) {
  return RunShell(dir, "exec timeout 60 " + ShellQuote(exe) + " " + args, stdin_path);
}

void DefaultToLavapipe() {
  if (!std::getenv("VK_DRIVER_FILES") && !std::getenv("VK_ICD_FILENAMES"))
    ::setenv("VK_DRIVER_FILES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json", 0);
}

}  // namespace ps1x::test
