// Spray (paper sec. 4, made stateless): what a line throws is a function of the line's
// playback history, so the sprites of a frame depend on (asset, settings, time) only.
//
// Sources: at create, each stored frame's splash candidates that a breaker throws: moving at
// least min_speed and at least min_clearance particle spacings above the ground (the lip, the
// jet and the bore's front, not the run-up film on the sand; the bake keeps only airborne
// candidates, outside the water body).
// Births: line k has its own n/n0 threshold (uniform in [threshold_min, threshold_max], from the
// seed). A source is born on line k when the line reaches a stored frame in which the source's
// n/n0 is below the threshold while it was not in the stored frame before (it has just left
// the water). It becomes 1 + floor(speed * sprites_per_speed) sprites (capped), each with its
// own random lifespan, size, opacity, start offset (over one line spacing along z, so lines
// leave no rows) and velocity kick (in x, y and z), hashed from (seed, line, particle, tick).
// Flight: from then on a sprite flies alone, ballistic from the source's velocity with linear
// drag, until its lifespan ends or it falls back below the still water (and its birth height).
// A build looks back over each built line's last history_ticks() ticks (the longest lifespan,
// or less when every source's sprites are back in the water sooner), so the cost is bounded by
// settings, not by how long the wave has run. Each line keeps a record of the ticks in that
// window that passed stored frames with sources, stepped by the sampler's O(1) cursor only over
// the ticks since the line's last build (walked afresh when the record does not reach: a first
// build, a seek, a line not built for a window). The record is a function of (line, tick), so
// the spray stays independent of build history. The births visit only the sources still young
// enough to have a sprite in the air (Source::max_age), so what they skip would have given no
// sprite.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "breakwave/asset.hpp"
#include "breakwave/frame_geometry.hpp"
#include "breakwave/status.hpp"
#include "breakwave/wave_settings.hpp"
#include "line_sampler.hpp"

namespace breakwave {

Status validate_spray_settings(const SpraySettings& s);

// Sprites one source particle becomes at this speed: 1 + floor(speed * sprites_per_speed), capped.
uint32_t spray_sprites_for_speed(const SpraySettings& s, float speed);
// [s] asset time: past this age every sprite of a source at height y [m] moving up at vy
// [m/s] is back in the water (below its start and still_water), or dead by its lifespan.
float sprite_max_age(const SpraySettings& s, float y, float vy, float still_water);

// The longest window a build looks back [ticks]: the longest lifespan at this pace (time_scale
// playback seconds per asset second, tick_seconds per tick). history_ticks() is at most this.
uint32_t spray_window_ticks(const SpraySettings& s, double time_scale, double tick_seconds);
// Bytes a line's record of passings and its hash take (SpraySystem: 4 a tick of the window, the
// head's tick, frame and slot, the line's hash), at most.
constexpr uint64_t spray_record_bytes(uint64_t window_ticks) { return 4 * window_ticks + 24; }

// The most stored frames a line may pass in one tick that still give births (a faster line
// skips the births of the rest: it shows them too briefly to matter).
constexpr uint32_t kMaxBirthFramesPerTick = 8;
// The longest lifespan [s] asset time: the history a build walks is bounded by it.
constexpr float kMaxSprayLifespan = 10.0f;

// The spray budget of a build (SpraySettings::max_sprites). The walks may simulate up to
// kSprayOverbook x max_sprites sprites in all, so a cap the frame does not reach changes
// nothing while no line throws more than its slot: each built line keeps up to
// max(max_sprites / lines built, min(kSprayOverbook x max_sprites / lines built,
// kSprayRoomySlot)). Below kSpraySlot a line only a share of the lines emit, spread evenly
// along the crest whatever the view (line k emits when frac(k x golden ratio) < share), each
// with kSpraySlot sprites and throwing over 1 / share line spacings; lines that do not emit
// cost nothing, so the cost follows the cap. When the lines threw more than max_sprites, the
// plan keeps an even, dithered share of every line's sprites (spray_keep).
constexpr uint32_t kSpraySlot = 8;
constexpr uint32_t kSprayOverbook = 8;
constexpr uint32_t kSprayRoomySlot = 64;
struct SprayBudget {
  double share = 1;   // of the lines that emit
  uint32_t slot = 0;  // sprites each emitting line may keep
  static SprayBudget of(uint32_t max_sprites, uint32_t lines_built);
  bool emits(uint32_t line) const;
};
// Sprites the build's scratch holds for `lines` lines: every budget's slots.
size_t spray_scratch_sprites(uint32_t max_sprites, uint32_t lines);
// Of `total` sprites thrown, lines before this one `before` and this line `count`, how many
// this line keeps so that the build keeps max_sprites in all, evenly (cumulative rounding).
uint32_t spray_keep(uint64_t before, uint32_t count, uint64_t total, uint32_t max_sprites);

class SpraySystem {
 public:
  // A thrown-spray source in one stored frame that is born there on the lines whose threshold
  // lies in (density_ratio, previous_density_ratio] (asset units).
  struct Source {
    uint32_t id;
    float x, y, vx, vy;
    float density_ratio;
    float previous_density_ratio;  // the same particle in the stored frame before; +inf if absent
    uint32_t sprites;              // spray_sprites_for_speed of its speed
    // [s] asset time: no sprite of this source is alive at an older age (a conservative bound
    // of its flight above the water, at most lifespan_max), so older births are not visited.
    float max_age;
  };

