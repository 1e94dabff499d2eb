// Output files that are written completely or not at all, and paths shown safely in messages.
//
// Every ps1x output goes through WriteFileAtomic (or WriteStream for standard output): the
// data is written to a temporary file beside the target, flushed to disk, and renamed over the
// target, so a failure (a full disk, a file size limit, a missing folder) leaves the previous
// file or nothing, never a truncated file. Targets that are not regular files (/dev/null,
// /dev/full, /dev/stdout, a pipe) are written in place and every write is still checked.
// Messages are complete sentences such as "cannot write 'out.png': No space left on device".
#pragma once

#include <cstdio>
#include <functional>
#include <string>
#include <string_view>

namespace ps1x::io {

/// `path` as it appears in a message: bytes below 0x20 and 0x7f are escaped (`\0`, `\n`,
/// `\x1b`), so a NUL or a control character in a path neither cuts nor garbles the message.
std::string ShowPath(std::string_view path);

/// Writes `data` to `path` atomically (see above). On failure returns false and sets `error`
/// to "cannot write 'PATH': REASON".
bool WriteFileAtomic(const std::string& path, std::string_view data, std::string* error);

/// The same for a writer that must produce the file itself (an image encoder that only writes
/// to a named file): `write(temp_path, &why)` is called with a temporary path beside the target
/// that keeps the target's extension; when it succeeds the temporary file is renamed over the
/// target, otherwise removed. `error` gets "cannot write 'PATH': WHY".
bool WriteFileAtomicWith(
    const std::string& path,
    const std::function<bool(const std::string& temp, std::string* why)>& write,
    std::string* error);

/// Writes `data` to `stream` (standard output) and flushes it. `name` names the stream in the
/// message ("standard output").
bool WriteStream(std::FILE* stream, std::string_view data, const std::string& name,
                 std::string* error);

/// Creates the folder `dir` (and its parents). Returns false with "cannot create the folder
/// 'DIR': REASON".
bool CreateFolder(const std::string& dir, std::string* error);

}  // namespace ps1x::io
