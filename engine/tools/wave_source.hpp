// Where the tools get their frames: a baked asset played by the runtime's WaveInstance,
// or (--synthetic) the engine's procedural stand-in, behind one small interface.
#pragma once

#include <cstdint>
#include <memory>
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
  float world_scale = 1.0f;
};

class WaveSource {
 public:
  static Result<std::unique_ptr<WaveSource>> open(const SourceOptions& options);
  ~WaveSource();

  Status advance(double seconds);
  Status build(const View& view, FrameGeometry& out);
  // Rebuilds the instance with another line count (quality up/down); time restarts.
  Status set_lines(uint32_t lines);
  uint32_t lines() const { return options_.lines; }

  const std::vector<Vec2f>& ground_profile() const { return ground_; }
  float world_scale() const { return options_.world_scale; }
  const std::string& description() const { return description_; }

 private:
  WaveSource();
  struct Playback;  // the runtime instance
  SourceOptions options_;
  std::shared_ptr<const Asset> asset_;
  std::unique_ptr<Playback> playback_;
  std::vector<Vec2f> ground_;
  std::string description_;
  double time_ = 0;  // synthetic playback clock [s]
};

}  // namespace breakwave::tools
