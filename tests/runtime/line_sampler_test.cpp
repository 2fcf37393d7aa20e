#include "line_sampler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace breakwave {
namespace {

LineSampler make(uint32_t lines, double ds, uint32_t dk, uint32_t frames = 400, uint32_t T = 1024) {
  LineSamplerSettings s;
  s.lines = lines;
  s.ds = ds;
  s.dk = dk;
  s.frames = frames;
  s.noise.table_length = T;
  s.seed = 3;
  auto r = LineSampler::create(s);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return std::move(r).value();
}

TEST(LineSampler, RoundingErrorIsCarriedNotAccumulated) {
  const double ds = 0.537;
  LineSampler s = make(6, ds, 20);
  // The table the sampler summed (it keeps only the sums): same settings, rows and seed.
  const NoiseTable noise =
      NoiseTable::create(s.settings().noise, s.noise_rows(), s.settings().seed).value();
  std::vector<long double> exact(6, 0.0L);
  for (uint64_t i = 0; i < 1000000; ++i) {
    for (uint32_t k = 0; k < 6; ++k) exact[k] += (long double)ds * noise.value(s.row(k, i), i);
    s.step();
  }
  for (uint32_t k = 0; k < 6; ++k) {
    const long double diff = exact[k] - (long double)s.steps(k);
    EXPECT_GE(diff, -1e-6L) << k;
    EXPECT_LT(diff, 1.0L) << k;
    EXPECT_EQ(s.frame(k), uint32_t(s.steps(k) % 400)) << "s wraps inside the segment";
  }
}

TEST(LineSampler, DkStepsVisitEveryRowAndEqualiseTheMeanRate) {
  const double ds = 0.75;
  const uint32_t lines = 10, dk = 20, T = 256;
  LineSampler s = make(lines, ds, dk, 400, T);
  const uint32_t K = s.noise_rows();
  ASSERT_EQ(K, noise_rows_for(lines, dk));
  ASSERT_EQ(std::gcd(K, dk), 1u);
  std::vector<std::vector<int>> visited(lines, std::vector<int>(K, 0));
  const uint64_t cycle = uint64_t(K) * T;
  for (uint64_t i = 0; i < cycle; ++i) {
    if (i % T == 0)
      for (uint32_t k = 0; k < lines; ++k) ++visited[k][s.row(k, i)];
    s.step();
  }
  for (uint32_t k = 0; k < lines; ++k) {
    for (uint32_t r = 0; r < K; ++r) EXPECT_EQ(visited[k][r], 1) << "line " << k << " row " << r;
    const double rate = (double(s.steps(k)) + s.carry(k)) / double(cycle);
    EXPECT_NEAR(rate, ds, 1e-9 * ds) << "line " << k;
  }
}

// Largest phase spread between lines (whole stored frames) up to each checkpoint.
std::vector<int64_t> sway(uint32_t dk, const std::vector<uint64_t>& checkpoints) {
  LineSampler s = make(8, 0.5, dk);
  std::vector<int64_t> out;
  int64_t worst = 0;
  uint64_t i = 0;
  for (uint64_t cp : checkpoints) {
    for (; i < cp; ++i) {
      s.step();
      if (i % 64 == 0) {
        int64_t lo = s.steps(0), hi = lo;
        for (uint32_t k = 1; k < 8; ++k) {
          lo = std::min(lo, s.steps(k));
          hi = std::max(hi, s.steps(k));
        }
        worst = std::max(worst, hi - lo);
      }
    }
    out.push_back(worst);
  }
  return out;
}

TEST(LineSampler, SwayStaysBoundedWithDkCyclingAndGrowsWithout) {
  const std::vector<uint64_t> cps = {1000000, 3000000, 10000000};
  const std::vector<int64_t> with = sway(20, cps), without = sway(0, cps);
  std::printf(
      "phase spread [stored frames] after 1e6 / 3e6 / 1e7 ticks: dk=20: %lld %lld %lld;"
      " dk=0: %lld %lld %lld\n",
      (long long)with[0], (long long)with[1], (long long)with[2], (long long)without[0],
      (long long)without[1], (long long)without[2]);
  EXPECT_LE(with[2], 2 * with[0] + 2) << "bounded with dk";
  EXPECT_GE(without[2], 5 * without[0]) << "grows without dk";
  EXPECT_GT(without[2], 10 * with[2]);
}

// Exact time: seeking to a tick gives the very state stepping there gives, for both row
// schedules (dk cycling and dk = 0), and the cursor walks the same frames tick by tick.
TEST(LineSampler, SeekingEqualsSteppingBitForBit) {
  for (uint32_t dk : {20u, 0u}) {
    LineSampler stepped = make(40, 0.537, dk, 97, 64);
    LineSampler seeker = make(40, 0.537, dk, 97, 64);
    const uint64_t cycle = uint64_t(stepped.noise_rows()) * 64;
    for (uint64_t target : {uint64_t(1), uint64_t(63), uint64_t(64), uint64_t(1000), cycle - 1,
                            cycle, cycle + 1, 3 * cycle + 17}) {
      while (stepped.tick() < target) stepped.step();
      seeker.set_tick(target);
      for (uint32_t k = 0; k < 40; ++k) {
        ASSERT_EQ(seeker.frame(k), stepped.frame(k))
            << "dk " << dk << " tick " << target << " line " << k;
        ASSERT_EQ(seeker.steps(k), stepped.steps(k));
        ASSERT_EQ(seeker.carry(k), stepped.carry(k));
        ASSERT_EQ(seeker.frame_at(k, target), stepped.frame(k));
      }
    }
    // Back in time and forward again: the same frames.
    seeker.set_tick(5);
    LineSampler fresh = make(40, 0.537, dk, 97, 64);
    fresh.step(5);
    for (uint32_t k = 0; k < 40; ++k) EXPECT_EQ(seeker.frame(k), fresh.frame(k));
    // A cursor from any tick follows frame_at.
    LineSampler::Cursor c = seeker.cursor(7, cycle - 30);
    for (int i = 0; i < 100; ++i, c.next()) ASSERT_EQ(c.frame(), seeker.frame_at(7, c.tick())) << i;
  }
  // Far ticks cost the same as near ones and stay in the segment.
  LineSampler far = make(8, 0.5, 20);
  far.set_tick(kMaxTick);
  for (uint32_t k = 0; k < 8; ++k) EXPECT_LT(far.frame(k), 400u);
  EXPECT_GT(far.steps(0), int64_t(kMaxTick / 4));
}

// Positions past 2^64 units (2^40 frames: a fast rate near the longest time) stay exact, and
// past 2^88 units (whole frames past 2^64) at the fastest rates. After m whole cycles a line is
// at m x U units, U its position after one cycle, so its steps (modulo 2^64), carry and frame
// follow from one cycle's reading with 64-bit products alone.
TEST(LineSampler, PositionsPast64BitsStayExact) {
  constexpr uint32_t F = 397;            // not a power of two: the wrap needs all the bits
  constexpr double kUnits = 16777216.0;  // 2^24 units a frame
  struct Case {
    uint32_t dk;
    double ds, frames_past;  // the position's whole frames must pass frames_past
  };
  for (const Case& t : {Case{20, 1000.5, 0x1p40}, Case{0, 1000.5, 0x1p40}, Case{0, 1e8, 0x1p64}}) {
    LineSampler s = make(8, t.ds, t.dk, F, 64);
    const uint64_t cycle = t.dk ? uint64_t(s.noise_rows()) * 64 : 64;
    s.set_tick(cycle);
    uint64_t whole[8], part[8];  // U = whole x 2^24 + part
    for (uint32_t k = 0; k < 8; ++k)
      whole[k] = uint64_t(s.steps(k)), part[k] = uint64_t(s.carry(k) * kUnits);
    const uint64_t m = kMaxTick / cycle;
    s.set_tick(m * cycle);
    for (uint32_t k = 0; k < 8; ++k) {
      ASSERT_GT(double(m) * double(whole[k]), t.frames_past) << "the position is not far enough";
      const uint64_t low = m * part[k];                            // < 2^40 x 2^24
      EXPECT_EQ(uint64_t(s.steps(k)), m * whole[k] + (low >> 24))  // both modulo 2^64
          << "ds " << t.ds << " dk " << t.dk << " line " << k;
      EXPECT_EQ(s.carry(k), double(low & 0xffffff) / kUnits);
      EXPECT_EQ(s.frame(k), ((m % F) * (whole[k] % F) + (low >> 24)) % F);
      EXPECT_EQ(s.frame_at(k, m * cycle), s.frame(k));
    }
    // The cursor walks there tick by tick (to m x cycle <= kMaxTick, where frame_at stops).
    LineSampler::Cursor c = s.cursor(3, m * cycle - 100);
    for (int i = 0; i <= 100; ++i, c.next()) ASSERT_EQ(c.frame(), s.frame_at(3, c.tick())) << i;
  }
}

TEST(LineSampler, ExtremeRates) {
  LineSampler slow = make(3, 1e-9, 20);
  slow.step(100000);
  for (uint32_t k = 0; k < 3; ++k) EXPECT_EQ(slow.frame(k), 0u);
  LineSampler fast = make(3, 12345.5, 20, 2);  // far beyond a 2-frame segment
  fast.step(1000);
  for (uint32_t k = 0; k < 3; ++k) EXPECT_LT(fast.frame(k), 2u);
  LineSamplerSettings bad;
  bad.ds = -1;
  EXPECT_FALSE(LineSampler::create(bad).ok());
  bad.ds = std::nan("");
  EXPECT_FALSE(LineSampler::create(bad).ok());
  bad = {};
  bad.lines = 0;
  EXPECT_FALSE(LineSampler::create(bad).ok());
}

}  // namespace
}  // namespace breakwave
