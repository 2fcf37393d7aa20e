// The per-line playback position, eqs. (8)-(11) of the seed paper, with exact rate keeping.
#include "line_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace breakwave {

uint32_t noise_rows_for(uint32_t lines, uint32_t dk) {
  // At most ~4096 rows (16 MB of table at T = 1024): lines further apart than that reuse rows,
  // which is invisible at 4096 x line_spacing apart.
  uint32_t k = std::clamp<uint32_t>(lines, 16, kMaxNoiseRows);
  if (dk == 0) return k;
  while (std::gcd(k, dk) != 1) ++k;
  return k;
}

Result<LineSampler> LineSampler::create(const LineSamplerSettings& s) {
  if (s.lines < 1) return Status(StatusCode::invalid_argument, "lines must be at least 1");
  if (s.frames < 1) return Status(StatusCode::invalid_argument, "the loop segment has no frames");
  if (!(s.ds >= 0) || !std::isfinite(s.ds) || s.ds > 1e9)
    return Status(StatusCode::invalid_argument, "ds must be a finite number in [0, 1e9] frames per tick");
  Result<NoiseTable> noise = NoiseTable::create(s.noise, noise_rows_for(s.lines, s.dk), s.seed);
  if (!noise) return noise.status();
  try {
    LineSampler out;
    out.settings_ = s;
    out.noise_ = std::move(noise).value();
    out.frame_.assign(s.lines, 0);
    out.steps_.assign(s.lines, 0);
    out.carry_.assign(s.lines, 0.0);
    return out;
  } catch (const std::bad_alloc&) {
    return Status(StatusCode::out_of_memory, "out of memory creating the line sampler");
  }
}

uint32_t LineSampler::row(uint32_t k, uint64_t i) const {
  const uint64_t K = noise_.rows();
  const uint64_t cycle = i / noise_.columns();
  // (k + cycle * dk) mod K without overflow for any tick count.
  return uint32_t((k % K + (cycle % K) * (settings_.dk % K)) % K);
}

void LineSampler::step() {
  const uint32_t T = noise_.columns(), K = noise_.rows();
  const uint32_t column = uint32_t(tick_ % T);
  const uint32_t first_row = row(0, tick_);
  const double ds = settings_.ds, correction = noise_.mean_correction();
  const uint64_t F = settings_.frames;
  const float* table = noise_.values().data();
  uint32_t r = first_row;
  for (size_t k = 0; k < frame_.size(); ++k) {
    const double exact = ds * (double(table[size_t(r) * T + column]) + correction) + carry_[k];
    const double whole = std::floor(exact);  // fd: round to a stored frame ...
    carry_[k] = exact - whole;               // ... and carry the rest (eq. 11)
    const uint64_t step = uint64_t(whole);
    steps_[k] += int64_t(step);
    frame_[k] = uint32_t((frame_[k] + step % F) % F);
    if (++r == K) r = 0;
  }
  ++tick_;
}

}  // namespace breakwave
