// Spray (paper sec. 4): a splash particle of line k whose n/n0 falls below that line's
// threshold (random per line, so neighbouring lines do not spawn alike: no belts) turns into
// several white spray sprites, more the faster it moves. They live a random lifespan and
// follow their source particle through the segment (ids are stable); after that the particle
// is drawn in water colour again until it leaves the splash set.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "breakwave/asset.hpp"
#include "breakwave/frame_geometry.hpp"
#include "breakwave/status.hpp"
#include "breakwave/wave_settings.hpp"

namespace breakwave {

Status validate_spray_settings(const SpraySettings& s);

// Sprites one source particle becomes at this speed: 1 + floor(speed * sprites_per_speed), capped.
uint32_t spray_sprites_for_speed(const SpraySettings& s, float speed);

// Per-line spray state for all lines of an instance. Sized once; allocation-free after.
class SpraySystem {
 public:
  struct Emitter {
    uint32_t id;       // source particle
    uint32_t sprites;  // white sprites while alive
    uint64_t birth_tick;
    uint64_t life_ticks;  // lifespan in sampler ticks
    uint64_t seed;        // per-emitter random bits
    uint32_t particle;    // index of the source in the frame's splash list at the last update
  };

  static Result<SpraySystem> create(const SpraySettings& settings, uint32_t lines,
                                    size_t max_splash, uint64_t seed, double tick_seconds,
                                    double time_scale);

  float threshold(uint32_t line) const { return thresholds_[line]; }
  // Brings line k's emitters up to date with the frame it shows now; `restart` (the line wrapped
  // to the start of the segment) drops them. Returns the sprites emit_line will write.
  uint32_t update_line(uint32_t line, FrameView frame, uint64_t tick, bool restart);
  // Writes line k's sprites (as counted by update_line) for the frame it shows.
  void emit_line(uint32_t line, FrameView frame, uint64_t tick, float z, float scale,
                 SpraySprite* out) const;
  std::span<const Emitter> emitters(uint32_t line) const { return {current(line), counts_[line]}; }
  const SpraySettings& settings() const { return settings_; }

 private:
  SpraySettings settings_;
  uint64_t seed_ = 0;
  double tick_seconds_ = 1.0 / 60, time_scale_ = 1;
  size_t capacity_ = 0;  // emitters per line (max splash particles)
  std::vector<float> thresholds_;
  // [line][2][capacity], sorted by id: each line's current state and the next one (written
  // by update_line, which then flips side_ instead of copying).
  std::vector<Emitter> emitters_;
  std::vector<uint8_t> side_;
  std::vector<uint32_t> counts_;
  // data() + offset, not &v[offset]: with no splash particles (capacity 0) the vector is empty.
  const Emitter* current(uint32_t line) const {
    return emitters_.data() + (2 * size_t(line) + side_[line]) * capacity_;
  }
};

}  // namespace breakwave
