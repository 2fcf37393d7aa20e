#include "breakwave/wave_instance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "instance_helpers.hpp"
#include "synthetic_asset.hpp"

namespace breakwave {
namespace {

using testing::expect_sane;
using testing::geometry_hash;
using testing::make_instance;
using testing::make_synthetic_asset;

std::shared_ptr<const Asset> beach() {
  static const std::shared_ptr<const Asset> a = make_synthetic_asset();  // immutable, shared
  return a;
}

WaveSettings lines(uint32_t n) {
  WaveSettings s = default_wave_settings();
  s.lines = n;
  return s;
}

TEST(WaveInstance, BuildsAWatertightSurfaceWithSpray) {
  auto w = make_instance(beach(), lines(32));
  ASSERT_TRUE(w);
  FrameGeometry g;
  for (int f = 0; f < 200; ++f) ASSERT_TRUE(w->advance(1.0 / 60).ok());
  ASSERT_TRUE(w->build(View{}, g).ok());
  expect_sane(g);
  EXPECT_EQ(g.stats.lines_total, 32u);
  EXPECT_EQ(g.stats.lines_built, 32u);
  // Triangles per strip are (na - 1) + (nb - 1): the vertex total fixes the triangle total.
  size_t first = 0, last = 0;
  for (const SurfaceVertex& v : g.vertices) {
    first += v.pz == 0.0f;
    last += v.pz == g.vertices.back().pz;
  }
  EXPECT_EQ(g.stats.triangles, 2 * g.stats.vertices - first - last - 2 * 31);
  EXPECT_GT(g.stats.sprites, 0u);
  // Lines spaced along z, world scale 1.
  std::set<float> zs;
  for (const SurfaceVertex& v : g.vertices) zs.insert(v.pz);
  EXPECT_EQ(zs.size(), 32u);
  EXPECT_NEAR(*zs.rbegin(), 31 * 0.02f, 1e-5f);
  // A flat-ish sea faces up on average.
  double ny = 0;
  for (const SurfaceVertex& v : g.vertices) ny += v.ny;
  EXPECT_GT(ny / double(g.vertices.size()), 0.8);
}

TEST(WaveInstance, TrianglesFaceOutward) {
  auto w = make_instance(beach(), lines(8));
  FrameGeometry g;
  ASSERT_TRUE(w->build(View{}, g).ok());
  // Face normals agree with the vertex normals (counter-clockwise seen from outside).
  int agree = 0, total = 0;
  for (size_t t = 0; t < g.indices.size(); t += 3) {
    const SurfaceVertex &a = g.vertices[g.indices[t]], &b = g.vertices[g.indices[t + 1]],
                        &c = g.vertices[g.indices[t + 2]];
    const float ux = b.px - a.px, uy = b.py - a.py, uz = b.pz - a.pz;
    const float vx = c.px - a.px, vy = c.py - a.py, vz = c.pz - a.pz;
    const float nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    if (nx * nx + ny * ny + nz * nz < 1e-14f) continue;
    ++total;
    agree += nx * (a.nx + b.nx + c.nx) + ny * (a.ny + b.ny + c.ny) + nz * (a.nz + b.nz + c.nz) > 0;
  }
  EXPECT_GT(total, 0);
  EXPECT_GE(agree, total * 99 / 100);
}

TEST(WaveInstance, DeterministicForASeed) {
  const auto run = [](uint64_t seed) {
    WaveSettings s = lines(24);
    s.seed = seed;
    auto w = make_instance(beach(), s);
    FrameGeometry g;
    for (int f = 0; f < 300; ++f) {
      w->advance(1.0 / 60);
      w->build(View{}, g);
    }
    return geometry_hash(g);
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5), run(6));
}

TEST(WaveInstance, TwentyFourHoursAtSixtyHertzIsExact) {
  WaveSettings s = lines(1);
  auto w = make_instance(beach(), s);
  const uint64_t frames = 24ull * 3600 * 60;
  for (uint64_t i = 0; i < frames; ++i) ASSERT_TRUE(w->advance(1.0 / 60.0).ok());
  EXPECT_EQ(w->ticks(), frames);
  EXPECT_NEAR(w->time_seconds(), 86400.0, 1e-9);
}

TEST(WaveInstance, FroudeScaling) {
  WaveSettings s = lines(4);
  s.world_scale = 4.0f;
  auto w = make_instance(beach(), s);
  // Real time: one stored frame lasts frame_interval * sqrt(lambda) seconds.
  EXPECT_NEAR(w->base_rate(), (1.0 / 60) / (beach()->metadata().frame_interval * 2.0), 1e-12);
  FrameGeometry g;
  ASSERT_TRUE(w->build(View{}, g).ok());
  float xmax = 0;
  for (const SurfaceVertex& v : g.vertices) xmax = std::max(xmax, v.px);
  EXPECT_NEAR(xmax, 4.0f * 6.0f, 0.2f);
  EXPECT_NEAR(g.vertices.back().pz, 3 * 0.02f * 4.0f, 1e-5f);
}

// Column-major orthographic clip-from-world matrix for the box [l, r] x [b, t] x [-f, -n] in view
// space, viewed down -z from `eye_z` (x and y unchanged).
std::array<float, 16> ortho(float l, float r, float b, float t, float n, float f, float eye_z) {
  std::array<float, 16> m{};
  m[0] = 2 / (r - l);
  m[5] = 2 / (t - b);
  m[10] = -2 / (f - n);
  m[12] = -(r + l) / (r - l);
  m[13] = -(t + b) / (t - b);
  m[14] = -(f + n) / (f - n) + m[10] * (-eye_z);  // view: z' = z - eye_z
  m[15] = 1;
  return m;
}

TEST(WaveInstance, FrustumCullingSkipsLinePairsOutOfView) {
  auto w = make_instance(beach(), lines(100));  // z from 0 to 1.98 m
  FrameGeometry all, part, none;
  ASSERT_TRUE(w->build(View{}, all).ok());
  View v;
  // Sees z in [eye - 1, eye - 0.01]: with the eye at z = 1.0, lines 0 .. ~49.
  v.view_projection = ortho(-10, 10, -10, 10, 0.01f, 1.0f, 1.0f);
  ASSERT_TRUE(w->build(v, part).ok());
  expect_sane(part);
  EXPECT_LT(part.stats.lines_built, 60u);
  EXPECT_GT(part.stats.lines_built, 40u);
  v.view_projection = ortho(100, 110, -10, 10, 0.01f, 1.0f, 1.0f);  // looking beside the flume
  ASSERT_TRUE(w->build(v, none).ok());
  EXPECT_EQ(none.stats.lines_built, 0u);
  EXPECT_TRUE(none.vertices.empty());
  v.cull = false;
  ASSERT_TRUE(w->build(v, none).ok());
  EXPECT_EQ(none.stats.lines_built, 100u);
}

TEST(WaveInstance, DistantLinesAreThinned) {
  WaveSettings s = lines(256);
  s.lod.thinning_distance = 1.0f;
  auto w = make_instance(beach(), s);
  View v;
  v.eye = {3.0f, 1.0f, 0.0f};  // at line 0; line k is k * 0.02 m away along z (plus ~0.5 m)
  FrameGeometry g;
  ASSERT_TRUE(w->build(v, g).ok());
  expect_sane(g);
  EXPECT_LT(g.stats.lines_built, 150u);
  EXPECT_GT(g.stats.lines_built, 20u);
}

TEST(WaveInstance, ParallelAndJobBuildsMatchTheSerialBuild) {
  auto w = make_instance(beach(), lines(40));
  for (int f = 0; f < 150; ++f) w->advance(1.0 / 60);
  FrameGeometry serial, parallel, jobs;
  ASSERT_TRUE(w->build(View{}, serial).ok());
  ASSERT_TRUE(w->build_parallel(View{}, parallel, 3).ok());
  EXPECT_EQ(geometry_hash(serial), geometry_hash(parallel));
  for (const FrameGeometry* g : {&serial, &parallel}) {  // phase times are filled (no speed check)
    const FrameStats& st = g->stats;
    for (double ms : {st.advance_ms, st.tiling_ms, st.smoothing_ms, st.normals_ms, st.spray_ms})
      EXPECT_TRUE(std::isfinite(ms) && ms >= 0);
    EXPECT_GT(st.tiling_ms + st.smoothing_ms + st.normals_ms + st.spray_ms, 0.0);
  }
  // The job interface, stages split into uneven ranges and run out of order within a stage.
  testing::build_with_jobs(*w, View{}, jobs);
  EXPECT_EQ(geometry_hash(serial), geometry_hash(jobs));
}

// The pool persists across calls, restarts when the thread count changes, and the instance
// joins it when destroyed (a hang or a crash here fails the test).
TEST(WaveInstance, ParallelBuildPoolIsReusedAndShutsDown) {
  for (uint32_t threads : {2u, 4u, 2u}) {
    auto w = make_instance(beach(), lines(33));
    FrameGeometry serial, parallel;
    for (int f = 0; f < 40; ++f) {
      ASSERT_TRUE(w->advance(1.0 / 60).ok());
      ASSERT_TRUE(w->build_parallel(View{}, parallel, threads).ok());
      ASSERT_TRUE(w->build_parallel(View{}, parallel, threads + f % 2).ok());  // count changes
      ASSERT_TRUE(w->build(View{}, serial).ok());
      ASSERT_EQ(geometry_hash(serial), geometry_hash(parallel)) << "frame " << f;
    }
  }
}

TEST(WaveInstance, SmoothingPullsVerticesTowardsTheAdjacentLines) {
  // Mean squared xy length of the tiling edges between adjacent lines.
  const auto across = [](uint32_t passes) {
    WaveSettings s = lines(32);
    s.smoothing.passes = passes;
    auto w = make_instance(beach(), s);
    for (int f = 0; f < 1200; ++f) w->advance(1.0 / 60);
    FrameGeometry g;
    w->build(View{}, g);
    expect_sane(g);
    double sum = 0;
    size_t n = 0;
    for (size_t t = 0; t < g.indices.size(); ++t) {
      const SurfaceVertex &a = g.vertices[g.indices[t]],
                          &b = g.vertices[g.indices[t - t % 3 + (t + 1) % 3]];
      if (a.pz == b.pz) continue;
      sum += (a.px - b.px) * (a.px - b.px) + (a.py - b.py) * (a.py - b.py);
      ++n;
    }
    return sum / double(n);
  };
  const double r0 = across(0), r1 = across(1), r3 = across(3);
  EXPECT_LT(r1, r0);
  EXPECT_LT(r3, r1);
}

TEST(WaveInstance, RefusesBadSettings) {
  const auto refused = [](WaveSettings s) {
    auto r = WaveInstance::create(beach(), s);
    return !r.ok() && r.status().code() == StatusCode::invalid_argument &&
           !r.status().message().empty();
  };
  WaveSettings s;
  s.lines = 0;
  EXPECT_TRUE(refused(s));
  s = {};
  s.line_spacing = -1;
  EXPECT_TRUE(refused(s));
  s = {};
  s.world_scale = 0;
  EXPECT_TRUE(refused(s));
  s = {};
  s.noise.beta = 7;
  EXPECT_TRUE(refused(s));
  s = {};
  s.noise.table_length = 100;
  EXPECT_TRUE(refused(s));
  s = {};
  s.ds = -1;
  EXPECT_TRUE(refused(s));
  s = {};
  s.spray.lifespan_min = 0;
  EXPECT_TRUE(refused(s));
  s = {};
  s.smoothing.weight = 2;
  EXPECT_TRUE(refused(s));
  s = {};
  s.lod.max_thinning = 3;
  EXPECT_TRUE(refused(s));
  EXPECT_FALSE(WaveInstance::create(nullptr, WaveSettings{}).ok());
  auto w = make_instance(beach(), lines(2));
  EXPECT_EQ(w->advance(-1).code(), StatusCode::invalid_argument);
  EXPECT_EQ(w->advance(std::nan("")).code(), StatusCode::invalid_argument);
  FrameGeometry g;
  EXPECT_FALSE(w->end_build(g).ok());
}

}  // namespace
}  // namespace breakwave
