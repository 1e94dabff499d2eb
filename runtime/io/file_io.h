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

#include "frontend/support/result.h"

namespace ps1x::io {

/// `path` as it appears in a message: bytes below 0x20 and 0x7f are escaped (`\0`, `\n`,
/// `\x1b`), so a NUL or a control character in a path neither cuts nor garbles the message.
std::string ShowPath(std::string_view path);

/// Writes `data` to `path` atomically (see above). On failure an ErrorKind::kIo error
/// "cannot write 'PATH': REASON".
Status WriteFileAtomic(const std::string& path, std::string_view data);

/// The same for a writer that must produce the file itself (an image encoder that only writes
/// to a named file): `write(temp_path)` is called with a temporary path beside the target that
/// keeps the target's extension; when it succeeds the temporary file is renamed over the
/// target, otherwise removed and the error is "cannot write 'PATH': WHY", WHY being the
/// writer's message.
Status WriteFileAtomicWith(const std::string& path,
                           const std::function<Status(const std::string& temp)>& write);

/// Writes `data` to `stream` (standard output) and flushes it. `name` names the stream in the
/// message ("standard output").
Status WriteStream(std::FILE* stream, std::string_view data, const std::string& name);

/// Creates the folder `dir` (and its parents). On failure an ErrorKind::kIo error "cannot
/// create the folder 'DIR': REASON".
Status CreateFolder(const std::string& dir);

}  // namespace ps1x::io
