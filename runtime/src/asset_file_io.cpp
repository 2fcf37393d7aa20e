// POSIX file I/O for assets. The atomic write is the classic temp + fsync + rename: rename
// within one directory is atomic, so a reader (or a crash) sees the old file or the new
// one, never a mix.
#include "asset_file_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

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

}  // namespace

Status read_whole_file(const std::string& path, std::vector<std::byte>& out) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return io_error(path, "cannot open", errno);
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) return io_error(path, "cannot stat", errno);
  if (!S_ISREG(st.st_mode)) return Status(StatusCode::io_error, path + ": not a regular file");
  if (uint64_t(st.st_size) > kMaxFileBytes)
    return Status(StatusCode::io_error, path + ": " + std::to_string(st.st_size) +
                                            " bytes, larger than an asset may be (" +
                                            std::to_string(kMaxFileBytes) + ")");
  out.resize(size_t(st.st_size));
  size_t done = 0;
  while (done < out.size()) {
    const ssize_t n = ::read(fd, out.data() + done, out.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return io_error(path, "read failed at byte " + std::to_string(done), errno);
    if (n == 0) break;  // shrank while reading: what we got is what there is
    done += size_t(n);
  }
  out.resize(done);
  return {};
}

Status write_file_atomic(const std::string& path, std::span<const std::byte> bytes,
                         WriteFault fault) {
  TempFile tmp;
  std::string name = path + ".tmp.XXXXXX";
  tmp.fd = ::mkstemp(name.data());
  if (tmp.fd < 0) return io_error(path, "cannot create a temporary file beside it", errno);
  tmp.path = name;
  if (fault == WriteFault::after_create)
    return Status(StatusCode::io_error, path + ": simulated failure after creating " + name);
  ::fchmod(tmp.fd, 0644);  // mkstemp makes 0600; assets are meant to be shared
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
