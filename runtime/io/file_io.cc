#include "runtime/io/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

namespace ps1x::io {
namespace {

std::string Reason(int err) {
  if (err == ELOOP) return "a loop of symbolic links (too many levels of symbolic links)";
  return std::strerror(err);
}

Error CannotWrite(const std::string& path, const std::string& why) {
  return Error{ErrorKind::kIo, "cannot write '" + ShowPath(path) + "': " + why};
}

Error CannotCreate(const std::string& dir, const std::string& why) {
  return Error{ErrorKind::kIo, "cannot create the folder '" + ShowPath(dir) + "': " + why};
}

bool WriteAllFd(int fd, std::string_view data, int* err) {
  while (!data.empty()) {
    ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      *err = errno;
      return false;
    }
    if (n == 0) {
      *err = EIO;
      return false;
    }
    data.remove_prefix(size_t(n));
  }
  return true;
}

// The permissions a new file gets from open(2): 0666 less the umask.
mode_t NewFileMode() {
  static const mode_t mode = [] {
    mode_t mask = ::umask(0);
    ::umask(mask);
    return mode_t(0666 & ~mask);
  }();
  return mode;
}

// Where and how an output is written.
struct Target {
  bool in_place = false;   // not a regular file: written where it is, without a temporary
  std::string final_path;  // the regular file that is replaced (symbolic links followed)
  mode_t mode = 0;
};

bool Resolve(const std::string& path, Target* t, std::string* why) {
  if (path.empty()) {
    *why = "the path is empty";
    return false;
  }
  if (path.find('\0') != std::string::npos) {
    *why = "the path contains a NUL byte";
    return false;
  }
  struct stat st;
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      *why = "it is a directory";
      return false;
    }
    if (!S_ISREG(st.st_mode)) {
      t->in_place = true;
      t->final_path = path;
      return true;
    }
    // Replace the file a symbolic link points to, not the link.
    std::vector<char> real(PATH_MAX + 1);
    t->final_path = ::realpath(path.c_str(), real.data()) ? std::string(real.data()) : path;
    t->mode = st.st_mode & 07777;
    return true;
  }
  if (errno != ENOENT) {
    *why = Reason(errno);
    return false;
  }
  t->final_path = path;
  t->mode = NewFileMode();
  return true;
}

// "DIR/.NAME.tmpXXXXXX.EXT" beside `final_path`; the extension is kept for writers that choose
// the format from it.
std::string TempTemplate(const std::string& final_path, int* suffix_len) {
  size_t slash = final_path.find_last_of('/');
  std::string dir = slash == std::string::npos ? "" : final_path.substr(0, slash + 1);
  std::string base = slash == std::string::npos ? final_path : final_path.substr(slash + 1);
  size_t dot = base.find_last_of('.');
  std::string ext = dot == std::string::npos || dot == 0 ? "" : base.substr(dot);
  *suffix_len = int(ext.size());
  return dir + "." + base + ".tmp" + "XXXXXX" + ext;
}

int MakeTemp(const std::string& final_path, std::string* temp, int* err) {
  int suffix_len = 0;
  std::string name = TempTemplate(final_path, &suffix_len);
  std::vector<char> buf(name.begin(), name.end());
  buf.push_back('\0');
  int fd = ::mkostemps(buf.data(), suffix_len, O_CLOEXEC);
  if (fd < 0) {
    *err = errno;
    return -1;
  }
  *temp = buf.data();
  return fd;
}

bool WriteInPlace(const std::string& path, std::string_view data, std::string* why) {
  int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    *why = errno == ENXIO ? "no process is reading the pipe" : Reason(errno);
    return false;
  }
  int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  int err = 0;
  bool ok = WriteAllFd(fd, data, &err);
  if (::close(fd) != 0 && ok) ok = false, err = errno;
  if (!ok) *why = Reason(err);
  return ok;
}

