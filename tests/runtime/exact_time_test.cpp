// Exact time (issue 13 part 4): what a build shows is a function of (asset, settings, time)
// only. The same time gives bit-identical geometry (vertices, indices, sprites) whatever the
// build cadence, the build history, a seek with set_time, or the number of build threads; LOD
// knobs change between frames without re-creating the instance.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "breakwave/wave_instance.hpp"
#include "instance_helpers.hpp"
#include "synthetic_asset.hpp"

namespace breakwave {
namespace {

using testing::geometry_hash;
using testing::make_instance;

std::shared_ptr<const Asset> beach() {
  static const std::shared_ptr<const Asset> a = testing::make_synthetic_asset();
  return a;
}

WaveSettings settings(uint32_t lines = 24) {
  WaveSettings s = default_wave_settings();
  s.lines = lines;
  return s;
}

constexpr int kFrames = 250;  // 60 Hz frames compared
constexpr double kDt = 1.0 / 60;

// Geometry hashes at frames 0 .. kFrames-1, building only every `cadence`-th frame (0 where
// not built).
std::vector<uint64_t> run(int cadence, uint32_t threads = 1) {
  auto w = make_instance(beach(), settings());
  std::vector<uint64_t> out(kFrames, 0);
  FrameGeometry g;
  for (int f = 0; f < kFrames; ++f) {
    EXPECT_TRUE(w->advance(kDt).ok());
    if (f % cadence) continue;
    EXPECT_TRUE((threads == 1 ? w->build(View{}, g) : w->build_parallel(View{}, g, threads)).ok());
    out[size_t(f)] = geometry_hash(g);
  }
  return out;
}

TEST(ExactTime, BuildCadenceDoesNotChangeWhatAFrameShows) {
  const std::vector<uint64_t> every = run(1);
  // The comparison means something only if the frames differ and show spray.
  auto w = make_instance(beach(), settings());
  int with_spray = 0;
  FrameGeometry g;
  for (int f = 0; f < kFrames; ++f) {
    w->advance(kDt);
    w->build(View{}, g);
    with_spray += !g.sprites.empty();
  }
  EXPECT_GT(with_spray, kFrames / 2);
  EXPECT_NE(every[0], every[1]);
  for (int cadence : {2, 4, 7}) {
    const std::vector<uint64_t> sparse = run(cadence);
    int compared = 0;
    for (int f = 0; f < kFrames; f += cadence, ++compared)
      ASSERT_EQ(sparse[size_t(f)], every[size_t(f)]) << "cadence " << cadence << ", frame " << f;
    EXPECT_GE(compared, kFrames / 7);
  }
}

TEST(ExactTime, SeekGivesTheStateAdvancingGives) {
  const std::vector<uint64_t> every = run(1);
  auto w = make_instance(beach(), settings());
  FrameGeometry g;
  // Forward, backward and repeated seeks, in a scrambled order.
  for (int f : {200, 13, 249, 0, 77, 78, 13, 160, 3}) {
    ASSERT_TRUE(w->set_time(double(f + 1) * kDt).ok());
    EXPECT_EQ(w->ticks(), uint64_t(f + 1));
    ASSERT_TRUE(w->build(View{}, g).ok());
    ASSERT_EQ(geometry_hash(g), every[size_t(f)]) << "seek to frame " << f;
  }
  w->reset();
  EXPECT_EQ(w->ticks(), 0u);
  EXPECT_EQ(w->time_seconds(), 0.0);
  ASSERT_TRUE(w->advance(kDt).ok());
  ASSERT_TRUE(w->build(View{}, g).ok());
  EXPECT_EQ(geometry_hash(g), every[0]);
}

TEST(ExactTime, FarSeekEqualsAdvancingThere) {
  // 60,000 s: one seek, against advancing in 600 s steps and in one call.
  auto seek = make_instance(beach(), settings()), stepped = make_instance(beach(), settings()),
       once = make_instance(beach(), settings());
  ASSERT_TRUE(seek->set_time(60000.0).ok());
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(stepped->advance(600.0).ok());
  ASSERT_TRUE(once->advance(60000.0).ok());
  EXPECT_EQ(seek->ticks(), 3600000u);
  EXPECT_EQ(stepped->ticks(), seek->ticks());
  EXPECT_EQ(once->ticks(), seek->ticks());
  FrameGeometry a, b, c;
  ASSERT_TRUE(seek->build(View{}, a).ok());
  ASSERT_TRUE(stepped->build(View{}, b).ok());
  ASSERT_TRUE(once->build(View{}, c).ok());
  EXPECT_EQ(geometry_hash(a), geometry_hash(b));
  EXPECT_EQ(geometry_hash(a), geometry_hash(c));
  for (uint32_t k = 0; k < 24; ++k) EXPECT_EQ(seek->line_frame(k), stepped->line_frame(k));
}

TEST(ExactTime, OneTwoAndThreeThreadsAndTheJobInterfaceAgree) {
  const std::vector<uint64_t> one = run(1), two = run(1, 2), three = run(1, 3);
  EXPECT_EQ(one, two);
  EXPECT_EQ(one, three);
  // The job interface, out of order within each stage, at a few times.
  auto w = make_instance(beach(), settings());
  for (int f : {40, 120, 199}) {
    ASSERT_TRUE(w->set_time(double(f + 1) * kDt).ok());
    FrameGeometry jobs;
    testing::build_with_jobs(*w, View{}, jobs);
    EXPECT_EQ(geometry_hash(jobs), one[size_t(f)]) << "frame " << f;
  }
}

TEST(ExactTime, LodChangesBetweenFramesWithoutRecreating) {
  WaveSettings coarse = settings();
  coarse.lod.decimation_tolerance = 0.004f;
  coarse.lod.thinning_distance = 0.3f;
  auto changed = make_instance(beach(), settings());
  auto fresh = make_instance(beach(), coarse), full = make_instance(beach(), settings());
  View view;
  view.eye = {0.0f, 0.6f, 0.0f};
  FrameGeometry a, b, c;
  ASSERT_TRUE(changed->set_time(2.0).ok());
  ASSERT_TRUE(changed->build(view, a).ok());
  const uint64_t before = geometry_hash(a);
  const size_t full_vertices = a.vertices.size(), full_lines = a.stats.lines_built;
  ASSERT_TRUE(changed->set_lod(coarse.lod).ok());
  ASSERT_TRUE(changed->advance(0.5).ok());
  ASSERT_TRUE(fresh->set_time(2.5).ok());
  ASSERT_TRUE(changed->build(view, a).ok());
  ASSERT_TRUE(fresh->build(view, b).ok());
  EXPECT_EQ(geometry_hash(a), geometry_hash(b)) << "as if created with the coarse LOD";
  EXPECT_LT(a.vertices.size(), full_vertices) << "decimated";
  EXPECT_LT(a.stats.lines_built, full_lines) << "thinned";
  EXPECT_DOUBLE_EQ(changed->time_seconds(), 2.5) << "time does not restart";
  // And back to full quality.
  ASSERT_TRUE(changed->set_lod(LodSettings{}).ok());
  ASSERT_TRUE(changed->set_time(2.0).ok());
  ASSERT_TRUE(changed->build(view, a).ok());
  EXPECT_EQ(geometry_hash(a), before);
  ASSERT_TRUE(full->set_time(2.0).ok());
  ASSERT_TRUE(full->build(view, c).ok());
  EXPECT_EQ(geometry_hash(c), before);
  LodSettings bad;
  bad.max_thinning = 3;
  EXPECT_EQ(changed->set_lod(bad).code(), StatusCode::invalid_argument);
  bad = {};
  bad.decimation_tolerance = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(changed->set_lod(bad).code(), StatusCode::invalid_argument);
}

TEST(ExactTime, BadTimesAreRefusedAndChangeNothing) {
  auto w = make_instance(beach(), settings());
  ASSERT_TRUE(w->set_time(1.0).ok());
  for (double t : {-1.0, std::nan(""), std::numeric_limits<double>::infinity(), 1e300}) {
    const Status s = w->set_time(t);
    EXPECT_EQ(s.code(), StatusCode::invalid_argument) << t;
    EXPECT_NE(s.message().find("set_time"), std::string::npos) << s.message();
    EXPECT_EQ(w->advance(t).code(), StatusCode::invalid_argument) << t;
  }
  EXPECT_EQ(w->ticks(), 60u);
}

}  // namespace
}  // namespace breakwave
