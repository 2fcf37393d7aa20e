// WaveInstance: one breaking wave in the world, expanded from a shared Asset.
// advance() moves every line along the loop segment at its own fBm-jittered pace
// (the seed paper's eqs. 8-11); build() tiles the lines' outlines into a surface
// and emits spray (sections 3.2, 3.3, 4).
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "breakwave/asset.hpp"
#include "breakwave/frame_geometry.hpp"
#include "breakwave/status.hpp"

namespace breakwave {

// What build() needs to know about the camera.
struct View {
  std::array<float, 16> view_projection{};  // column-major clip-from-world matrix
  std::array<float, 3> eye{};               // camera position [m], for distance LOD
  bool cull = true;                         // false: build every line
};

struct WaveSettings {
  uint64_t seed = 1;
  uint32_t lines = 256;          // n: parallel 2D lines along z
  float line_spacing = 0.02f;    // distance between lines along z, in asset metres
  float world_scale = 1.0f;      // lambda: lengths x lambda, times x sqrt(lambda) (Froude)
  // (The runtime issue fills in the fBm, dk, ds, spray, smoothing and LOD settings.)
};

WaveSettings default_wave_settings();

class WaveInstance;
using WaveInstancePtr = std::unique_ptr<WaveInstance>;

class WaveInstance {
 public:
  static Result<WaveInstancePtr> create(std::shared_ptr<const Asset> asset,
                                        const WaveSettings& settings);
  ~WaveInstance();
  Status advance(double seconds);
  Status build(const View& view, FrameGeometry& out);

 private:
  WaveInstance();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace breakwave
