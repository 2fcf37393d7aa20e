// The seam blend on a synthetic loop with a seam jump: the jump at the wrap on the runtime's
// output surface, with and without the blend; which frames change and how; determinism.
#include "breakwave/bake/pipeline/seam_blend.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "breakwave/bake/pipeline/arc_length.hpp"
#include "breakwave/bake/pipeline/asset_builder.hpp"
#include "seam_jump.hpp"

namespace breakwave::bake {
namespace {

constexpr double kInterval = 1.0 / 120;
constexpr uint32_t kStart = 60, kLength = 114;  // 0.95 periods of 120 frames: the loop jumps

// A wave train of period 1 s travelling along a 3 m flume, an outline vertex every 2 cm, and
// one splash candidate a frame. The loop <60, 174> ends 0.05 periods out of phase with its
// start: a seam jump of about 6 frames' motion.
Recording jumping_recording() {
  Recording r;
  r.l0 = 0.02;
  r.frame_interval = kInterval;
  for (uint32_t f = 0; f < kStart + kLength + 20; ++f) {
    const double t = f * kInterval, omega = 2 * std::numbers::pi, k = 2 * std::numbers::pi / 1.5;
    RecordedFrame frame;
    frame.time = t;
    frame.wavemaker_phase = omega * t;
    for (int i = 0; i <= 150; ++i) {
      const double x = 0.02 * i;
      frame.outline.push_back({float(x), float(0.3 + 0.05 * std::sin(k * x - omega * t))});
    }
    frame.splash.push_back({f, 1.0f, 0.4f, 0.5f, 1.0f});
    r.frames.push_back(std::move(frame));
  }
  return r;
}

LoopResult jumping_loop(uint32_t start = kStart) {
  LoopResult loop;
  loop.start = start;
  loop.end = start + kLength;
  return loop;
}

AssetData built(const Recording& rec, const LoopResult& loop) {
  AssetMetadata meta;
  meta.scene_name = "jumping";
  meta.domain_max = {3, 1};
  auto data = build_asset(rec, loop, std::vector<Vec2f>{{0, 0}, {3, 0}}, meta);
  EXPECT_TRUE(data.ok()) << data.status().message();
  return data.ok() ? std::move(data).value() : AssetData{};
}

AssetData blended(const Recording& rec, const LoopResult& loop, uint32_t frames,
                  SeamBlendResult* result = nullptr) {
  AssetData data = built(rec, loop);
  auto blend = blend_seam(rec, loop, LoopSettings{}, frames, data);
  EXPECT_TRUE(blend.ok()) << blend.status().message();
  if (result != nullptr && blend.ok()) *result = blend.value();
  return data;
}

testing::SeamJump jump_of(AssetData data, const testing::SeamJumpSettings& settings) {
  auto jump = testing::measure_seam_jump(std::move(data), settings);
  EXPECT_TRUE(jump.ok()) << jump.status().message();
  return jump.ok() ? jump.value() : testing::SeamJump{};
}

TEST(ArcLength, ResamplesAPolylineAtEqualArcLength) {
  // An L of total length 3: one leg of 1, one of 2.
  const std::vector<Vec2f> l{{0, 0}, {1, 0}, {1, 2}};
  std::vector<Vec2f> out;
  resample_by_arc_length(l, 7, out);
  ASSERT_EQ(out.size(), 7u);
  const Vec2f expected[] = {{0, 0}, {0.5f, 0}, {1, 0}, {1, 0.5f}, {1, 1}, {1, 1.5f}, {1, 2}};
  for (size_t m = 0; m < 7; ++m) {
    EXPECT_NEAR(out[m].x, expected[m].x, 1e-6f) << m;
    EXPECT_NEAR(out[m].y, expected[m].y, 1e-6f) << m;
  }
  resample_by_arc_length(std::vector<Vec2f>{{2, 3}}, 4, out);
  EXPECT_EQ(out, std::vector<Vec2f>(4, Vec2f{2, 3}));
  resample_by_arc_length(std::vector<Vec2f>{{1, 1}, {1, 1}}, 3, out);
  EXPECT_EQ(out, std::vector<Vec2f>(3, Vec2f{1, 1}));
  resample_by_arc_length({}, 3, out);
  EXPECT_TRUE(out.empty());
}

// The bar: on the output surface, a line's step at the wrap is at most twice its mean
// step (per stored frame moved). Without the blend this loop's wrap is about 4x in phase.
TEST(SeamBlend, WrapOnTheRuntimeSurfaceIsWithinTwiceTheMeanStep) {
  const Recording rec = jumping_recording();
  testing::SeamJumpSettings in_phase, arc_length, paced;
  arc_length.match = testing::SeamMatch::arc_length;
  paced.in_phase = false;  // the default fBm pace: lines wrap at their own builds
  paced.lines = 8;
  for (const auto* js : {&in_phase, &arc_length, &paced}) {
    const testing::SeamJump before = jump_of(blended(rec, jumping_loop(), 0), *js);
    const testing::SeamJump after = jump_of(blended(rec, jumping_loop(), 24), *js);
    std::printf(
        "%u lines, %s, %s: step of a line at the wrap / mean step: RMS %.2f -> %.2f, max "
        "%.2f -> %.2f (%llu wraps, %llu steps)\n",
        js->lines, js->in_phase ? "in phase" : "default pace",
        js->match == testing::SeamMatch::nearest ? "nearest" : "arc length", before.ratio_rms(),
        after.ratio_rms(), before.ratio_max(), after.ratio_max(),
        static_cast<unsigned long long>(after.wraps), static_cast<unsigned long long>(after.steps));
    EXPECT_GE(after.wraps, 2u * js->lines);  // 3 loops
    EXPECT_GT(before.ratio_rms(), 2.0);      // the measure sees the pop
    EXPECT_GT(before.ratio_max(), 2.0);
    EXPECT_LE(after.ratio_rms(), 2.0);
    EXPECT_LE(after.ratio_max(), 2.0);
  }
}

// Frames before the blend window and all splash candidates stay as recorded; inside it the
// outline moves from frame sb - N + j towards sa - N + j by w_j; the metadata's seam error is
// the largest jump a step adds.
TEST(SeamBlend, BlendsTheLastFramesTowardsTheRunUpToTheStart) {
  const Recording rec = jumping_recording();
  const LoopResult loop = jumping_loop();
  const AssetData plain = built(rec, loop);
  SeamBlendResult none, blend;
  const AssetData zero = blended(rec, loop, 0, &none);
  const AssetData data = blended(rec, loop, 24, &blend);
  EXPECT_EQ(none.frames, 0u);
  EXPECT_EQ(zero.frames, plain.frames);
  EXPECT_EQ(blend.frames, 24u);
  ASSERT_EQ(data.frames.size(), size_t(kLength));
  for (size_t f = 0; f < kLength - 24; ++f) EXPECT_EQ(data.frames[f], plain.frames[f]) << f;
  for (size_t f = 0; f < kLength; ++f)
    EXPECT_EQ(data.frames[f].splash, plain.frames[f].splash) << f;
  // The last stored frame lies between recording frames sb - 1 and sa - 1, at w = (24/25)^2 (3 - 2
  // * 24/25).
  const double t = 24.0 / 25, w = t * t * (3 - 2 * t);
  std::vector<Vec2f> last, b, a;
  resample_by_arc_length(data.frames.back().outline, 301, last);
  resample_by_arc_length(rec.frames[loop.end - 1].outline, 301, b);
  resample_by_arc_length(rec.frames[loop.start - 1].outline, 301, a);
  double off = 0, apart = 0;
  for (size_t m = 0; m < 301; ++m) {
    off = std::max(off, double(std::hypot(last[m].x - a[m].x, last[m].y - a[m].y)));
    apart = std::max(apart, double(std::hypot(b[m].x - a[m].x, b[m].y - a[m].y)));
  }
  EXPECT_GT(apart, 0.01);
  EXPECT_NEAR(off, (1 - w) * apart, 1e-4);
  // Metadata: D(sa, sb) without the blend; after it at most 1.5 / 25 of about that.
  EXPECT_DOUBLE_EQ(zero.meta.seam_error_max, none.seam_error_max);
  EXPECT_GT(none.seam_error_max, 0.01);
  EXPECT_DOUBLE_EQ(data.meta.seam_error_max, blend.seam_error_max);
  EXPECT_DOUBLE_EQ(data.meta.seam_error_rms, blend.seam_error_rms);
  EXPECT_LT(blend.seam_error_max, 1.6 / 25 * none.seam_error_max);
  EXPECT_LT(blend.seam_error_rms, 1.6 / 25 * none.seam_error_rms);
}

TEST(SeamBlend, BlendsNoMoreFramesThanTheRecordingHasBeforeTheLoop) {
  const Recording rec = jumping_recording();
  SeamBlendResult blend;
  blended(rec, jumping_loop(5), 24, &blend);
  EXPECT_EQ(blend.frames, 5u);
  const AssetData at_zero = blended(rec, jumping_loop(0), 24, &blend);
  EXPECT_EQ(blend.frames, 0u);
  EXPECT_EQ(at_zero.frames, built(rec, jumping_loop(0)).frames);
}

TEST(SeamBlend, SameInputGivesTheSameBytes) {
  const Recording rec = jumping_recording();
  auto one = encode_asset(blended(rec, jumping_loop(), 24));
  auto two = encode_asset(blended(rec, jumping_loop(), 24));
  ASSERT_TRUE(one.ok() && two.ok());
  EXPECT_EQ(one.value(), two.value());
}

TEST(SeamBlend, RefusesAnAssetThatIsNotTheLoopSegment) {
  const Recording rec = jumping_recording();
  AssetData data = built(rec, jumping_loop());
  data.frames.pop_back();
  auto blend = blend_seam(rec, jumping_loop(), LoopSettings{}, 24, data);
  ASSERT_FALSE(blend.ok());
  EXPECT_EQ(blend.status().code(), StatusCode::invalid_argument);
  EXPECT_NE(blend.status().message().find("113 frames"), std::string::npos)
      << blend.status().message();
}

}  // namespace
}  // namespace breakwave::bake
