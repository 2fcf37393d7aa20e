// The per-line playback position, eqs. (8)-(11) of the seed paper, with exact rate keeping
// and O(1) access to any tick (see line_sampler.hpp).
#include "line_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace breakwave {

namespace {

constexpr uint64_t kUnitsPerFrame = uint64_t(1) << kPositionBits;
constexpr uint64_t kUnitMask = kUnitsPerFrame - 1;

// The full 128-bit product a x b, from four 32 x 32-bit products.
void multiply(uint64_t a, uint64_t b, uint64_t& hi, uint64_t& lo) {
  const uint64_t a0 = a & 0xffffffffu, a1 = a >> 32, b0 = b & 0xffffffffu, b1 = b >> 32;
  const uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
  const uint64_t middle = (p00 >> 32) + (p01 & 0xffffffffu) + (p10 & 0xffffffffu);  // < 3 x 2^32
  lo = (middle << 32) | (p00 & 0xffffffffu);
  hi = p11 + (p01 >> 32) + (p10 >> 32) + (middle >> 32);
}

// (hi x 2^64 + lo) mod m for a 32-bit m, 32 bits at a time (each step's value < m x 2^32).
uint32_t remainder(uint64_t hi, uint64_t lo, uint32_t m) {
  if (hi == 0) return uint32_t(lo % m);  // every position below 2^88 units: one division
  uint64_t r = hi % m;
  r = ((r << 32) | (lo >> 32)) % m;
  return uint32_t(((r << 32) | (lo & 0xffffffffu)) % m);
}

// Whole frames of a position: the position >> kPositionBits, as (hi, lo) halves.
uint64_t frames_hi(uint64_t hi) { return hi >> kPositionBits; }
uint64_t frames_lo(uint64_t hi, uint64_t lo) {
  return (hi << (64 - kPositionBits)) | (lo >> kPositionBits);
}

}  // namespace

uint32_t noise_rows_for(uint32_t lines, uint32_t dk) {
  // At most ~4096 rows (32 MB of cumulative sums at T = 1024): lines further apart than that
  // reuse rows, which is invisible at 4096 x line_spacing apart.
  uint32_t k = std::clamp<uint32_t>(lines, 16, kMaxNoiseRows);
  if (dk == 0) return k;
  while (std::gcd(k, dk) != 1) ++k;
  return k;
}

Result<LineSampler> LineSampler::create(const LineSamplerSettings& s) {
  if (s.lines < 1) return Status(StatusCode::invalid_argument, "lines must be at least 1");
  if (s.frames < 1) return Status(StatusCode::invalid_argument, "the loop segment has no frames");
  if (!(s.ds >= 0) || !std::isfinite(s.ds) || s.ds > 1e9)
    return Status(StatusCode::invalid_argument,
                  "ds must be a finite number in [0, 1e9] frames per tick");
  const uint32_t K = noise_rows_for(s.lines, s.dk);
  Result<NoiseTable> noise = NoiseTable::create(s.noise, K, s.seed);
  if (!noise) return noise.status();
  const NoiseTable& table = noise.value();
  const uint32_t T = table.columns();
  const uint64_t cycle = s.dk == 0 ? T : uint64_t(K) * T;
  // The largest cumulative sum must stay below 2^62 units (positions add two of them).
  const double largest =
      s.ds * (1.0 + double(s.noise.amplitude) + 1e-6) * double(cycle) * double(kUnitsPerFrame);
  if (!(largest < 0x1p62))
    return Status(StatusCode::invalid_argument,
                  "ds x noise table size is too large for the sampler's position sums (ds " +
                      std::to_string(s.ds) + " frames per tick, " + std::to_string(cycle) +
                      " table entries a cycle)");
  try {
    LineSampler out;
    out.settings_ = s;
    out.rows_ = K;
    out.columns_ = T;
    out.cycle_ = cycle;
    // fd with a carry (eq. 11), applied to the table once: each entry is rounded to whole
    // units and the rest carried to the next, so every partial sum is within half a unit.
    const auto accumulate = [&](uint32_t row, double& rest, uint64_t& sum) {
      for (uint32_t t = 0; t < T; ++t) {
        const double exact = s.ds * table.value(row, t) * double(kUnitsPerFrame) + rest;
        const double whole = std::floor(exact);
        rest = exact - whole;
        sum += uint64_t(whole);
        out.cum_.push_back(sum);
      }
    };
    out.begin_.resize(s.lines);
    out.start_.resize(s.lines);
    if (s.dk == 0) {  // each line cycles its own row
      out.cum_.reserve(size_t(K) * (T + 1));
      for (uint32_t r = 0; r < K; ++r) {
        double rest = 0;
        uint64_t sum = 0;
        out.cum_.push_back(0);
        accumulate(r, rest, sum);
      }
      for (uint32_t k = 0; k < s.lines; ++k) {
        out.begin_[k] = uint64_t(k % K) * (T + 1);
        out.start_[k] = 0;
      }
    } else {  // one cycle: rows 0, dk, 2 dk, ... (mod K), each for T ticks
      out.cum_.reserve(size_t(cycle) + 1);
      out.cum_.push_back(0);
      std::vector<uint32_t> place(K);  // where row r comes in the cycle
      double rest = 0;
      uint64_t sum = 0;
      for (uint32_t j = 0; j < K; ++j) {
        const uint32_t r = uint32_t(uint64_t(j) * s.dk % K);
        place[r] = j;
        accumulate(r, rest, sum);
      }
      for (uint32_t k = 0; k < s.lines; ++k) {
        out.begin_[k] = 0;
        out.start_[k] = uint64_t(place[k % K]) * T;
      }
    }
    out.frame_.assign(s.lines, 0);
    return out;
  } catch (const std::bad_alloc&) {
    return Status(StatusCode::out_of_memory, "out of memory creating the line sampler");
  }
}

