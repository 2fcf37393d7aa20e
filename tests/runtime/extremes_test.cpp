// Extreme settings and degenerate assets: each works or returns a clear status; never NaN in
// the output, never a crash.
#include <gtest/gtest.h>

#include "breakwave/wave_instance.hpp"
#include "instance_helpers.hpp"
#include "synthetic_asset.hpp"

namespace breakwave {
namespace {

using testing::expect_sane;
using testing::make_instance;

std::shared_ptr<const Asset> beach() {
  static const std::shared_ptr<const Asset> a = testing::make_synthetic_asset();
  return a;
}

// Runs `frames` ticks, building every `every`-th, and checks each build.
void play(WaveInstance& w, int frames, int every = 1) {
  FrameGeometry g;
  for (int f = 0; f < frames; ++f) {
    ASSERT_TRUE(w.advance(1.0 / 60).ok());
    if (f % every) continue;
    ASSERT_TRUE(w.build(View{}, g).ok());
    expect_sane(g);
    for (uint32_t k = 0; k < w.settings().lines; ++k)
      ASSERT_LT(w.line_frame(k), beach()->frame_count());
  }
}

TEST(Extremes, OneLine) {
  WaveSettings s;
  s.lines = 1;
  auto w = make_instance(beach(), s);
  play(*w, 100);
  FrameGeometry g;
  ASSERT_TRUE(w->build(View{}, g).ok());
  EXPECT_EQ(g.stats.lines_built, 1u);
  EXPECT_EQ(g.stats.triangles, 0u);
  EXPECT_EQ(g.vertices.size(), beach()->frame(w->line_frame(0)).outline.size());
}

TEST(Extremes, FourThousandNinetySixLines) {
  WaveSettings s;
  s.lines = 4096;
  auto w = make_instance(beach(), s);
  ASSERT_TRUE(w);
  play(*w, 30, 15);
  FrameGeometry g;
  ASSERT_TRUE(w->build(View{}, g).ok());
  EXPECT_EQ(g.stats.lines_built, 4096u);
  EXPECT_GT(g.stats.triangles, 4000u * 2 * 250);
}

TEST(Extremes, RateNearZeroAndBeyondTheSegment) {
  WaveSettings s;
  s.lines = 16;
  s.ds = 1e-9;
  auto slow = make_instance(beach(), s);
  play(*slow, 200, 20);
  for (uint32_t k = 0; k < 16; ++k) EXPECT_EQ(slow->line_frame(k), 0u);
  s.ds = 12345.678;  // ~30 segment lengths per tick
  auto fast = make_instance(beach(), s);
  play(*fast, 200, 20);
  s.ds = 1e10;
  EXPECT_EQ(WaveInstance::create(beach(), s).status().code(), StatusCode::invalid_argument);
}

TEST(Extremes, TwoFrameSegment) {
  testing::SyntheticAssetSpec spec;
  spec.frames = 2;
  auto two = testing::make_synthetic_asset(spec);
  ASSERT_TRUE(two);
  WaveSettings s;
  s.lines = 8;
  auto w = make_instance(two, s);
  FrameGeometry g;
  for (int f = 0; f < 300; ++f) {
    ASSERT_TRUE(w->advance(1.0 / 60).ok());
    ASSERT_TRUE(w->build(View{}, g).ok());
    expect_sane(g);
  }
}

TEST(Extremes, NoiseExponentsAndBadNoise) {
  for (float beta : {0.0f, 3.0f}) {
    WaveSettings s;
    s.lines = 16;
    s.noise.beta = beta;
    auto w = make_instance(beach(), s);
    ASSERT_TRUE(w);
    play(*w, 120, 30);
  }
  WaveSettings s;
  s.noise.beta = 4.5f;
  const auto r = WaveInstance::create(beach(), s);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("beta"), std::string::npos) << r.status().message();
  s = {};
  s.noise.table_length = 3;
  EXPECT_NE(WaveInstance::create(beach(), s).status().message().find("table_length"),
            std::string::npos);
}

TEST(Extremes, DegenerateOutlines) {
  AssetData d = testing::make_synthetic_asset_data();
  d.frames.resize(12);
  d.meta.loop_end = d.meta.loop_start + 12;
  d.frames[1].outline = {{3.0f, 0.5f}};  // one vertex
  d.frames[2].outline.clear();           // empty frame
  d.frames[2].splash.clear();
  d.frames[3].outline.assign(50, Vec2f{2.0f, 0.6f});  // all duplicates
  std::vector<Vec2f>& spike = d.frames[4].outline;    // vertical spikes
  spike.insert(spike.begin() + 40,
               {{spike[40].x, 3.0f}, spike[40], {spike[40].x, -2.0f}, spike[40]});
  std::vector<Vec2f>& dup = d.frames[5].outline;  // runs of duplicate points
  dup.insert(dup.begin() + 10, 5, dup[10]);
  dup.insert(dup.end(), 3, dup.back());
  d.frames[6].outline = {{1, 1}, {1, 1}};
  d.frames[7].splash.push_back({9999, 0, 0, 0.0f, 1e30f});  // absurd speed
  auto asset = Asset::from_data(std::move(d));
  ASSERT_TRUE(asset.ok()) << asset.status().message();
  for (float tolerance : {0.0f, 0.01f}) {
    WaveSettings s;
    s.lines = 24;
    s.ds = 0.37;  // lines step through every frame, in different orders
    s.lod.decimation_tolerance = tolerance;
    s.smoothing.passes = 2;
    auto w = make_instance(asset.value(), s);
    ASSERT_TRUE(w);
    FrameGeometry g;
    for (int f = 0; f < 400; ++f) {
      ASSERT_TRUE(w->advance(1.0 / 60).ok());
      ASSERT_TRUE(w->build(View{}, g).ok());
      expect_sane(g);
    }
  }
}

}  // namespace
}  // namespace breakwave

namespace breakwave {
namespace {

// Result::value() of an error is a programming error: it stops the program with the message
// (an assertion in debug builds, std::abort in release), never a bad_variant_access throw.
TEST(ResultDeathTest, ValueOfAnErrorStopsWithTheMessage) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const Result<int> bad(StatusCode::invalid_argument, "lines must be in [1, 65536]");
  EXPECT_DEATH((void)bad.value(), "Result::value\\(\\) of an error: lines must be in");
  const Result<int> good(3);
  EXPECT_EQ(good.value(), 3);
}

}  // namespace
}  // namespace breakwave
