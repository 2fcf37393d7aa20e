// The embedding example's scene for the tools (breakwave-play / breakwave-bench --scene
// coast): two waves with different seeds placed one after the other along a curved bay,
// their open edges tapered to still water, and a buoy that rides the water queries.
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
  float wave_height = 1;             // [m] world: the asset's wave at the scene's scale
  WorldBox bounds;                   // both waves over the whole loop
  // The buoy: held at (x, z); its height follows the water with a damped spring, it tilts
  // with the surface normal.
  float buoy_x = 0, buoy_z = 0, buoy_y = 0, buoy_vy = 0;
  std::array<float, 3> buoy_up{0, 1, 0};
};

// The bay for `asset` at world scale `scale`: 8 flume lengths, well above the offshore extent
// a coast's radius must exceed (WaveInstance::set_placement).
float coast_radius(const Asset& asset, float scale);

// Two waves of `base` (seeds base.seed and base.seed + 1) along an arc of `radius` [m]; the
// buoy on the first, mid-crest and half way across its box, resting at still water.
Result<CoastScene> make_coast_scene(std::shared_ptr<const Asset> asset, const WaveSettings& base,
                                    float radius);

// Advances both waves and then the buoy by `seconds` (a game frame: the spring is explicit).
Status advance_coast_scene(CoastScene& scene, double seconds);

// Both waves to playback time `seconds` (WaveInstance::set_time), the buoy at rest on the water
// there.
Status seek_coast_scene(CoastScene& scene, double seconds);

// Builds both waves for `view` into `out` (one mesh, their stats summed) and adds the buoy as
// two sprites: its body on the water and the top of its mast along the surface normal.
Status build_coast_scene(CoastScene& scene, const View& view, FrameGeometry& out);

// The LOD knobs of both waves, between frames.
Status set_coast_lod(CoastScene& scene, const LodSettings& lod);

// The buoy's two sprites in a build (the last two), for tests.
inline constexpr size_t kBuoySprites = 2;

}  // namespace breakwave::tools
