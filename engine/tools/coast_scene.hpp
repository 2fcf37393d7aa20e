// The embedding example's scene for the tools (breakwave-play can show it): two waves with
// different seeds placed one after the other along a curved bay, their open edges tapered to
// still water, and a buoy that rides the water queries. Not yet wired to a play option.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "breakwave/asset.hpp"
#include "breakwave/frame_geometry.hpp"
#include "breakwave/status.hpp"
#include "breakwave/wave_instance.hpp"

namespace breakwave::tools {

struct CoastScene {
  std::vector<WaveInstancePtr> waves;
  std::vector<FrameGeometry> parts;  // each wave's build, reused every frame
  float still_water = 0;             // [m] world y
  WorldBox bounds;                   // both waves over the whole loop
  // The buoy: held at (x, z); its height follows the water with a damped spring.
  float buoy_x = 0, buoy_z = 0, buoy_y = 0, buoy_vy = 0;
  std::array<float, 3> buoy_up{0, 1, 0};
};

// Two waves of `base` (seeds base.seed and base.seed + 1) along an arc of `radius` [m] (at least
// the wave's offshore extent; 8 x the flume length is a good bay).
Result<CoastScene> make_coast_scene(std::shared_ptr<const Asset> asset, const WaveSettings& base,
                                    float radius);

// Advances both waves and the buoy by `seconds`, builds both for `view` into `out` (one mesh,
// and the buoy as two sprites: its body and the top of its mast along the surface normal).
Status step_coast_scene(CoastScene& scene, double seconds, const View& view, FrameGeometry& out);

}  // namespace breakwave::tools
