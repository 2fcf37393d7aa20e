// A hash of the built surface (vertices, indices, sprites, byte for byte) over the frames
// of a run: breakwave-bench --hash, the runtime's bit-identity check. FNV-1a, 64 bit.
#pragma once

#include <cstddef>
#include <cstdint>

#include "breakwave/frame_geometry.hpp"

namespace breakwave::tools {

class SurfaceHash {
 public:
  void add(const FrameGeometry& g) {
    add_bytes(g.vertices.data(), g.vertices.size() * sizeof(SurfaceVertex));
    add_bytes(g.indices.data(), g.indices.size() * sizeof(uint32_t));
    add_bytes(g.sprites.data(), g.sprites.size() * sizeof(SpraySprite));
    const uint64_t counts[] = {g.vertices.size(), g.indices.size(),
                               g.sprites.size()};  // frame boundaries
    add_bytes(counts, sizeof counts);
  }
  uint64_t value() const { return h_; }

 private:
  void add_bytes(const void* data, size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < bytes; ++i) h_ = (h_ ^ p[i]) * 0x100000001b3ull;
  }
  uint64_t h_ = 0xcbf29ce484222325ull;
};

}  // namespace breakwave::tools
