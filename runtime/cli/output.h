// What every ps1x subcommand shares for its messages and outputs: one error format
// ("ps1x: error: ..."), checked and atomic output files (<ps1x/ps1x_files.h>), and the
// input checks that come before anything is read.
//
// The exit-code rule (architecture.md): 0 success; 1 invalid content (a shader, scene or image
// that was read but is wrong); 2 bad usage, and any file named on the command line that cannot
// be read or written (missing, a directory, a FIFO or device, too large, a full disk); 3 an
// expectation or cross-check failed; 4 no usable Vulkan device.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "runtime/cli/commands.h"

namespace CLI {
class App;
}

namespace ps1x::cli {

/// Prints "ps1x: error: MESSAGE" on standard error and returns `code`.
int Fail(int code, const std::string& message);

/// Writes `data` to `path`, or to standard output when `path` is empty or "-". The file is
/// replaced atomically; on failure prints the error (file and reason) and returns false.
bool WriteOutput(const std::string& path, std::string_view data);

/// Reads the file named on the command line (`-` is standard input) within the input budget
/// (ps1x::files::kMaxInputBytes), refusing directories, FIFOs and devices before reading.
/// On failure prints "ps1x: error: cannot read 'PATH': REASON" and returns false.
bool ReadCommandLineFile(const std::string& path, std::string* text);

/// The largest framebuffer `run` and `check` accept unless --max-frame-pixels raises it:
/// 2048 x 2048 (`check` then needs about 800 MB).
inline constexpr int64_t kDefaultMaxFramePixels = int64_t(2048) * 2048;
/// The largest image texture decoded unless --max-image-pixels raises it: 2048 x 2048.
inline constexpr int64_t kDefaultMaxImagePixels = int64_t(2048) * 2048;

/// Adds --max-frame-pixels and --max-image-pixels, the input budgets of `run` and `check`.
void AddBudgetOptions(CLI::App* sub, int64_t* max_frame_pixels, int64_t* max_image_pixels);

}  // namespace ps1x::cli
