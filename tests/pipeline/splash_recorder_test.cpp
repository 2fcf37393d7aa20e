// Splash-candidate selection and the fixed-rate recorder.
#include <gtest/gtest.h>

#include <cmath>

#include "breakwave/bake/pipeline/recorder.hpp"
#include "breakwave/bake/pipeline/splash.hpp"
#include "synthetic.hpp"

namespace breakwave::bake {
namespace {

using testing::add_particle;

TEST(Splash, SelectsFluidOutsideTheBodyBelowTheLimitSortedById) {
  ParticleFrame f;
  f.l0 = 0.02;
  add_particle(f, ParticleType::fluid, 0, 0, 0, 0, 1.0f);     // bulk
  add_particle(f, ParticleType::fluid, 1, 2, 3, 4, 0.5f);     // spray
  add_particle(f, ParticleType::wall, 0, 0, 0, 0, 0.1f);      // wall: never spray
  add_particle(f, ParticleType::fluid, 5, 6, -1, 0, 0.949f);  // just below the limit
  add_particle(f, ParticleType::fluid, 5, 6, 0, 0, 0.95f);    // at it: not below
  add_particle(f, ParticleType::dummy, 0, 0, 0, 0, 0.0f);
  add_particle(f, ParticleType::fluid, 7, 7, 0, 0, 0.3f);  // low n/n0 but in the body: surface
  f.id = {40, 30, 20, 10, 5, 1, 50};                       // solver order need not be id order
  const std::vector<uint8_t> body = {1, 0, 0, 0, 0, 0, 1};

  std::vector<SplashParticle> out;
  ASSERT_TRUE(select_splash(f, {}, body, out).ok());
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0], (SplashParticle{10, 5, 6, 0.949f, -1, 0}));
  EXPECT_EQ(out[1], (SplashParticle{30, 1, 2, 0.5f, 3, 4}));

  SplashSettings strict;
  strict.max_density_ratio = 0.6f;
  ASSERT_TRUE(select_splash(f, strict, body, out).ok());
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].id, 30u);
}

// Airborne only: a particle outside the body that still touches the body or a wall (within
// clearance x l0) is a surface or run-up particle, not spray.
TEST(Splash, LeavesOutWhatTouchesTheBodyOrAWall) {
  ParticleFrame f;
  f.l0 = 0.02;
  add_particle(f, ParticleType::fluid, 0.0f, 0.0f, 0, 0, 1.0f);    // body
  add_particle(f, ParticleType::fluid, 0.0f, 0.025f, 0, 0, 0.4f);  // popped onto the body: 1.25 l0
  add_particle(f, ParticleType::wall, 1.0f, 0.0f, 0, 0, 0.6f);
  add_particle(f, ParticleType::fluid, 1.0f, 0.02f, 0, 0, 0.3f);  // a film on the wall: 1 l0
  add_particle(f, ParticleType::dummy, 2.0f, 0.0f, 0, 0, 0.0f);
  add_particle(f, ParticleType::fluid, 2.0f, 0.029f, 0, 0, 0.3f);  // 1.45 l0 above a dummy
  add_particle(f, ParticleType::fluid, 0.0f, 0.031f, 1, 0, 0.2f);  // 1.55 l0 above the body
  add_particle(f, ParticleType::fluid, 0.5f, 0.5f, 2, 0, 0.1f);    // a lone droplet
  add_particle(f, ParticleType::fluid, 0.5f, 0.51f, 3, 0, 0.1f);  // and its neighbour: not blockers
  f.id = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  const std::vector<uint8_t> body = {1, 0, 0, 0, 0, 0, 0, 0, 0};
  std::vector<SplashParticle> out;
  ASSERT_TRUE(select_splash(f, {}, body, out).ok());
  std::vector<uint32_t> ids;
  for (const SplashParticle& p : out) ids.push_back(p.id);
  EXPECT_EQ(ids, (std::vector<uint32_t>{7, 8, 9}));

  SplashSettings off;
  off.clearance = 0;
  ASSERT_TRUE(select_splash(f, off, body, out).ok());
  EXPECT_EQ(out.size(), 6u);
  off.clearance = -1;
  EXPECT_FALSE(select_splash(f, off, body, out).ok());
  EXPECT_TRUE(out.empty());
  ParticleFrame no_l0 = f;
  no_l0.l0 = 0;
  EXPECT_NE(select_splash(no_l0, {}, body, out).message().find("l0"), std::string::npos);
  EXPECT_TRUE(out.empty());
}

