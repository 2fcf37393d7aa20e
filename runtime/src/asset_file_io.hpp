// Whole-file reading and atomic writing for assets (POSIX).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "breakwave/status.hpp"

namespace breakwave::asset_format {

inline constexpr uint64_t kMaxFileBytes = uint64_t(4) << 30;

// Reads a regular file of at most kMaxFileBytes; io_error naming the path otherwise.
Status read_whole_file(const std::string& path, std::vector<std::byte>& out);

// Where write_file_atomic pretends to fail, so tests can check that the old file survives
// and no temp file is left at each step. Production code passes none.
enum class WriteFault { none, after_create, mid_write, before_rename };

// Writes `bytes` to a temp file in the same directory, fsyncs it, renames it over `path`
// and fsyncs the directory. On failure the temp file is removed and `path` is untouched.
Status write_file_atomic(const std::string& path, std::span<const std::byte> bytes,
                         WriteFault fault = WriteFault::none);

}  // namespace breakwave::asset_format
