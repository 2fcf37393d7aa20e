// Whole-file reading and atomic writing for assets (POSIX).
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "breakwave/status.hpp"

namespace breakwave::asset_format {

inline constexpr uint64_t kMaxFileBytes = uint64_t(4) << 30;

// What a stat mode that is not a regular file names, for "PATH: not a regular file (a FIFO)"
// ("a directory", "a character device", ...). The bake's scene reader says it the same way.
std::string file_kind(mode_t mode);

// Reads a regular file of at most kMaxFileBytes; io_error naming the path otherwise.
Status read_whole_file(const std::string& path, std::vector<std::byte>& out);

// Where write_file_atomic pretends to fail, so tests can check that the old file survives
// and no temp file is left at each step. Production code passes none.
enum class WriteFault { none, after_create, mid_write, before_rename };

// A temp file of a killed writer whose pid cannot be checked is removed after this long.
inline constexpr long kStaleTempSeconds = 3600;

// Writes `bytes` to a temp file "<path>.tmp.<pid>.XXXXXX" in the same directory, fsyncs it,
// renames it over `path` and fsyncs the directory. On failure the temp file is removed and
// `path` is untouched. `path` must be a regular file or absent: a symbolic link, a FIFO, a
// device or a directory is refused (io_error), not replaced. A replaced file keeps its mode
// (and its owner when run as root); a new one is 0644. Before writing, temp files of
// earlier writes of `path` are removed when their writer pid is no longer running or they
// are older than kStaleTempSeconds (only regular files of this user matching the pattern).
Status write_file_atomic(const std::string& path, std::span<const std::byte> bytes,
                         WriteFault fault = WriteFault::none);

}  // namespace breakwave::asset_format