TEST(Splash, BadInput) {
  ParticleFrame f;
  f.l0 = 0.02;
  add_particle(f, ParticleType::fluid, 0, 0, 0, 0, 0.5f);
  add_particle(f, ParticleType::fluid, 1, 0, 0, 0, 0.5f);
  const std::vector<uint8_t> none(2, 0);
  std::vector<SplashParticle> out;
  ParticleFrame nan = f;
  nan.vx[1] = NAN;
  Status s = select_splash(nan, {}, none, out);
  EXPECT_EQ(s.code(), StatusCode::invalid_argument);
  EXPECT_NE(s.message().find("particle 1"), std::string::npos) << s.message();
  EXPECT_TRUE(out.empty());

  ParticleFrame twice = f;
  twice.id[1] = 0;
  EXPECT_NE(select_splash(twice, {}, none, out).message().find("twice"), std::string::npos);

  SplashSettings zero;
  zero.max_density_ratio = 0;
  EXPECT_FALSE(select_splash(f, zero, none, out).ok());
  ParticleFrame ragged = f;
  ragged.density_ratio.pop_back();
  EXPECT_FALSE(select_splash(ragged, {}, none, out).ok());
  const std::vector<uint8_t> short_mask(1, 0);
  EXPECT_NE(select_splash(f, {}, short_mask, out).message().find("mask"), std::string::npos);
}

// The recorder's candidates are the particles its outline left out: a surface row at
// n/n0 0.6 (below the 0.8 limit) is not spray, a particle 3 l0 above it is.
TEST(Recorder, SplashIsWhatTheOutlineLeavesOut) {
  ParticleFrame f;
  f.l0 = 0.02;
  testing::fill_fluid(f, 0, 0.5, 0, 0.2, [](double, double) { return true; });
  for (size_t k = 0; k < f.size(); ++k)
    if (f.y[k] > 0.19f) f.density_ratio[k] = 0.6f;  // the surface row, as MPS has it
  add_particle(f, ParticleType::fluid, 0.25, 0.26, 0, 1, 0.1f);
  Recorder rec;
  ASSERT_TRUE(rec.record(f).ok());
  const RecordedFrame& r = rec.recording().frames.at(0);
  ASSERT_EQ(r.splash.size(), 1u);
  EXPECT_EQ(r.splash[0].id, f.id.back());
  for (const Vec2f& v : r.outline) EXPECT_LT(v.y, 0.22f);  // no spike up to the droplet
}

// A fake simulation: a block of water whose particles drift right; one spray particle.
class DriftingBlock : public ParticleSource {
 public:
  explicit DriftingBlock(double dt) : dt_(dt) {
    frame_.l0 = 0.02;
    testing::fill_fluid(frame_, 0, 0.5, 0, 0.2, [](double, double) { return true; });
    add_particle(frame_, ParticleType::fluid, 0.25, 0.6, 0, 2, 0.3f);
  }
  void step() {
    ++steps_;
    for (float& x : frame_.x) x += 0.001f;
  }
  double time() const override { return static_cast<double>(steps_) * dt_; }
  ParticleFrame& frame() { return frame_; }
  void capture(ParticleFrame& out) const override {
    out = frame_;
    out.time = time();
    out.wavemaker_phase = 2.0 * time();
  }

 private:
  double dt_;
  long long steps_ = 0;
  ParticleFrame frame_;
};

