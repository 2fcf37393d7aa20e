// Loop finder on synthetic periodic outline sequences, and the profile sampling it uses.
#include "breakwave/bake/pipeline/loop_finder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "breakwave/bake/pipeline/outline_profile.hpp"

namespace breakwave::bake {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInterval = 1.0 / 120;

// A progressive wave eta(x, t) = h + a(t) sin(k x - omega t) + a2 sin(k x / 2 - omega t / 2),
// sampled as an outline every 1 cm over 3 m; a(t) ramps up over the first `ramp` seconds.
std::vector<Vec2f> wave_outline(double t, double period, double a2, double ramp) {
  const double omega = 2 * kPi / period, k = 2 * kPi / 1.5;
  const double a = 0.05 * (ramp > 0 ? 1 - std::exp(-t / ramp) : 1.0);
  std::vector<Vec2f> line;
  for (int i = 0; i <= 300; ++i) {
    const double x = 0.01 * i;
    const double y = 0.3 + a * std::sin(k * x - omega * t) + a2 * std::sin(0.5 * (k * x - omega * t));
    line.push_back({static_cast<float>(x), static_cast<float>(y)});
  }
  return line;
}

std::vector<RecordedFrame> wave_recording(double period, double seconds, double a2, double ramp) {
  std::vector<RecordedFrame> frames;
  for (int f = 0; f * kInterval <= seconds; ++f) {
    const double t = f * kInterval;
    frames.push_back({t, 2 * kPi * t / period, wave_outline(t, period, a2, ramp), {}});
  }
  return frames;
}

// With a whole number of frames per period, the loop is exactly k periods long and seamless.
TEST(LoopFinder, FindsThePeriodWithTheWavemakerPhase) {
  const double period = 1.5;  // 180 frames
  const auto frames = wave_recording(period, 8, 0, 0);
  LoopSettings s;
  s.period = period;
  s.min_periods = 2;
  auto loop = find_loop(frames, kInterval, s);
  ASSERT_TRUE(loop.ok()) << loop.status().message();
  const uint32_t len = loop->end - loop->start;
  EXPECT_EQ(len % 180, 0u) << "segment of " << len << " frames";
  EXPECT_GE(len, 360u);
  EXPECT_LT(loop->seam_error_rms, 1e-5);
  EXPECT_GT(loop->frame_motion_rms, 1e-3);  // the wave moves ~ a omega dt per frame
  EXPECT_NEAR(loop->wave_height, 0.1, 0.01);
  EXPECT_GT(loop->candidates, 0u);
}

// The outline repeats only every two wavemaker periods (a subharmonic): a one-period
// loop would jump, so the finder must pick two periods although the phase matches at one.
TEST(LoopFinder, OutlineDistanceRejectsPhaseOnlyMatches) {
  const double period = 1.2;  // 144 frames
  const auto frames = wave_recording(period, 8, 0.02, 0);
  LoopSettings s;
  s.period = period;
  s.min_periods = 1;
  s.max_periods = 2.5;
  auto loop = find_loop(frames, kInterval, s);
  ASSERT_TRUE(loop.ok()) << loop.status().message();
  EXPECT_EQ(loop->end - loop->start, 288u);
  EXPECT_LT(loop->seam_error_rms, 1e-5);
}

// A period that is not a whole number of frames: the loop is the nearest whole number of
// frames to k periods, with a seam error below one frame of motion.
TEST(LoopFinder, FractionalFramesPerPeriod) {
  const double period = 1.2345;  // 148.14 frames
  const auto frames = wave_recording(period, 9, 0, 0);
  LoopSettings s;
  s.period = period;
  s.min_periods = 2;
  s.max_periods = 4;
  auto loop = find_loop(frames, kInterval, s);
  ASSERT_TRUE(loop.ok()) << loop.status().message();
  const double periods = (loop->end - loop->start) * kInterval / period;
  EXPECT_NEAR(periods, std::round(periods), 0.5 / 148.14 + 1e-9);
  EXPECT_LT(loop->seam_error_rms, 0.5 * loop->frame_motion_rms);
  EXPECT_LE(std::abs(loop->phase_error), s.phase_tolerance);
}

// The ramp-up makes early frames unlike late ones; the best loop lies where it has settled.
TEST(LoopFinder, AvoidsTheRampUp) {
  const double period = 1.5;
  const auto frames = wave_recording(period, 10, 0, 1.0);
  LoopSettings s;
  s.period = period;
  auto loop = find_loop(frames, kInterval, s);
  ASSERT_TRUE(loop.ok()) << loop.status().message();
  EXPECT_GT(loop->start * kInterval, 3.0);
}

// No wavemaker: the period is found from the outlines alone.
TEST(LoopFinder, FindsThePeriodWithoutPhase) {
  const double period = 137 * kInterval;
  auto frames = wave_recording(period, 6, 0, 0);
  for (auto& f : frames) f.wavemaker_phase = 0;
  LoopSettings s;
  s.min_frames = 100;
  s.max_frames = 200;
  auto loop = find_loop(frames, kInterval, s);
  ASSERT_TRUE(loop.ok()) << loop.status().message();
  EXPECT_EQ(loop->end - loop->start, 137u);
}

TEST(LoopFinder, RefusesWhatCannotLoop) {
  const auto frames = wave_recording(1.5, 2, 0, 0);  // 1.33 periods
  LoopSettings s;
  s.period = 1.5;
  auto short_rec = find_loop(frames, kInterval, s);
  EXPECT_EQ(short_rec.status().code(), StatusCode::invalid_argument);
  EXPECT_NE(short_rec.status().message().find("too few"), std::string::npos) << short_rec.status().message();

  auto empty = find_loop({}, kInterval, s);
  EXPECT_FALSE(empty.ok());

  auto with_hole = wave_recording(1.5, 8, 0, 0);
  with_hole[17].outline.clear();
  auto hole = find_loop(with_hole, kInterval, s);
  EXPECT_NE(hole.status().message().find("frame 17"), std::string::npos) << hole.status().message();

  s.samples = 1;
  EXPECT_FALSE(find_loop(with_hole, kInterval, s).ok());
  s.samples = 256;
  EXPECT_FALSE(find_loop(wave_recording(1.5, 8, 0, 0), 0.0, s).ok());

  // Phases that never agree.
  auto scrambled = wave_recording(1.5, 8, 0, 0);
  for (size_t f = 0; f < scrambled.size(); ++f) scrambled[f].wavemaker_phase = static_cast<double>(f);
  s.phase_tolerance = 0.1;
  s.min_periods = 0.01;  // lengths of 1 to 5 frames: phases 1 to 5 rad apart, never ~0
  s.max_periods = 0.015;
  auto never = find_loop(scrambled, kInterval, s);
  EXPECT_NE(never.status().message().find("phase"), std::string::npos) << never.status().message();
}

TEST(OutlineProfile, TopAndLowUnderAnOverturn) {
  // Over at y = 2 to x = 3, back under at y = 1 to x = 1.5, then down to y = 0.5 and on to x = 4.
  const std::vector<Vec2f> lip{{0, 2}, {3, 2}, {3, 1}, {1.5f, 1}, {1.5f, 0.5f}, {4, 0.5f}};
  std::vector<float> top(9), low(9);
  sample_profile(lip, {0.0f, 0.5f}, top, low);  // x = 0, 0.5, ..., 4
  EXPECT_FLOAT_EQ(top[1], 2);   // x = 0.5
  EXPECT_FLOAT_EQ(low[1], 2);
  EXPECT_FLOAT_EQ(top[4], 2);   // x = 2: over the lip
  EXPECT_FLOAT_EQ(low[4], 0.5f);
  EXPECT_FLOAT_EQ(top[7], 0.5f);  // x = 3.5: past the lip
  EXPECT_FLOAT_EQ(top[8], 0.5f);  // x = 4: the shore end
}

// Vertices exactly on sample positions (a grid outline sampled at half the cell) are
// neither dropped nor taken from the ends, whatever the float rounding of x0 + i dx.
TEST(OutlineProfile, SamplesOnVerticesAreNotDropped) {
  std::vector<Vec2f> line;
  for (int i = 0; i <= 150; ++i) line.push_back({0.02f * static_cast<float>(i), 0.2f + 0.001f * static_cast<float>(i)});
  const size_t n = 261;
  std::vector<float> top(n), low(n);
  const ProfileSampling sampling{0.2f, 0.01f};
  sample_profile(line, sampling, top, low);
  for (size_t i = 0; i < n; ++i) {
    const float x = sampling.x0 + static_cast<float>(i) * sampling.dx;
    EXPECT_NEAR(top[i], 0.2f + 0.05f * x, 1e-5) << "x = " << x;
    EXPECT_NEAR(low[i], top[i], 1e-6);
  }
}

TEST(OutlineProfile, VerticalStepCountsBothEnds) {
  const std::vector<Vec2f> step{{0, 1}, {1, 1}, {1, 3}, {2, 3}};
  std::vector<float> top(3), low(3);
  sample_profile(step, {0.0f, 1.0f}, top, low);
  EXPECT_FLOAT_EQ(top[1], 3);
  EXPECT_FLOAT_EQ(low[1], 1);
}

TEST(OutlineProfile, BeyondTheEndsTakesTheEndHeights) {
  const std::vector<Vec2f> line{{1, 1}, {2, 3}};
  std::vector<float> top(5), low(5);
  sample_profile(line, {0.0f, 0.75f}, top, low);  // x = 0, 0.75, 1.5, 2.25, 3
  EXPECT_FLOAT_EQ(top[0], 1);
  EXPECT_FLOAT_EQ(top[1], 1);
  EXPECT_FLOAT_EQ(top[2], 2);
  EXPECT_FLOAT_EQ(top[3], 3);
  EXPECT_FLOAT_EQ(low[4], 3);
}

}  // namespace
}  // namespace breakwave::bake
