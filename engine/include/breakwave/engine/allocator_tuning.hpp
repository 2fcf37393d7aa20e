// Process-wide malloc tuning for software GL (Mesa llvmpipe), for applications to opt in.
//
// llvmpipe allocates and frees large vertex buffers inside every draw call. With glibc's
// defaults the heap is trimmed back (brk) after each free and grown again on the next
// draw, so every frame pays page faults on fresh zeroed pages: measured here, a
// 32k-triangle frame at 320x180 took 35-51 ms of CPU with the defaults and 8-12 ms with
// this tuning. It changes the whole
// process's allocator, so the library never calls it by itself; the tools do.
#pragma once

namespace breakwave::engine {

// Raises glibc's trim threshold and top pad so freed heap memory is kept and reused.
// Returns false where the C library offers no such control (then nothing changed).
bool keep_freed_memory_for_reuse();

}  // namespace breakwave::engine