TEST(Recorder, StoresFramesAtTheInterval) {
  RecorderSettings settings;
  settings.start_time = 0.1;
  settings.frame_interval = 1.0 / 120;
  Recorder rec(settings);
  const double dt = 0.0007;
  DriftingBlock sim(dt);
  int stored = 0;
  while (sim.time() < 1.0) {
    sim.step();
    auto r = rec.observe(sim);
    ASSERT_TRUE(r.ok()) << r.status().message();
    stored += r.value();
  }
  // Due times 0.1, 0.1 + 1/120, ... below the last step's time.
  const int expected = static_cast<int>(std::floor((sim.time() - 0.1) * 120)) + 1;
  EXPECT_EQ(stored, expected);
  const Recording& r = rec.recording();
  ASSERT_EQ(r.frames.size(), static_cast<size_t>(expected));
  EXPECT_DOUBLE_EQ(r.l0, 0.02);
  EXPECT_DOUBLE_EQ(r.frame_interval, 1.0 / 120);
  for (size_t k = 0; k < r.frames.size(); ++k) {
    const double due = 0.1 + static_cast<double>(k) / 120;
    EXPECT_GE(r.frames[k].time, due - 1e-9);  // the first step at or after the due time
    EXPECT_LT(r.frames[k].time, due + dt);
    EXPECT_DOUBLE_EQ(r.frames[k].wavemaker_phase, 2.0 * r.frames[k].time);
    EXPECT_FALSE(r.frames[k].outline.empty());
    ASSERT_EQ(r.frames[k].splash.size(), 1u);  // the spray particle, not the bulk
    EXPECT_FLOAT_EQ(r.frames[k].splash[0].speed(), 2.0f);
  }
  EXPECT_TRUE(r.particles.empty());  // raw frames only on request
  // The block drifts right: so does its outline.
  EXPECT_GT(r.frames.back().outline.front().x, r.frames.front().outline.front().x + 0.5f);
}

// Same source, same settings: the same recording, bit for bit (the asset must be reproducible).
TEST(Recorder, IsDeterministic) {
  const auto run = [] {
    RecorderSettings settings;
    settings.frame_interval = 0.02;
    Recorder rec(settings);
    DriftingBlock sim(0.003);
    testing::jitter_fluid(sim.frame(), 0.1, 11);
    for (int k = 0; k < 100; ++k) {
      sim.step();
      EXPECT_TRUE(rec.observe(sim).ok());
    }
    return rec.take();
  };
  const Recording a = run(), b = run();
  ASSERT_EQ(a.frames.size(), b.frames.size());
  ASSERT_GT(a.frames.size(), 10u);
  for (size_t k = 0; k < a.frames.size(); ++k) {
    EXPECT_EQ(a.frames[k].time, b.frames[k].time);
    EXPECT_EQ(a.frames[k].outline, b.frames[k].outline);
    EXPECT_EQ(a.frames[k].splash, b.frames[k].splash);
  }
}

TEST(Recorder, KeepsRawFramesAndStopsWhenFull) {
  RecorderSettings settings;
  settings.frame_interval = 0.01;
  settings.max_frames = 5;
  settings.keep_particles = true;
  Recorder rec(settings);
  DriftingBlock sim(0.001);
  for (int k = 0; k < 200; ++k) {
    sim.step();
    ASSERT_TRUE(rec.observe(sim).ok());
  }
  EXPECT_TRUE(rec.full());
  Recording r = rec.take();
  ASSERT_EQ(r.frames.size(), 5u);
  ASSERT_EQ(r.particles.size(), 5u);
  EXPECT_DOUBLE_EQ(r.particles[2].time, r.frames[2].time);
}

TEST(Recorder, RefusesStepsLongerThanTheInterval) {
  RecorderSettings settings;
  settings.frame_interval = 0.01;
  Recorder rec(settings);
  DriftingBlock sim(0.025);
  sim.step();
  ASSERT_TRUE(rec.observe(sim).ok());  // the first frame sets off the schedule
  sim.step();
  auto r = rec.observe(sim);
  EXPECT_EQ(r.status().code(), StatusCode::invalid_argument);
  EXPECT_NE(r.status().message().find("frame_interval"), std::string::npos) << r.status().message();
  EXPECT_EQ(rec.frame_count(), 1u);
}

TEST(Recorder, ReportsTheFrameThatFailed) {
  RecorderSettings settings;
  Recorder rec(settings);
  ParticleFrame f;
  f.l0 = 0.02;
  add_particle(f, ParticleType::fluid, 0, 0);
  ASSERT_TRUE(rec.record(f).ok());
  f.time = 0.5;
  f.x[0] = INFINITY;
  Status s = rec.record(f);
  EXPECT_EQ(s.code(), StatusCode::invalid_argument);
  EXPECT_NE(s.message().find("frame 1 (t = 0.5"), std::string::npos) << s.message();
  EXPECT_EQ(rec.frame_count(), 1u);

  RecorderSettings no_rate;
  no_rate.frame_interval = 0;
  Recorder bad(no_rate);
  EXPECT_FALSE(bad.record(f).ok());
}

}  // namespace
}  // namespace breakwave::bake
