// Spray (spray.hpp): thrown-spray sources, births at per-line thresholds, several sprites per
// source with random lifespans, ballistic flight with drag, and the belt defect measured on
// a wave instance's output.
#include "spray.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <vector>

#include "belt_measure.hpp"
#include "breakwave/wave_instance.hpp"
#include "instance_helpers.hpp"
#include "line_sampler.hpp"
#include "synthetic_asset.hpp"

namespace breakwave {
namespace {

constexpr double kTick = 1.0 / 60;

// A flat-bottomed flume (ground at y = 0, still water at 0.3 m) whose every frame holds `splash`.
std::shared_ptr<const Asset> flume(std::vector<SplashParticle> splash, uint32_t frames = 60) {
  AssetData d;
  d.meta.particle_spacing = 0.01;
  d.meta.frame_interval = 1.0 / 60;
  d.meta.domain_max = {4, 1};
  d.meta.still_water_level = 0.3;
  d.meta.loop_end = frames;  // the stored frames are the loop [0, frames)
  d.ground_profile = {{0, 0}, {4, 0}};
  d.frames.resize(frames);
  for (AssetFrame& f : d.frames) {
    f.outline = {{0, 0.3f}, {4, 0.3f}};
    f.splash = splash;
  }
  return Asset::from_data(std::move(d)).value();
}

struct Rig {
  LineSampler sampler;
  SpraySystem spray;
};

Rig make_rig(const Asset& asset, const SpraySettings& s, uint32_t lines = 16) {
  LineSamplerSettings ls;
  ls.lines = lines;
  ls.frames = uint32_t(asset.frame_count());
  ls.ds = 1.0;  // one stored frame a tick
  ls.noise.amplitude = 0;
  auto sampler = LineSampler::create(ls);
  EXPECT_TRUE(sampler.ok());
  SpraySystem::Placement p;
  p.tick_seconds = kTick;
  auto spray = SpraySystem::create(s, asset, lines, 42, p);
  EXPECT_TRUE(spray.ok()) << spray.status().message();
  return {std::move(sampler).value(), std::move(spray).value()};
}

std::vector<SpraySprite> sprites(Rig& r, uint32_t line, uint64_t tick) {
  std::vector<SpraySprite> out(r.spray.count_line(r.sampler, line, tick));
  r.spray.emit_line(r.sampler, line, tick, 0.0f, 1.0f, 1.0f, out.data(), uint32_t(out.size()));
  return out;
}

// A droplet that appears in frame 10 (absent before): born on the line that reaches frame 10.
std::shared_ptr<const Asset> one_droplet(float density, float vx, float vy, uint32_t frames = 40) {
  AssetData d = flume({}, frames)->data();
  for (uint32_t f = 10; f < frames; ++f)
    d.frames[f].splash = {{7, 1.0f + 0.01f * float(f - 10), 0.5f, density, vx, vy}};
  return Asset::from_data(std::move(d)).value();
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
  // Through the system: a slow and a fast droplet, born at frame 10 (tick 10 at ds = 1).
  const auto a = one_droplet(0.1f, 0.6f, 0.0f), b = one_droplet(0.1f, 4.0f, 0.0f);
  Rig slow = make_rig(*a, s, 1), fast = make_rig(*b, s, 1);
  EXPECT_EQ(slow.spray.count_line(slow.sampler, 0, 10), spray_sprites_for_speed(s, 0.6f));
  EXPECT_EQ(fast.spray.count_line(fast.sampler, 0, 10), spray_sprites_for_speed(s, 4.0f));
  EXPECT_EQ(slow.spray.count_line(slow.sampler, 0, 9), 0u) << "not born yet";
}

TEST(Spray, OnlyThrownSpraySourcesNotFilmOrDrips) {
  // From frame 10 on: one thrown droplet, one slow drip, one fast particle on the sand (run-up
  // film), and one that stays below every threshold from frame 0 (never leaves the water there).
  AssetData d = flume({{4, 3.0f, 0.5f, 0.1f, 2.0f, 1.0f}}, 40)->data();
  for (uint32_t f = 10; f < 40; ++f)
    d.frames[f].splash = {{1, 1.0f, 0.5f, 0.5f, 2.0f, 1.0f},
                          {2, 1.5f, 0.5f, 0.5f, 0.1f, 0.0f},
                          {3, 2.0f, 0.005f, 0.5f, 2.0f, 0.0f},
                          {4, 3.0f, 0.5f, 0.1f, 2.0f, 1.0f}};
  auto a = Asset::from_data(std::move(d)).value();
  Rig r = make_rig(*a, SpraySettings{});
  ASSERT_EQ(r.spray.sources(10).size(), 1u);
  EXPECT_EQ(r.spray.sources(10)[0].id, 1u);
  EXPECT_EQ(r.spray.sources(11).size(), 0u) << "born once, when it leaves the water";
}

TEST(Spray, PerLineThresholdsDecide) {
  SpraySettings s;
  s.threshold_min = 0.5f;
  s.threshold_max = 0.9f;
  auto a = one_droplet(0.7f, 1.0f, 1.0f);
  Rig r = make_rig(*a, s, 64);
  int born = 0, not_born = 0;
  for (uint32_t k = 0; k < 64; ++k) {
    const uint32_t n = r.spray.count_line(r.sampler, k, 12);  // all lines reach frame 10 at tick 10
    if (r.spray.threshold(k) > 0.7f) {
      EXPECT_GT(n, 0u) << "line " << k << " threshold " << r.spray.threshold(k);
      ++born;
    } else {
      EXPECT_EQ(n, 0u) << "line " << k << " threshold " << r.spray.threshold(k);
      ++not_born;
    }
  }
  EXPECT_GT(born, 8);
  EXPECT_GT(not_born, 8);
}

TEST(Spray, SpritesFlyBallisticallyWithDragAndDieByLifespan) {
  SpraySettings s;
  s.spread_speed = 0;
  s.spread = 0;
  s.drag = 1.0f;
  s.lifespan_min = 0.3f;
  s.lifespan_max = 0.6f;
  auto a = one_droplet(0.1f, 2.0f, 3.0f);
  Rig r = make_rig(*a, s, 1);
  // ds = 1 and no noise: line 0 reaches frame 10 at tick 10.
  ASSERT_EQ(r.sampler.frame_at(0, 10), 10u);
  const std::vector<SpraySprite> at_birth = sprites(r, 0, 10), later = sprites(r, 0, 25);
  ASSERT_EQ(at_birth.size(), spray_sprites_for_speed(s, std::hypot(2.0f, 3.0f)));
  const float t = 15 * float(kTick), e = (1 - std::exp(-t)) / 1.0f;
  for (const SpraySprite& sp : later) {
    // Flies on its own from where the source was born (x = 1.0), not with the source.
    EXPECT_NEAR(sp.x, 1.0f + 2.0f * e, 1e-4f);
    EXPECT_NEAR(sp.y, 0.5f + (3.0f + 9.81f) * e - 9.81f * t, 1e-4f);
    EXPECT_NEAR(sp.vx, 2.0f * std::exp(-t), 1e-4f);
    EXPECT_LT(sp.vy, 3.0f);
    EXPECT_NEAR(std::fabs(sp.z), 0.0f, 0.5f * 0.02f + 1e-6f) << "starts within the line's spacing";
  }
  EXPECT_LE(later.size(), at_birth.size());
  // Lifespans are random in [0.3, 0.6] s: some die before others, all are gone after 0.6 s.
  size_t alive_mid = sprites(r, 0, 10 + 27).size();
  EXPECT_LT(alive_mid, at_birth.size());
  EXPECT_EQ(sprites(r, 0, 10 + 37).size(), 0u);
  // Sizes and opacities vary.
  float smin = 1e9f, smax = 0, amin = 1e9f, amax = 0;
  for (const SpraySprite& sp : at_birth)
    smin = std::min(smin, sp.size), smax = std::max(smax, sp.size), amin = std::min(amin, sp.a),
    amax = std::max(amax, sp.a);
  EXPECT_GT(smax, smin * 1.1f);
  EXPECT_GT(amax, amin * 1.05f);
}

// The walk skips births whose sprites are all back in the water (Source::max_age): a sprite
// must still show on every tick it is in the air, and the bound must be close to the flight.
TEST(Spray, SpritesShowUntilTheyFallBackIntoTheWater) {
  for (const float drag : {0.0f, 1.0f}) {
    for (const float vy : {-1.0f, 0.0f, 1.0f, 3.0f}) {
      SpraySettings s;
      s.spread_speed = 0;  // every sprite of the droplet flies the same flight
      s.spread = 0;
      s.drag = drag;
      s.lifespan_min = s.lifespan_max = 1.5f;
      // Born at frame 10 at y = 0.5 (still water 0.3), and again one loop (120 ticks) later.
      auto a = one_droplet(0.1f, 1.0f, vy, 120);
      Rig r = make_rig(*a, s, 1);
      const auto height = [&](double t) {  // v' = -g - c v from (0.5, vy), in double
        if (drag == 0) return 0.5 + vy * t - 0.5 * 9.81 * t * t;
        const double reach = (1 - std::exp(-drag * t)) / drag;
        return 0.5 + vy * reach - 9.81 * (t - reach) / drag;
      };
      double last_airborne = 0;
      for (uint32_t age = 0; age < 90; ++age) {
        const double t = age * kTick, h = height(t);
        const size_t n = sprites(r, 0, 10 + age).size();
        if (std::fabs(h - 0.3) < 1e-4) continue;  // float and double may disagree here
        EXPECT_EQ(n > 0, h > 0.3) << "drag " << drag << " vy " << vy << " age " << t;
        if (h > 0.3) last_airborne = t;
      }
      const float bound = sprite_max_age(s, 0.5f, vy, 0.3f);
      EXPECT_GE(bound, last_airborne) << "drag " << drag << " vy " << vy;
      EXPECT_LE(bound, last_airborne * 1.01 + kTick + 3e-3) << "drag " << drag << " vy " << vy;
    }
  }
  // A kick can only lengthen the flight bound; lifespans cap it.
  SpraySettings s;
  EXPECT_GE(sprite_max_age(s, 0.5f, 1.0f, 0.3f),
            sprite_max_age(SpraySettings{.spread_speed = 0}, 0.5f, 1.0f, 0.3f));
  EXPECT_EQ(sprite_max_age(s, 5.0f, 10.0f, 0.3f), s.lifespan_max);
}

TEST(Spray, BadSettingsAreRefused) {
  auto a = flume({});
  SpraySystem::Placement p;
  SpraySettings bad;
  bad.threshold_min = 1.0f;
  bad.threshold_max = 0.5f;
  EXPECT_FALSE(SpraySystem::create(bad, *a, 4, 1, p).ok());
  bad = {};
  bad.max_sprites_per_particle = 0;
  EXPECT_FALSE(SpraySystem::create(bad, *a, 4, 1, p).ok());
  bad = {};
  bad.lifespan_max = 11;  // beyond the history a build may walk
  EXPECT_FALSE(SpraySystem::create(bad, *a, 4, 1, p).ok());
  bad = {};
  bad.drag = -1;
  EXPECT_FALSE(SpraySystem::create(bad, *a, 4, 1, p).ok());
}

WaveSettings belt_settings() {
  WaveSettings s = default_wave_settings();
  s.lines = 32;
  return s;
}

TEST(Spray, NoBeltsAcrossTheLines) {
  testing::expect_no_belts(testing::make_synthetic_asset(), "synthetic asset", 1000);
}

TEST(Spray, TheBeltMeasureSeesCopiedLines) {
  // Every line plays the same frames (no noise), with one threshold and one lifespan and no
  // kicks: the lines throw copies, which measure A must see.
  WaveSettings s = belt_settings();
  s.noise.amplitude = 0;
  s.spray.threshold_min = s.spray.threshold_max = 0.87f;
  s.spray.lifespan_min = s.spray.lifespan_max = 0.8f;
  s.spray.spread = s.spray.spread_speed = 0;
  s.spray.max_sprites_per_particle = 1;
  const testing::BeltMeasures m = testing::measure_belts(testing::make_synthetic_asset(), s, 60);
  std::printf("belt measures with copied lines: slab correlation %.3f, z coherence %.3f\n",
              m.slab_correlation, m.z_coherence);
  EXPECT_GT(m.slab_correlation, 0.6);
}

// SpraySettings::max_sprites: a budget that holds, still shows spray when it is smaller than
// the line count, costs what it shows, and stays a function of (asset, settings, time).
WaveSettings capped(uint32_t max_sprites, uint32_t lines = 64) {
  WaveSettings s = default_wave_settings();
  s.lines = lines;
  s.spray.max_sprites = max_sprites;
  return s;
}

// Sprites of frames 1 .. frames (every 10th built) and the distinct lines they came from (by
// their start z, within half a line spacing of the line's z for an uncapped build).
struct CapRun {
  size_t most = 0, frames_with_spray = 0;
  std::vector<std::vector<SpraySprite>> sprites;
};
CapRun run_capped(const WaveSettings& settings, int frames = 300) {
  auto w = testing::make_instance(testing::make_synthetic_asset(), settings);
  CapRun r;
  FrameGeometry g;
  for (int f = 1; f <= frames; ++f) {
    EXPECT_TRUE(w->advance(kTick).ok());
    if (f % 10) continue;
    EXPECT_TRUE(w->build(View{}, g).ok());
    r.most = std::max(r.most, g.sprites.size());
    r.frames_with_spray += !g.sprites.empty();
    r.sprites.push_back(g.sprites);
  }
  return r;
}

TEST(SprayCap, TheCapHoldsAndASmallCapStillShowsSpray) {
  const CapRun full = run_capped(capped(1u << 20));
  ASSERT_GT(full.most, 500u) << "the synthetic asset must throw more than the caps below";
  for (const uint32_t cap : {0u, 10u, 40u, 63u, 200u, 511u, 1000u}) {
    const CapRun r = run_capped(capped(cap));
    EXPECT_LE(r.most, cap) << "cap " << cap;
    if (cap == 0) {
      EXPECT_EQ(r.frames_with_spray, 0u);
      continue;
    }
    // Below 8 sprites a line, a share of the 64 lines still throws: spray in most frames that
    // have it uncapped, and from lines spread along the crest, not only the first ones.
    EXPECT_GE(r.frames_with_spray, full.frames_with_spray * 3 / 4) << "cap " << cap;
    float z_min = INFINITY, z_max = -INFINITY;
    for (const auto& frame : r.sprites)
      for (const SpraySprite& sp : frame)
        z_min = std::min(z_min, sp.z), z_max = std::max(z_max, sp.z);
    EXPECT_GT(z_max - z_min, 0.5f * 63 * 0.02f) << "cap " << cap;
    if (cap >= 200) {
      EXPECT_GT(r.most, cap / 2) << "a cap above a few lines' worth is used";
    }
  }
}

TEST(SprayCap, ACapTheFramesDoNotReachChangesNothing) {
  // 256 lines, one sprite a source: a cap a little over the busiest frame is fewer sprites a
  // line than a burst throws, but each line has room for 64 (kSprayOverbook), so nothing is cut.
  const auto settings = [](uint32_t cap) {
    WaveSettings s = capped(cap, 256);
    s.spray.max_sprites_per_particle = 1;
    return s;
  };
  const CapRun full = run_capped(settings(1u << 20));
  // (Keeping only the fair share, cap / 256 = 18 a line, cuts bursts here: that rule fails this
  // test at frame 26.)
  const uint32_t cap = uint32_t(full.most * 9 / 8);
  ASSERT_GT(full.most, 256u);
  ASSERT_LT(cap / 256, kSprayRoomySlot / 2) << "the cap must be tight per line for this test";
  const CapRun r = run_capped(settings(cap));
  ASSERT_EQ(r.sprites.size(), full.sprites.size());
  for (size_t f = 0; f < full.sprites.size(); ++f) {
    ASSERT_EQ(r.sprites[f].size(), full.sprites[f].size()) << "frame " << f;
    for (size_t i = 0; i < full.sprites[f].size(); ++i)
      ASSERT_EQ(0, std::memcmp(&r.sprites[f][i], &full.sprites[f][i], sizeof(SpraySprite)));
  }
}

TEST(SprayCap, OverTheCapEveryLineKeepsAnEvenShare) {
  // Cumulative rounding: the shares sum to the cap exactly and differ from count x cap / total
  // by less than one sprite.
  const std::vector<uint32_t> counts{0, 7, 30, 1, 0, 12, 50, 3};
  uint64_t total = 0;
  for (uint32_t c : counts) total += c;
  for (const uint32_t cap : {0u, 1u, 5u, 40u, 102u, 103u, 500u}) {
    uint64_t before = 0, kept = 0;
    for (uint32_t c : counts) {
      const uint32_t k = spray_keep(before, c, total, cap);
      EXPECT_LE(k, c);
      if (cap < total) {
        EXPECT_NEAR(double(k), double(c) * cap / double(total), 1.0);
      }
      before += c, kept += k;
    }
    EXPECT_EQ(kept, std::min<uint64_t>(cap, total)) << "cap " << cap;
  }
}

TEST(SprayCap, OnlyTheLinesThatEmitCostAndTheyAreSpreadEvenly) {
  for (const uint32_t lines : {64u, 256u, 4096u}) {
    for (const uint32_t cap : {0u, 1u, 50u, 300u, 2000u}) {
      const SprayBudget b = SprayBudget::of(cap, lines);
      uint32_t emitting = 0, longest_gap = 0, gap = 0;
      for (uint32_t k = 0; k < lines; ++k) {
        if (b.emits(k)) {
          ++emitting, gap = 0;
        } else {
          longest_gap = std::max(longest_gap, ++gap);
        }
      }
      const uint32_t fair = cap / lines, roomy = kSprayOverbook * cap / lines;
      if (roomy >= kSpraySlot) {
        EXPECT_EQ(emitting, lines);
        EXPECT_EQ(b.slot, std::max(fair, std::min(roomy, kSprayRoomySlot)));
        EXPECT_LE(size_t(lines) * b.slot, spray_scratch_sprites(cap, lines));
        continue;
      }
      // The work: about kSprayOverbook x cap / kSpraySlot walks, each stopped at its slot.
      const double expected = double(kSprayOverbook) * cap / kSpraySlot;
      EXPECT_NEAR(double(emitting), expected, 3 + 0.05 * expected) << lines << " " << cap;
      EXPECT_EQ(b.slot, kSpraySlot);
      if (emitting > 4) {
        EXPECT_LT(longest_gap, 3 * lines / emitting) << lines << " " << cap;
      }
    }
  }
  // A walk stops at its capacity.
  SpraySettings s;
  s.max_sprites_per_particle = 8;
  s.sprites_per_speed = 10;
  auto a = one_droplet(0.1f, 3.0f, 1.0f);
  Rig r = make_rig(*a, s, 1);
  ASSERT_GE(r.spray.count_line(r.sampler, 0, 12), 8u);
  std::vector<SpraySprite> out(8);
  EXPECT_EQ(r.spray.emit_line(r.sampler, 0, 12, 0, 1, 1, out.data(), 3), 3u);
}

// Each line's record of passings (spray.hpp) only spares the walk over its window: whatever a
// system was asked before, and in whatever order, a line's sprites at a tick are bit for bit
// those of a system never asked before. The ticks run forward one by one (with the sampler
// there: its frame is used), then jump by less than, exactly and more than the window, go
// back, repeat, and are asked with the sampler elsewhere.
TEST(SprayRecord, WhatALineWasAskedBeforeChangesNothing) {
  const auto asset = testing::make_synthetic_asset();
  constexpr uint32_t kLines = 6;
  LineSamplerSettings ls;
  ls.lines = kLines;
  ls.frames = uint32_t(asset->frame_count());
  ls.ds = 1.7;  // frames a tick, fBm-jittered: ticks pass 1, 2 or 3 frames
  ls.noise.amplitude = 0.5f;
  LineSampler sampler = LineSampler::create(ls).value();
  SpraySystem::Placement p;
  p.tick_seconds = kTick;
  const SpraySystem pristine = SpraySystem::create(SpraySettings{}, *asset, kLines, 7, p).value();
  SpraySystem used = pristine;
  const uint64_t H = pristine.history_ticks();
  ASSERT_GT(H, 4u);
  std::vector<uint64_t> ticks;
  for (uint64_t t = 1; t <= 3 * H; ++t) ticks.push_back(t);
  for (uint64_t step : {H - 1, H, H + 1, uint64_t(2), 5 * H, uint64_t(1)})
    ticks.push_back(ticks.back() + step);
  for (uint64_t t : {H / 2, H / 2, 2 * H, uint64_t(1), 7 * H}) ticks.push_back(t);
  std::vector<SpraySprite> got(1 << 14), want(1 << 14);
  int shown = 0;
  for (size_t i = 0; i < ticks.size(); ++i) {
    const uint64_t t = ticks[i];
    sampler.set_tick(i % 5 == 4 ? t + 3 : t);  // now and then the sampler is elsewhere
    for (uint32_t k = 0; k < kLines; ++k) {
      SpraySystem fresh = pristine;
      const uint32_t n = used.emit_line(sampler, k, t, 0, 1, 1, got.data(), uint32_t(got.size()));
      ASSERT_EQ(n, fresh.emit_line(sampler, k, t, 0, 1, 1, want.data(), uint32_t(want.size())))
          << "tick " << t << " line " << k;
      ASSERT_LT(n, got.size());
      EXPECT_EQ(std::memcmp(got.data(), want.data(), n * sizeof(SpraySprite)), 0)
          << "tick " << t << " line " << k;
      shown += n > 0;
    }
  }
  EXPECT_GT(shown, int(ticks.size()));  // the comparison means something only with sprites
}

TEST(SprayCap, ACappedBuildIsTheSameWhateverTheCadenceAndThreads) {
  const auto hashes = [](int cadence, int how) {
    auto w = testing::make_instance(testing::make_synthetic_asset(), capped(40));
    std::vector<uint64_t> out;
    FrameGeometry g;
    for (int f = 1; f <= 240; ++f) {
      EXPECT_TRUE(w->advance(kTick).ok());
      if (f % cadence) continue;
      if (how == 2) {
        testing::build_with_jobs(*w, View{}, g);
      } else {
        EXPECT_TRUE((how == 0 ? w->build(View{}, g) : w->build_parallel(View{}, g, 3)).ok());
      }
      if (f % 12 == 0) out.push_back(testing::geometry_hash(g));
    }
    return out;
  };
  const std::vector<uint64_t> serial = hashes(1, 0);
  EXPECT_EQ(serial, hashes(4, 0)) << "cadence 4";
  EXPECT_EQ(serial, hashes(3, 1)) << "cadence 3, three threads";
  EXPECT_EQ(serial, hashes(2, 2)) << "cadence 2, the job interface";
}

}  // namespace
}  // namespace breakwave
