// The set-up breakwave-play and breakwave-bench share: open the wave source, frame the
// whole wave, resolve the default LOD from the opening view, choose the hero camera
// (--camera and its overrides), seek to --time, and place the ground, the ocean and the
// sky around the wave in a renderer. With --scene coast the session plays the coast scene
// (coast_scene.hpp) made from the same wave instead, framed whole.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>

#include "breakwave/engine/camera.hpp"
#include "breakwave/engine/hero_views.hpp"
#include "breakwave/engine/renderer.hpp"
#include "breakwave/frame_geometry.hpp"
#include "breakwave/status.hpp"
#include "coast_scene.hpp"
#include "wave_source.hpp"

namespace breakwave::tools {

struct ViewOptions {
  std::string camera = "overview";  // a hero view (engine::hero_view_names())
  std::optional<float> yaw, pitch, distance;
  std::string target;  // "X,Y,Z" [m] world, or empty: the preset's
  std::string time;    // playback start [s], "overturn", or empty: 0
};

// Registers --camera, --yaw, --pitch, --distance, --target and --time.
void add_view_options(CLI::App& app, ViewOptions& options);

struct Session {
  std::unique_ptr<WaveSource> wave;
  std::unique_ptr<CoastScene> coast;  // --scene coast: played instead of `wave`
  FrameGeometry geometry;             // what build() made; scratch for the caller's frames
  engine::WaveLandmarks landmarks;    // world units
  engine::OrbitCamera camera;         // the chosen view
  double start_time = 0.0;            // [s] playback time after open
  bool empty = false;                 // no surface in the first frame
};

// Opens the source and does all of the above; errors name the option at fault.
Result<std::unique_ptr<Session>> open_session(const SourceOptions& source, const ViewOptions& view);

// Advances playback by `seconds`: the wave, or the coast scene's waves and buoy.
Status advance(Session& session, double seconds);

// Builds what `view` sees into session.geometry (the coast scene: both waves and the buoy).
Status build(Session& session, const View& view);

// The LOD knobs of the wave and of the coast scene's waves (WaveSource::set_lod).
Status set_lod(Session& session, float decimation_tolerance, float thinning_distance);

// After a change of the wave's lines: measures the whole wave again, keeping the
// camera, and makes the coast scene anew from it at the coast's playback time.
Status reframe(Session& session);

// The ground, ocean and still water of the session's wave, for Renderer::set_ground
// (without surroundings: the ground under the slab only). The coast scene has no ground
// or ocean (the renderer's are straight, along the flume's z), only its still water and
// wave height for the water's shading.
Status place_world(engine::Renderer& renderer, const Session& session, bool surroundings = true);

// Advances `seconds` of playback in steps the runtime accepts (at most 600 s each).
Status seek(WaveSource& wave, double seconds);

// The playback time [s] at which the asset's crest overturns most (all lines start on
// the segment's first frame and keep near the real-time pace).
double overturn_time(const WaveSource& wave);

}  // namespace breakwave::tools
