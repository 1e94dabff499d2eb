// The file handling ps1x's own tools use, for hosts that want the same guarantees: inputs read
// within a size budget (folders, FIFOs and devices refused before reading), outputs written
// completely or not at all (a temporary file beside the target, flushed and renamed over it),
// and paths shown safely in messages. Part of the compile component; nothing throws.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "ps1x_export.h"

namespace ps1x::files {

/// The largest input ReadInput accepts: 256 MiB (shader and scene text).
inline constexpr size_t kMaxInputBytes = size_t(256) << 20;

struct ReadResult {
  bool ok = false;
  std::string text;   ///< the file's bytes, when ok
  std::string error;  ///< the reason, when not ("No such file or directory", "is a directory")
};

/// Reads the whole of `path` ("-" is standard input) of at most kMaxInputBytes.
PS1X_API ReadResult ReadInput(const std::string& path) noexcept;

/// Writes `data` to `path` atomically, or to standard output when `path` is "" or "-" (every
/// write checked, then flushed). Returns "" or the sentence "cannot write 'PATH': REASON".
PS1X_API std::string WriteOutput(const std::string& path, std::string_view data) noexcept;

/// `path` as it appears in a message: bytes below 0x20 and 0x7f are escaped (`\0`, `\n`,
/// `\x1b`), so a NUL or a control character in a path neither cuts nor garbles the message.
PS1X_API std::string ShowPath(std::string_view path) noexcept;

}  // namespace ps1x::files