// Flushes the finished temporary file and renames it over the target; removes it on failure.
bool Commit(const std::string& temp, const Target& t, std::string* why) {
  int fd = ::open(temp.c_str(), O_RDONLY | O_CLOEXEC);
  bool ok = fd >= 0 && ::fchmod(fd, t.mode) == 0 && ::fsync(fd) == 0;
  int err = errno;
  if (fd >= 0) ::close(fd);
  if (ok && ::rename(temp.c_str(), t.final_path.c_str()) != 0) ok = false, err = errno;
  if (!ok) {
    ::unlink(temp.c_str());
    *why = Reason(err);
  }
  return ok;
}

bool ReadWhole(const std::string& path, std::string* data, int* err) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    *err = errno;
    return false;
  }
  data->clear();
  char buf[65536];
  for (;;) {
    ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      *err = errno;
      ::close(fd);
      return false;
    }
    if (n == 0) break;
    data->append(buf, size_t(n));
  }
  ::close(fd);
  return true;
}

}  // namespace

std::string ShowPath(std::string_view path) {
  std::string out;
  out.reserve(path.size());
  for (char c : path) {
    const auto u = static_cast<unsigned char>(c);
    if (u == 0) {
      out += "\\0";
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      static const char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 15];
    } else {
      out += c;
    }
  }
  return out;
}

Status WriteFileAtomic(const std::string& path, std::string_view data) {
  Target t;
  std::string why;
  if (!Resolve(path, &t, &why)) {
    return CannotWrite(path, why);
  }
  if (t.in_place) {
    if (WriteInPlace(path, data, &why)) return {};
    return CannotWrite(path, why);
  }
  std::string temp;
  int err = 0;
  int fd = MakeTemp(t.final_path, &temp, &err);
  if (fd < 0) {
    return CannotWrite(path, Reason(err));
  }
  bool ok = WriteAllFd(fd, data, &err);
  if (::close(fd) != 0 && ok) ok = false, err = errno;
  if (!ok) {
    ::unlink(temp.c_str());
    return CannotWrite(path, Reason(err));
  }
  if (!Commit(temp, t, &why)) {
    return CannotWrite(path, why);
  }
  return {};
}

Status WriteFileAtomicWith(const std::string& path,
                           const std::function<Status(const std::string& temp)>& write) {
  Target t;
  std::string why;
  if (!Resolve(path, &t, &why)) {
    return CannotWrite(path, why);
  }
  // A device or pipe: the writer fills a temporary file in the temporary folder, which is then
  // copied to the target with checked writes.
  const std::string beside = t.in_place
                                 ? (std::filesystem::temp_directory_path() / "ps1x").string() +
                                       std::filesystem::path(path).extension().string()
                                 : t.final_path;
  std::string temp;
  int err = 0;
  int fd = MakeTemp(beside, &temp, &err);
  if (fd < 0) {
    return CannotWrite(path, Reason(err));
  }
  ::close(fd);
  if (Status written = write(temp); !written) {
    ::unlink(temp.c_str());
    const std::string& message = written.error().message;
    return CannotWrite(path, message.empty() ? "the writer failed" : message);
  }
  if (t.in_place) {
    std::string data;
    bool ok = ReadWhole(temp, &data, &err);
    ::unlink(temp.c_str());
    if (!ok) {
      return CannotWrite(path, Reason(err));
    }
    if (WriteInPlace(path, data, &why)) return {};
    return CannotWrite(path, why);
  }
  if (!Commit(temp, t, &why)) {
    return CannotWrite(path, why);
  }
  return {};
}

Status WriteStream(std::FILE* stream, std::string_view data, const std::string& name) {
  errno = 0;
  bool ok = std::fwrite(data.data(), 1, data.size(), stream) == data.size();
  ok = std::fflush(stream) == 0 && ok && !std::ferror(stream);
  if (!ok)
    return Error{ErrorKind::kIo, "cannot write to " + name + ": " + Reason(errno ? errno : EIO)};
  return {};
}

Status CreateFolder(const std::string& dir) {
  if (dir.find('\0') != std::string::npos) {
    return CannotCreate(dir, "the path contains a NUL byte");
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    return CannotCreate(dir, ec.message());
  }
  if (!std::filesystem::is_directory(dir, ec)) {
    return CannotCreate(dir, "a file of that name exists");
  }
  return {};
}

}  // namespace ps1x::io
