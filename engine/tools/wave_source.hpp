// Where the tools get their frames: a baked asset, or (--synthetic) the engine's small
// procedural asset, played by the runtime's WaveInstance either way.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "breakwave/asset.hpp"
#include "breakwave/frame_geometry.hpp"
#include "breakwave/status.hpp"
#include "breakwave/wave_instance.hpp"

namespace breakwave::tools {

struct SourceOptions {
  std::string asset_path;  // ignored when synthetic
  bool synthetic = false;
  uint32_t lines = 256;
  uint64_t seed = 1;
  float world_scale = 0.0f;  // lambda; 0 = game scale: the breaker kGameWaveHeight high
  // What is played: "flume" (the wave in its own frame) or "coast" (coast_scene.hpp: two
  // waves along a bay and a buoy; open_session makes it).
  std::string scene = "flume";
  // Runtime LOD knobs (LodSettings); 0 = off. The tools' defaults (tool_options.hpp) are
  // on. No thinning distance: the tools' automatic one, which open_session sets from the
  // opening view (WaveSource builds without thinning until then).
  float decimation_tolerance = 0.0f;
  std::optional<float> thinning_distance;
};

// The default world scale makes the asset's wave this high [m]: a game-scale breaker
// (the default beach's 0.126 m wave x 11.9).
inline constexpr float kGameWaveHeight = 1.5f;

class WaveSource {
 public:
  static Result<std::unique_ptr<WaveSource>> open(const SourceOptions& options);

  Status advance(double seconds) { return instance_->advance(seconds); }
  Status build(const View& view, FrameGeometry& out) { return instance_->build(view, out); }
  // Rebuilds the instance with another line count (quality up/down), its edges tapered to
  // still water; time restarts.
  Status set_lines(uint32_t lines);
  uint32_t lines() const { return options_.lines; }
  // Changes the LOD knobs between frames (WaveInstance::set_lod); playback time goes on.
  Status set_lod(float decimation_tolerance, float thinning_distance);
  float decimation_tolerance() const { return options_.decimation_tolerance; }
  // [m]; 0 = off, also while the automatic distance is not resolved yet.
  float thinning_distance() const { return options_.thinning_distance.value_or(0.0f); }
  bool thinning_resolved() const { return options_.thinning_distance.has_value(); }

  const Asset& asset() const { return *asset_; }
  const std::shared_ptr<const Asset>& shared_asset() const { return asset_; }
  // The instance's settings (lines, seed, scale, LOD), for scenes built from the same wave.
  const WaveSettings& settings() const { return instance_->settings(); }
  float world_scale() const { return options_.world_scale; }
  const std::string& description() const { return description_; }

 private:
  WaveSource() = default;
  SourceOptions options_;
  std::shared_ptr<const Asset> asset_;
  WaveInstancePtr instance_;
  std::string description_;
};

}  // namespace breakwave::tools
