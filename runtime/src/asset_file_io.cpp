// POSIX file I/O for assets. The atomic write is the classic temp + fsync + rename: rename
// within one directory is atomic, so a reader (or a crash) sees the old file or the new
// one, never a mix.
#include "asset_file_io.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <ctime>

#include "asset_format.hpp"

namespace breakwave::asset_format {

namespace {

Status io_error(const std::string& path, const std::string& what, int err) {
  return Status(StatusCode::io_error, path + ": " + what + ": " + std::strerror(err));
}

// Closes the descriptor and removes the temp file unless disarmed.
struct TempFile {
  std::string path;
  int fd = -1;
  bool keep = false;
  ~TempFile() {
    if (fd >= 0) ::close(fd);
    if (!keep && !path.empty()) ::unlink(path.c_str());
  }
};

std::string parent_dir(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

bool is_decimal(const std::string& s) {
  return !s.empty() && s.size() <= 10 &&
         std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// Removes what an earlier write of `path` left when it was killed between mkstemp and
// rename: regular files of ours named "<name>.tmp.<pid>.XXXXXX" whose writer is no longer
// running, or older than kStaleTempSeconds (a writer on another machine sharing the
// folder), and the pid-less "<name>.tmp.XXXXXX" of older versions, by age only. Nothing
// else is touched; a file that cannot be removed stays.
void remove_stale_temps(const std::string& path) {
  const std::string dir = parent_dir(path);
  const size_t slash = path.find_last_of('/');
  const std::string prefix = (slash == std::string::npos ? path : path.substr(slash + 1)) + ".tmp.";
  DIR* d = ::opendir(dir.c_str());
  if (d == nullptr) return;
  const time_t now = ::time(nullptr);
  while (const dirent* e = ::readdir(d)) {
    const std::string entry = e->d_name;
    if (entry.size() <= prefix.size() || entry.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = entry.substr(prefix.size());  // "<pid>.XXXXXX" or "XXXXXX"
    const size_t dot = rest.find('.');
    const std::string pid_text = dot == std::string::npos ? "" : rest.substr(0, dot);
    const std::string random = dot == std::string::npos ? rest : rest.substr(dot + 1);
    if (random.size() != 6 || (dot != std::string::npos && !is_decimal(pid_text))) continue;
    const std::string full = dir + "/" + entry;
    struct stat st {};
    if (::lstat(full.c_str(), &st) != 0 || !S_ISREG(st.st_mode) || st.st_uid != ::geteuid())
      continue;
    const bool old = now - st.st_mtime > kStaleTempSeconds;
    bool writer_gone = false;
    if (!pid_text.empty()) {
      const long pid = std::stol(pid_text);
      writer_gone = pid != long(::getpid()) && pid > 0 && pid <= long(INT32_MAX) &&
                    ::kill(pid_t(pid), 0) != 0 && errno == ESRCH;
    }
    if (old || writer_gone) ::unlink(full.c_str());
  }
  ::closedir(d);
}

}  // namespace

std::string file_kind(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a plain file";
}

Status read_whole_file(const std::string& path, std::vector<std::byte>& out) {
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer, before any
  // check could run. The flag means nothing for the regular files read below.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) return io_error(path, "cannot open", errno);
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) return io_error(path, "cannot stat", errno);
  if (!S_ISREG(st.st_mode))
    return Status(StatusCode::io_error,
                  path + ": not a regular file (" + file_kind(st.st_mode) + ")");
  if (uint64_t(st.st_size) > kMaxFileBytes)
    return Status(StatusCode::io_error, path + ": " + std::to_string(st.st_size) +
                                            " bytes, larger than an asset may be (" +
                                            std::to_string(kMaxFileBytes) + ")");
  // Reads into dst up to `want` bytes; fewer when the file shrank while reading.
  const auto read_into = [&](std::byte* dst, size_t want, size_t at) -> Result<size_t> {
    size_t done = 0;
    while (done < want) {
      const ssize_t n = ::read(fd, dst + done, want - done);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) return io_error(path, "read failed at byte " + std::to_string(at + done), errno);
      if (n == 0) break;
      done += size_t(n);
    }
    return done;
  };
  // The magic first, before anything the size asks for is allocated: a file that is not an
  // asset costs 8 bytes however large it is. The format's own checks stay with the reader.
  std::array<std::byte, asset_format::kMagic.size()> head{};
  const size_t size = size_t(st.st_size);
  const Result<size_t> got = read_into(head.data(), std::min(size, head.size()), 0);
  if (!got) return got.status();
  const bool magic =
      got.value() == head.size() &&
      std::equal(head.begin(), head.end(), asset_format::kMagic.begin(),
                 [](std::byte b, uint8_t m) { return std::to_integer<uint8_t>(b) == m; });
  if (!magic || size == head.size()) {
    out.assign(head.begin(), head.begin() + std::ptrdiff_t(got.value()));  // the reader says why
    return {};
  }
  out.resize(size);
  std::copy(head.begin(), head.end(), out.begin());
  const Result<size_t> rest = read_into(out.data() + head.size(), size - head.size(), head.size());
  if (!rest) return rest.status();
  out.resize(head.size() + rest.value());
  return {};
}

Status write_file_atomic(const std::string& path, std::span<const std::byte> bytes,
                         WriteFault fault) {
  // The target must be a regular file or nothing: renaming over a FIFO, a device or a link
  // would replace that node with a file, which is never what the caller asked for.
  struct stat old {};
  const bool replacing = ::lstat(path.c_str(), &old) == 0;
  if (!replacing && errno != ENOENT) return io_error(path, "cannot stat", errno);
  if (replacing && S_ISLNK(old.st_mode))
    return Status(StatusCode::io_error,
                  path + ": is a symbolic link; not replaced (give the file it points to)");
  if (replacing && !S_ISREG(old.st_mode))
    return Status(StatusCode::io_error,
                  path + ": not a regular file (" + file_kind(old.st_mode) + "); not replaced");
  remove_stale_temps(path);
  TempFile tmp;
  std::string name = path + ".tmp." + std::to_string(::getpid()) + ".XXXXXX";
  tmp.fd = ::mkstemp(name.data());
  if (tmp.fd < 0) return io_error(path, "cannot create a temporary file beside it", errno);
  tmp.path = name;
  if (fault == WriteFault::after_create)
    return Status(StatusCode::io_error, path + ": simulated failure after creating " + name);
  // A replaced file keeps its mode, and its owner where we may give it (root); a new one is
  // 0644, as assets are meant to be shared (mkstemp makes 0600). Owner first: chown clears
  // set-id bits.
  if (replacing && ::geteuid() == 0 && ::fchown(tmp.fd, old.st_uid, old.st_gid) != 0)
    return io_error(name, "cannot give it the owner of the file it replaces", errno);
  if (::fchmod(tmp.fd, replacing ? old.st_mode & 07777 : 0644) != 0)
    return io_error(name, "cannot set its mode", errno);
  size_t done = 0;
  while (done < bytes.size()) {
    if (fault == WriteFault::mid_write && done > 0)
      return Status(StatusCode::io_error, path + ": simulated failure mid-write");
    size_t chunk = bytes.size() - done;
    if (fault == WriteFault::mid_write) chunk = (chunk + 1) / 2;
    const ssize_t n = ::write(tmp.fd, bytes.data() + done, chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return io_error(name, "write failed", errno);
    done += size_t(n);
  }
  if (::fsync(tmp.fd) != 0) return io_error(name, "fsync failed", errno);
  const int fd = tmp.fd;
  tmp.fd = -1;
  if (::close(fd) != 0) return io_error(name, "close failed", errno);
  if (fault == WriteFault::before_rename)
    return Status(StatusCode::io_error, path + ": simulated failure before rename");
  if (::rename(name.c_str(), path.c_str()) != 0)
    return io_error(path, "cannot rename " + name + " over it", errno);
  tmp.keep = true;
  // Make the rename itself durable; the new file is already in place if this fails.
  const int dir = ::open(parent_dir(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
  return {};
}

}  // namespace breakwave::asset_format
