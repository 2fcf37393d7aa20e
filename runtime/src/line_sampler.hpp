// LineSampler: where each of the n lines is in the loop segment (paper eqs. 8-11).
//
//   s(k, i+1) = s(k, i) + ds(k, i),   ds(k, i) = fd(ds * Noise(row(k, i), i mod T))
//
// i is the integer tick (one sampler step), fd rounds down to a whole stored frame and
// carries the remainder to the next tick, so the long-run rate is exact (the carry is
// bounded by one frame, never accumulated). s wraps inside the segment <sa, sb>, stored as
// frames [0, F). Each time i wraps the noise table (every T ticks) every line moves dk rows
// on: row(k, i) = (k + (i / T) * dk) mod K. K is chosen coprime with dk, so over K passes
// each line visits every row once and all lines share the same mean rate, which keeps the
// phase spread between lines ("sway") bounded.
//
// Exact time: positions are integers in units of 2^-24 stored frame. Because row(k, i) only
// depends on (i / T) dk, every line walks the same cycle of K x T table entries (row 0, dk,
// 2 dk, ... mod K), starting at its own place in it; with dk = 0 each line cycles its own row.
// create() stores the cycle's cumulative sum, rounded once per entry from an exact running
// sum (so any partial sum is within one unit of ds * sum Noise, and a whole cycle is exact),
// and a line's position at tick i is cycles * cycle_total + cumulative[rest] - cumulative[start]:
// O(1) per line for any tick, and integer sums, so seeking and stepping agree bit for bit.
// fd and the carry of eq. (11) are the integer and fractional parts of that position.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "breakwave/status.hpp"
#include "noise.hpp"

namespace breakwave {

struct LineSamplerSettings {
  uint32_t lines = 256;
  uint32_t frames = 1;  // F: stored frames in the loop segment
  double ds = 0.5;      // base rate: stored frames per tick (>= 0)
  uint32_t dk = 20;     // rows the lines move on each time t wraps the table; 0 = never
  NoiseSettings noise;
  uint64_t seed = 1;
};

constexpr uint32_t kMaxNoiseRows = 4096;
// The position unit: 2^-24 of a stored frame.
constexpr int kPositionBits = 24;
// The largest tick a sampler accepts (about 53 years at 60 ticks/s).
constexpr uint64_t kMaxTick = uint64_t(1) << 40;

// The smallest K >= clamp(lines, 16, kMaxNoiseRows) with gcd(K, dk) == 1 (any K when dk == 0).
uint32_t noise_rows_for(uint32_t lines, uint32_t dk);

class LineSampler {
 public:
  // Fails when ds x K x T is too large for the 63-bit cumulative sums (far beyond any real
  // rate: at K = 4096, T = 65536 ds may reach 3000 frames per tick).
  static Result<LineSampler> create(const LineSamplerSettings& settings);

  // Moves every line to tick `tick` (<= kMaxTick) in O(lines). Allocation-free.
  void set_tick(uint64_t tick);
  void step(uint64_t ticks = 1) { set_tick(tick_ + ticks); }

  uint64_t tick() const { return tick_; }
  uint32_t lines() const { return uint32_t(frame_.size()); }
  // The stored frame line k shows now, in [0, F).
  uint32_t frame(uint32_t k) const { return frame_[k]; }
  std::span<const uint32_t> frames() const { return frame_; }
  // The stored frame line k shows at any tick, O(1).
  uint32_t frame_at(uint32_t k, uint64_t tick) const;
  // Whole frames line k has moved since tick 0 (unwrapped), and the carried remainder in
  // [0, 1): steps + carry is ds * sum Noise to within 2^-24 frame.
  int64_t steps(uint32_t k) const;
  double carry(uint32_t k) const;
  // The noise row line k reads at tick i.
  uint32_t row(uint32_t k, uint64_t i) const;
  uint32_t noise_rows() const { return rows_; }
  uint32_t noise_columns() const { return columns_; }
  const LineSamplerSettings& settings() const { return settings_; }

  // Line k's frames tick by tick from a start tick, O(1) a tick (no division).
  class Cursor {
   public:
    uint32_t frame() const { return frame_; }
    uint64_t tick() const { return tick_; }
    void next();

   private:
    friend class LineSampler;
    const LineSampler* s_ = nullptr;
    uint64_t index_ = 0;  // place in the line's cycle, [0, cycle)
    uint64_t units_ = 0;  // position within the current frame [2^-24 frame]
    uint64_t tick_ = 0;
    uint32_t frame_ = 0;
    const uint64_t* cum_ = nullptr;
  };
  Cursor cursor(uint32_t k, uint64_t tick) const;

 private:
  // A position in units of 2^-24 frame, unwrapped: hi x 2^64 + lo (it passes 2^64 units,
  // 2^40 frames, only for huge ds; two 64-bit halves, as MSVC has no 128-bit integer).
  struct Position {
    uint64_t hi = 0, lo = 0;
  };
  // Line k's position at tick i.
  Position position(uint32_t k, uint64_t i) const;
  uint32_t frame_of(Position position) const;

  LineSamplerSettings settings_;
  uint32_t rows_ = 0, columns_ = 0;
  uint64_t cycle_ = 0;  // entries in a line's cycle: K x T (dk != 0) or T (dk == 0)
  // Cumulative sums [2^-24 frame]: one cycle of cycle_ + 1 entries (dk != 0), or one per
  // row (dk == 0), back to back.
  std::vector<uint64_t> cum_;
  std::vector<uint64_t> begin_;  // per line: where its cycle starts in cum_
  std::vector<uint64_t> start_;  // per line: its place in the cycle at tick 0
  uint64_t tick_ = 0;
  std::vector<uint32_t> frame_;
};

}  // namespace breakwave