uint32_t LineSampler::row(uint32_t k, uint64_t i) const {
  const uint64_t K = rows_;
  const uint64_t cycle = i / columns_;
  // (k + cycle * dk) mod K without overflow for any tick count.
  return uint32_t((k % K + (cycle % K) * (settings_.dk % K)) % K);
}

LineSampler::Position LineSampler::position(uint32_t k, uint64_t i) const {
  const uint64_t* cum = cum_.data() + begin_[k];
  const uint64_t n = start_[k] + i;  // no overflow: start < 2^28 entries, i <= 2^40
  const uint64_t cycles = n / cycle_, rest = n % cycle_;
  // cycles x cum[cycle] + cum[rest] - cum[start] in 128 bits (the sum is never negative).
  Position p;
  multiply(cycles, cum[cycle_], p.hi, p.lo);
  p.lo += cum[rest];
  p.hi += p.lo < cum[rest];  // carry
  const uint64_t start = cum[start_[k]];
  p.hi -= p.lo < start;  // borrow
  p.lo -= start;
  return p;
}

uint32_t LineSampler::frame_of(Position p) const {
  // (p >> kPositionBits) mod F: whole frames, wrapped into the segment.
  return remainder(frames_hi(p.hi), frames_lo(p.hi, p.lo), settings_.frames);
}

void LineSampler::set_tick(uint64_t tick) {
  tick_ = std::min(tick, kMaxTick);
  for (uint32_t k = 0; k < frame_.size(); ++k) frame_[k] = frame_of(position(k, tick_));
}

uint32_t LineSampler::frame_at(uint32_t k, uint64_t tick) const {
  return frame_of(position(k, std::min(tick, kMaxTick)));
}

int64_t LineSampler::steps(uint32_t k) const {
  const Position p = position(k, tick_);
  return int64_t(frames_lo(p.hi, p.lo));  // whole frames, the low 64 bits of them
}

double LineSampler::carry(uint32_t k) const {
  return double(position(k, tick_).lo & kUnitMask) / double(kUnitsPerFrame);
}

LineSampler::Cursor LineSampler::cursor(uint32_t k, uint64_t tick) const {
  Cursor c;
  tick = std::min(tick, kMaxTick);
  const Position p = position(k, tick);
  c.s_ = this;
  c.cum_ = cum_.data() + begin_[k];
  c.index_ = (start_[k] + tick) % cycle_;
  c.units_ = p.lo & kUnitMask;
  c.tick_ = tick;
  c.frame_ = frame_of(p);
  return c;
}

void LineSampler::Cursor::next() {
  units_ += cum_[index_ + 1] - cum_[index_];
  if (++index_ == s_->cycle_) index_ = 0;
  ++tick_;
  if (units_ >= kUnitsPerFrame) {
    // A tick passes a frame or a few: a compare instead of two 64-bit divisions (the spray
    // steps a line's cursor through the ticks its record lacks, a whole window after a seek).
    const uint64_t F = s_->settings_.frames, whole = units_ >> kPositionBits;
    const uint64_t frame = whole < F ? frame_ + whole : frame_ + whole % F;
    frame_ = uint32_t(frame >= F ? frame - F : frame);
    units_ &= kUnitMask;
  }
}

}  // namespace breakwave
