// Process-wide malloc tuning for software GL; see the header for why.
#include "breakwave/engine/allocator_tuning.hpp"

#include <cstdlib>  // defines __GLIBC__ where the C library is glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace breakwave::engine {

bool keep_freed_memory_for_reuse() {
#if defined(__GLIBC__)
  constexpr int kMiB = 1 << 20;
  // Freed memory at the top of the heap is kept (not returned with brk), and the heap
  // grows in large steps. The mmap threshold is left alone: raising it measured slower.
  const bool trim_ok = mallopt(M_TRIM_THRESHOLD, 512 * kMiB) == 1;
  const bool pad_ok = mallopt(M_TOP_PAD, 64 * kMiB) == 1;
  return trim_ok && pad_ok;
#else
  return false;
#endif
}

}  // namespace breakwave::engine
