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

// The smallest K >= clamp(lines, 16, kMaxNoiseRows) with gcd(K, dk) == 1 (any K when dk == 0).
uint32_t noise_rows_for(uint32_t lines, uint32_t dk);

class LineSampler {
 public:
  static Result<LineSampler> create(const LineSamplerSettings& settings);

  // One tick for every line. Allocation-free.
  void step();
  void step(uint64_t ticks) {
    for (uint64_t i = 0; i < ticks; ++i) step();
  }

  uint64_t tick() const { return tick_; }
  uint32_t lines() const { return uint32_t(frame_.size()); }
  // The stored frame line k shows now, in [0, F).
  uint32_t frame(uint32_t k) const { return frame_[k]; }
  std::span<const uint32_t> frames() const { return frame_; }
  // Whole frames line k has moved since the start (unwrapped), and the carried remainder:
  // steps + carry is the exact sum of ds * Noise.
  int64_t steps(uint32_t k) const { return steps_[k]; }
  double carry(uint32_t k) const { return carry_[k]; }
  // The noise row line k reads at tick i.
  uint32_t row(uint32_t k, uint64_t i) const;
  const NoiseTable& noise() const { return noise_; }
  const LineSamplerSettings& settings() const { return settings_; }

 private:
  LineSamplerSettings settings_;
  NoiseTable noise_;
  uint64_t tick_ = 0;
  std::vector<uint32_t> frame_;
  std::vector<int64_t> steps_;
  std::vector<double> carry_;
};

}  // namespace breakwave
