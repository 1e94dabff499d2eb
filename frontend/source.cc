#include "frontend/source.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace ps1x {

namespace {

// Why `mode` is not a file ps1x reads, or nullptr for a regular file.
const char* NotRegular(mode_t mode) {
  if (S_ISREG(mode)) return nullptr;
  if (S_ISDIR(mode)) return "it is a directory";
  if (S_ISFIFO(mode)) return "it is a FIFO (named pipe), not a regular file";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "it is a device, not a regular file";
  if (S_ISSOCK(mode)) return "it is a socket, not a regular file";
  return "it is not a regular file";
}

std::string Reason(int err) {
  if (err == ELOOP) return "a loop of symbolic links (too many levels of symbolic links)";
  return std::strerror(err);
}

std::string TooLarge() {
  return "the input is larger than " + std::to_string(kMaxInputBytes >> 20) + " MiB";
}

}  // namespace

Result<std::string> ReadInputFile(const std::string& path) {
  std::string text;
  int fd = STDIN_FILENO;
  if (path != "-") {
    if (path.find('\0') != std::string::npos)
      return Error{ErrorKind::kIo, "the path contains a NUL byte"};
    // Opened without blocking (a FIFO would wait for a writer) and checked before reading: only
    // regular files are read, and their size is known.
    fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return Error{ErrorKind::kIo, Reason(errno)};
    struct stat st;
    if (::fstat(fd, &st) != 0) {
      Error error{ErrorKind::kIo, Reason(errno)};
      ::close(fd);
      return error;
    }
    if (const char* why = NotRegular(st.st_mode)) {
      ::close(fd);
      return Error{ErrorKind::kIo, why};
    }
    if (uint64_t(st.st_size) > kMaxInputBytes) {
      ::close(fd);
      return Error{ErrorKind::kLimit, TooLarge()};
    }
    text.reserve(size_t(st.st_size));
  }
  char buf[65536];
  bool too_large = false;
  int failed = 0;
  for (;;) {
    ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      failed = errno;
      break;
    }
    if (n == 0) break;
    if (text.size() + size_t(n) > kMaxInputBytes) {
      too_large = true;
      break;
    }
    text.append(buf, size_t(n));
  }
  if (fd != STDIN_FILENO) ::close(fd);
  if (too_large) return Error{ErrorKind::kLimit, TooLarge()};
  if (failed != 0) return Error{ErrorKind::kIo, Reason(failed)};
  return text;
}

SourceFile::SourceFile(std::string name, std::string text)
    : name_(std::move(name)), text_(std::move(text)) {
  line_starts_.push_back(0);
  for (uint32_t i = 0; i < text_.size(); ++i) {
    // "\r\n", "\n" and a lone "\r" each end a line.
    if (text_[i] == '\n' || (text_[i] == '\r' && (i + 1 >= text_.size() || text_[i + 1] != '\n')))
      line_starts_.push_back(i + 1);
  }
}

SourceFile::SourceFile(std::string name, std::string text, std::shared_ptr<const SourceMap> map)
    : SourceFile(std::move(name), std::move(text)) {
  map_ = std::move(map);
}

SourceOrigin SourceFile::Origin(uint32_t offset) const {
  if (!map_ || map_->instances.empty()) return {this, offset, -1};
  const std::vector<SourceMap::Segment>& segs = map_->segments;
  auto it = std::upper_bound(segs.begin(), segs.end(), offset,
                             [](uint32_t o, const SourceMap::Segment& s) { return o < s.begin; });
  if (it == segs.begin()) return {map_->instances[0].file.get(), 0, 0};
  const SourceMap::Segment& seg = *(it - 1);
  uint32_t delta = std::min(offset - seg.begin, seg.length);
  return {map_->instances[seg.instance].file.get(), seg.offset + delta, int(seg.instance)};
}

std::vector<SourceOrigin> SourceFile::IncludedFrom(const SourceOrigin& origin) const {
  std::vector<SourceOrigin> chain;
  if (!map_ || origin.instance < 0) return chain;
  int i = origin.instance;
  // Instances form a tree (a parent is always created before its children).
  while (i > 0 && size_t(i) < map_->instances.size() && chain.size() < map_->instances.size()) {
    const SourceMap::Instance& inst = map_->instances[size_t(i)];
    if (inst.parent < 0) break;
    chain.push_back(
        {map_->instances[size_t(inst.parent)].file.get(), inst.parent_offset, inst.parent});
    i = inst.parent;
  }
  return chain;
}

LineCol SourceFile::Locate(uint32_t offset) const {
  if (map_ && !map_->instances.empty()) {
    SourceOrigin o = Origin(offset);
    if (o.file != this) return o.file->Locate(o.offset);
  }
  offset = std::min<uint32_t>(offset, static_cast<uint32_t>(text_.size()));
  auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  auto line = static_cast<uint32_t>(it - line_starts_.begin());  // 1-based
  return {line, offset - line_starts_[line - 1] + 1};
}

std::string_view SourceFile::Line(uint32_t line) const {
  if (line == 0 || line > line_starts_.size()) return {};
  uint32_t begin = line_starts_[line - 1];
  uint32_t end = line < line_starts_.size() ? line_starts_[line] : uint32_t(text_.size());
  std::string_view s(text_.data() + begin, end - begin);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

}  // namespace ps1x
