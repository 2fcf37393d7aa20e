// Where to look at a wave: landmarks read from the asset (the still-water level of its
// metadata, the breaking point and the moment the crest overturns most) and the hero camera presets
// built on them (breakwave-play / breakwave-bench --camera, scripts/contact-sheet.sh).
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <string>

#include "breakwave/asset.hpp"
#include "breakwave/engine/camera.hpp"
#include "breakwave/engine/renderer.hpp"
#include "breakwave/frame_geometry.hpp"

namespace breakwave::engine {

// The stored frame where an outline runs back against the wave's travel the farthest (the
// lip of the plunging crest), and where: x of the lip's tip [m, asset units]. When no
// frame overturns, the frame and x of the highest crest.
struct Overturn {
  uint32_t frame = 0;
  float x = 0.0f;
  float reach = 0.0f;  // [m] how far the outline runs backwards; 0 when nothing overturns
};
Overturn overturn_moment(const Asset& asset);

// The most shoreward x of the outlines' offshore end (the paddle) over the segment
// [m, asset units]: the ocean around the wave starts here.
float offshore_edge(const Asset& asset);

// The highest run-up: the largest x of any outline point over the segment [m, asset
// units] (infinite for an asset without outlines). The ground beyond it is free to shape.
float run_up_edge(const Asset& asset);

// Where the ground profile first rises through the still-water level `still` going
// shorewards [m, asset units]; the profile's last x when it never does.
float shoreline_x(const Asset& asset, float still);

// A wave placed in the world (world units, after world_scale).
struct WaveLandmarks {
  glm::vec3 lo{0.0f}, hi{1.0f};  // bounds of the whole surface
  float still_water_y = 0.0f;
  float break_x = 0.5f;  // where the crest overturns
  float shore_x = 1.0f;  // where the still water meets the beach
  float shore_y = 0.0f;  // the ground's height a little up the beach from shore_x
  float wave_height = 0.1f;
  float run_up_x = 1.0f;  // run_up_edge: the furthest the water reaches up the beach
};

// The landmarks of `asset` played at `world_scale`, whose whole surface (every line, no
// culling) is `whole`.
WaveLandmarks wave_landmarks(const Asset& asset, float world_scale, const FrameGeometry& whole);

// The ground, ocean and still water around the wave (GroundDesc::surroundings on) for
// Renderer::set_ground; `asset` must outlive the call (the profile is a view of it).
GroundDesc world_ground(const Asset& asset, float world_scale, const WaveLandmarks& wave);

enum class HeroView { overview, shore, crest, profile };
std::optional<HeroView> parse_hero_view(const std::string& name);
// "overview|shore|crest|profile"
const char* hero_view_names();

// overview: the whole wave from above the shore side (the tools' opening view);
// shore: standing on the beach, looking out past the breaker to the horizon;
// crest: low, beside the break point, looking along the crest into the curl;
// profile: level with the water beyond the last line, the breaker's cross-section.
OrbitCamera hero_camera(HeroView view, const WaveLandmarks& wave);

}  // namespace breakwave::engine
