#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "spray.hpp"
#include "synthetic_asset.hpp"

namespace breakwave {
namespace {

constexpr double kTick = 1.0 / 60;

SpraySystem make(const SpraySettings& s, uint32_t lines = 16, size_t max_splash = 256, double time_scale = 1) {
  auto r = SpraySystem::create(s, lines, max_splash, 42, kTick, time_scale);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return std::move(r).value();
}

TEST(Spray, MoreSpritesTheFasterTheSourceMoves) {
  SpraySettings s;
  uint32_t prev = 0;
  for (float v = 0; v < 10; v += 0.25f) {
    const uint32_t n = spray_sprites_for_speed(s, v);
    EXPECT_GE(n, prev);
    EXPECT_GE(n, 1u);
    EXPECT_LE(n, s.max_sprites_per_particle);
    prev = n;
  }
  EXPECT_GT(spray_sprites_for_speed(s, 4.0f), spray_sprites_for_speed(s, 0.1f));
  // Through the system: particles of rising speed, all below every threshold.
  std::vector<SplashParticle> splash;
  for (uint32_t i = 0; i < 20; ++i) splash.push_back({i, 1.0f, 1.0f, 0.1f, 0.2f * float(i)});
  SpraySystem sys = make(s);
  const uint32_t total = sys.update_line(0, FrameView{{}, splash}, 0, false);
  const auto em = sys.emitters(0);
  ASSERT_EQ(em.size(), 20u);
  uint32_t sum = 0;
  for (size_t i = 0; i < em.size(); ++i) {
    if (i) {
      EXPECT_GE(em[i].sprites, em[i - 1].sprites);
    }
    sum += em[i].sprites;
  }
  EXPECT_EQ(total, sum);
  EXPECT_GT(em.back().sprites, em.front().sprites);
}

TEST(Spray, LifespansWithinRangeThenWaterColourAgain) {
  SpraySettings s;
  s.lifespan_min = 0.5f;
  s.lifespan_max = 1.0f;
  const double time_scale = 2.0;  // world_scale 4
  SpraySystem sys = make(s, 16, 256, time_scale);
  std::vector<SplashParticle> splash;
  for (uint32_t i = 0; i < 200; ++i) splash.push_back({i, 0.01f * float(i), 1.0f, 0.1f, 1.0f});
  const FrameView frame{{}, splash};
  double lo = 1e9, hi = 0;
  for (uint32_t k = 0; k < 16; ++k) {
    sys.update_line(k, frame, 1000, false);
    for (const auto& e : sys.emitters(k)) {
      lo = std::min(lo, double(e.life_ticks));
      hi = std::max(hi, double(e.life_ticks));
    }
  }
  EXPECT_GE(lo, std::floor(0.5 * time_scale / kTick));
  EXPECT_LE(hi, std::ceil(1.0 * time_scale / kTick));
  EXPECT_GT(hi - lo, 0.5 * (1.0 - 0.5) * time_scale / kTick) << "lifespans are random, not one value";
  // Long after the longest lifespan every source is drawn once, in water colour.
  const uint64_t late = 1000 + uint64_t(std::ceil(1.0 * time_scale / kTick)) + 1;
  const uint32_t n = sys.update_line(3, frame, late, false);
  ASSERT_EQ(n, 200u);
  std::vector<SpraySprite> out(n);
  sys.emit_line(3, frame, late, 0.5f, 1.0f, out.data());
  for (const SpraySprite& sp : out) {
    EXPECT_EQ(sp.r, s.water_colour[0]);
    EXPECT_EQ(sp.a, s.water_colour[3]);
  }
}

TEST(Spray, SpritesFollowTheirSourceParticle) {
  SpraySettings s;
  SpraySystem sys = make(s);
  std::vector<SplashParticle> a = {{7, 1.0f, 1.0f, 0.1f, 2.0f}}, b = {{7, 1.3f, 1.1f, 0.1f, 2.0f}};
  sys.update_line(0, FrameView{{}, a}, 0, false);
  const uint32_t n = sys.update_line(0, FrameView{{}, b}, 5, false);
  ASSERT_GT(n, 1u);
  EXPECT_EQ(sys.emitters(0)[0].birth_tick, 0u) << "same id: same emitter";
  std::vector<SpraySprite> out(n);
  sys.emit_line(0, FrameView{{}, b}, 5, 0.2f, 1.0f, out.data());
  for (const SpraySprite& sp : out) {
    EXPECT_NEAR(sp.x, 1.3f, 2 * s.spread);
    EXPECT_NEAR(sp.y, 1.1f, 2 * s.spread);
    EXPECT_EQ(sp.r, s.spray_colour[0]);
  }
}

// Mean Pearson correlation of the white-spray pattern (frame x particle) of neighbouring lines
// that play the same frames: 1 would mean belts of identical spray along the crest.
double neighbour_correlation(const SpraySettings& s) {
  auto asset = testing::make_synthetic_asset();
  SpraySystem sys = make(s, 16, asset->max_splash_particles());
  std::vector<std::vector<float>> pattern(16);
  for (uint32_t f = 0; f < asset->frame_count(); ++f) {
    const uint64_t tick = 2 * f;
    for (uint32_t k = 0; k < 16; ++k) {
      sys.update_line(k, asset->frame(f), tick, false);
      const auto em = sys.emitters(k);
      size_t e = 0;
      for (const SplashParticle& p : asset->frame(f).splash) {
        while (e < em.size() && em[e].id < p.id) ++e;
        const bool white = e < em.size() && em[e].id == p.id && tick - em[e].birth_tick < em[e].life_ticks;
        pattern[k].push_back(white ? 1.0f : 0.0f);
      }
    }
  }
  double total = 0;
  for (uint32_t k = 0; k + 1 < 16; ++k) {
    const auto &x = pattern[k], &y = pattern[k + 1];
    double mx = 0, my = 0;
    for (size_t i = 0; i < x.size(); ++i) { mx += x[i]; my += y[i]; }
    mx /= double(x.size()); my /= double(y.size());
    double sxy = 0, sxx = 0, syy = 0;
    for (size_t i = 0; i < x.size(); ++i) {
      sxy += (x[i] - mx) * (y[i] - my); sxx += (x[i] - mx) * (x[i] - mx); syy += (y[i] - my) * (y[i] - my);
    }
    total += sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 1.0;
  }
  return total / 15;
}

TEST(Spray, NeighbouringLinesDoNotSpawnAlike) {
  SpraySettings same;
  same.threshold_min = same.threshold_max = 0.87f;
  same.lifespan_min = same.lifespan_max = 0.8f;
  const double r_default = neighbour_correlation(SpraySettings{}), r_same = neighbour_correlation(same);
  std::printf("spawn-pattern correlation of neighbouring lines: random thresholds and lifespans %.3f, "
              "one threshold and lifespan %.3f\n", r_default, r_same);
  EXPECT_GT(r_same, 0.99) << "the measure sees belts when lines are alike";
  // "Not the same": clearly below the identical-lines value. Lines of an instance also play
  // different frames (their phases differ), which lowers it further; this isolates the
  // per-line threshold and lifespan draws.
  EXPECT_LT(r_default, 0.9);
}

TEST(Spray, RestartDropsEmittersAndBadSettingsAreRefused) {
  SpraySystem sys = make(SpraySettings{});
  std::vector<SplashParticle> a = {{1, 0, 0, 0.1f, 1}, {2, 0, 0, 0.1f, 1}};
  sys.update_line(0, FrameView{{}, a}, 0, false);
  sys.update_line(0, FrameView{{}, a}, 100, true);
  EXPECT_EQ(sys.emitters(0)[0].birth_tick, 100u);
  SpraySettings bad;
  bad.threshold_min = 1.0f;
  bad.threshold_max = 0.5f;
  EXPECT_FALSE(SpraySystem::create(bad, 4, 10, 1, kTick, 1).ok());
  bad = {};
  bad.max_sprites_per_particle = 0;
  EXPECT_FALSE(SpraySystem::create(bad, 4, 10, 1, kTick, 1).ok());
}

}  // namespace
}  // namespace breakwave
