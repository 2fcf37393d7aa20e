// Recorder: stores frames at a fixed interval from any particle source, reducing each one
// at once to its outline and splash candidates (so a long bake does not hold every
// particle of every frame).
#pragma once

#include <cstddef>
#include <utility>

#include "breakwave/bake/particle_frame.hpp"
#include "breakwave/bake/pipeline/outline.hpp"
#include "breakwave/bake/pipeline/recording.hpp"
#include "breakwave/bake/pipeline/splash.hpp"
#include "breakwave/status.hpp"

namespace breakwave::bake {

// What a simulation exposes to the recorder. The MPS solver is adapted with a few lines:
// time() returns its clock, capture() copies its particle arrays into `out`.
class ParticleSource {
 public:
  virtual ~ParticleSource() = default;
  virtual double time() const = 0;                     // simulated time of the current state [s]
  virtual void capture(ParticleFrame& out) const = 0;  // fill every field of `out` (reuse its capacity)
};

struct RecorderSettings {
  double start_time = 0;              // spin-up: no frame before this time [s]
  double frame_interval = 1.0 / 120;  // frame k is due at start_time + k * frame_interval [s]
  size_t max_frames = 0;              // stop recording after this many (0: no limit)
  bool keep_particles = false;        // also keep raw frames (~25 bytes per particle per frame)
  OutlineSettings outline;
  SplashSettings splash;
};

class Recorder {
 public:
  explicit Recorder(RecorderSettings settings = {});

  // Call after every solver step. Takes a frame when the source's time has reached the next
  // due time (the first step at or after it; the frame keeps that step's own time). Returns
  // true when a frame was stored. Fails, storing nothing, when the settings are invalid, a
  // step jumped over a whole frame (time step > frame_interval: the stored rate would not
  // be uniform), or the frame cannot be reduced; the message names the frame and time.
  Result<bool> observe(const ParticleSource& source);

  // Stores `frame` now, whatever its time (for sources that sample themselves).
  Status record(const ParticleFrame& frame);

  const RecorderSettings& settings() const { return settings_; }
  size_t frame_count() const { return recording_.frames.size(); }
  bool full() const { return settings_.max_frames && frame_count() >= settings_.max_frames; }
  const Recording& recording() const { return recording_; }
  Recording take() { return std::move(recording_); }

 private:
  Status validate_settings() const;
  double due_time(long long k) const { return settings_.start_time + static_cast<double>(k) * settings_.frame_interval; }

  RecorderSettings settings_;
  OutlineExtractor outlines_;
  ParticleFrame scratch_;
  Recording recording_;
  long long next_ = 0;  // index of the next due frame time (integer: no drifting sum)
};

}  // namespace breakwave::bake