  struct Placement {
    double tick_seconds = 1.0 / 60;  // playback seconds per sampler tick
    double time_scale = 1;           // playback seconds per asset second (sqrt(world_scale))
    float line_spacing = 0.02f;      // [m] asset units
  };

  static Result<SpraySystem> create(const SpraySettings& settings, const Asset& asset,
                                    uint32_t lines, uint64_t seed, const Placement& placement);

  float threshold(uint32_t line) const { return thresholds_[line]; }
  std::span<const Source> sources(uint32_t frame) const {
    return {sources_.data() + first_[frame], first_[frame + 1] - first_[frame]};
  }
  // Ticks of history a build looks back: the longest flight of any source's sprites (at most
  // the longest lifespan).
  uint32_t history_ticks() const { return history_ticks_; }
  // The sprites line k shows at `tick` (what emit_line writes without a capacity).
  uint32_t count_line(const LineSampler& sampler, uint32_t line, uint64_t tick);
  // Writes line k's sprites at `tick`, oldest birth first, world units: lengths x scale, z from
  // the line's place `z`, starting anywhere over `across` line spacings. Stops at `capacity`
  // (the births too, so a small capacity costs little); returns how many it wrote. Brings line
  // k's record up to `tick`: calls for different lines may run on different threads.
  uint32_t emit_line(const LineSampler& sampler, uint32_t line, uint64_t tick, float z, float scale,
                     float across, SpraySprite* out, uint32_t capacity);
  const SpraySettings& settings() const { return settings_; }

 private:
  // Calls visit(sprite state) for every live sprite of line k at `tick`, in a fixed order, until
  // visit returns false.
  template <class Visit>
  void for_each_sprite(const LineSampler& sampler, uint32_t line, uint64_t tick, float across,
                       Visit&& visit);
  // Brings line k's record of passings up to `tick` (see the top of this file).
  void record(const LineSampler& sampler, uint32_t line, uint64_t tick);

  // Ballistic flight with linear drag c, v' = -g - c v, after `age` seconds [asset time], for
  // every sprite born at the same tick: the velocity decays by `decay`, a start velocity v
  // carries it v x reach, gravity pulls it y_fall down and vy_drop off its vertical speed.
  struct Flight {
    float age, decay, reach, y_fall, vy_drop;
  };
  static Flight flight(float age, float drag);

  SpraySettings settings_;
  Placement placement_;
  uint64_t seed_ = 0;
  float floor_y_ = 0;  // still-water level [m] asset units
  uint32_t history_ticks_ = 0;
  std::vector<float> thresholds_;    // per line
  std::vector<uint64_t> line_hash_;  // per line: detail::hash64_prefix(seed, line)
  std::vector<Source> sources_;      // all frames, back to back
  std::vector<uint32_t> first_;      // frame f: sources_[first_[f] .. first_[f + 1])
  std::vector<Flight> flights_;      // at ages 0 .. history_ticks_ - 1 ticks
  std::vector<uint8_t> empty_run_;  // frames f, f - 1, ... without sources (round the loop, <= 255)
  // Each line's record: tick i of line k at passings_[k x history_ticks_ + i mod history_ticks_],
  // (the last stored frame it passed << 4 | how many, up to kMaxBirthFramesPerTick) when that
  // gives births, else 0, for the ticks after the window's start up to head_tick_[k], when the
  // line was at stored frame head_frame_[k] (in slot head_slot_[k]: no division a build);
  // head_tick_[k] is kNoRecord before the line's first record.
  static constexpr uint64_t kNoRecord = UINT64_MAX;
  std::vector<uint32_t> passings_;
  std::vector<uint64_t> head_tick_;
  std::vector<uint32_t> head_frame_, head_slot_;
};

}  // namespace breakwave
