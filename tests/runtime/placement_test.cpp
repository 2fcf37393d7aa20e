// Placement, water queries, bounds and the edge taper (WaveInstance::set_placement and friends).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "breakwave/wave_instance.hpp"
#include "instance_helpers.hpp"
#include "synthetic_asset.hpp"

namespace breakwave {
namespace {

using testing::geometry_hash;
using testing::make_instance;

std::shared_ptr<const Asset> beach() {
  static const std::shared_ptr<const Asset> a =
      testing::make_synthetic_asset();  // immutable, shared
  return a;
}

WaveSettings no_spray(uint32_t lines) {
  WaveSettings s = default_wave_settings();
  s.lines = lines;
  s.spray.enabled = false;  // spray is the subject of other tests (and another issue's rework)
  return s;
}

WaveInstancePtr advanced(const WaveSettings& s, int frames, const WavePlacement* p = nullptr) {
  auto w = make_instance(beach(), s);
  if (p) {
    EXPECT_TRUE(w->set_placement(*p).ok());
  }
  for (int f = 0; f < frames; ++f) w->advance(1.0 / 60);
  return w;
}

// A circular bay: the coast is an arc of radius `radius` about (radius, 0), starting at the
// origin heading along +z and bending towards +x (the wave converges towards the shore).
WavePlacement bay(float radius, float arc) {
  WavePlacement p;
  for (int i = 0; i <= 16; ++i) {
    const float a = arc / radius * float(i) / 16;
    p.coast.push_back({radius - radius * std::cos(a), radius * std::sin(a)});
  }
  return p;
}

// The reference hashes were taken with the code before placement existed (commit 73c6c2a):
// 64 lines, 200 frames of 1/60 s, View{}; and the same with thinning at 0.5 m from an eye.
constexpr uint64_t kHashDefault = 0x6e72edd46b987d42ull;
constexpr uint64_t kHashThinned = 0x1b3d2fcd69381da3ull;

uint64_t hash_after(const WavePlacement* p, float thinning, const View& view) {
  WaveSettings s = no_spray(64);
  s.lod.thinning_distance = thinning;
  auto w = advanced(s, 200, p);
  FrameGeometry g;
  EXPECT_TRUE(w->build(view, g).ok());
  return geometry_hash(g);
}

TEST(Placement, TheIdentityGivesTheFlumeGeometryBitForBit) {
  View eye;
  eye.eye = {3.0f, 1.5f, -1.0f};
  eye.cull = false;
  EXPECT_EQ(hash_after(nullptr, 0, View{}), kHashDefault);
  EXPECT_EQ(hash_after(nullptr, 0.5f, eye), kHashThinned);
  const WavePlacement identity;
  EXPECT_EQ(hash_after(&identity, 0, View{}), kHashDefault);
  EXPECT_EQ(hash_after(&identity, 0.5f, eye), kHashThinned);
}

TEST(Placement, PositionAndHeadingMoveTheSurfaceRigidly) {
  FrameGeometry a, b;
  View all;
  all.cull = false;
  ASSERT_TRUE(advanced(no_spray(16), 120)->build(all, a).ok());
  WavePlacement p;
  p.position = {10.0f, 2.0f, -5.0f};
  p.heading = 0.7f;
  auto w = advanced(no_spray(16), 120, &p);
  ASSERT_TRUE(w->build(all, b).ok());
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  EXPECT_EQ(a.indices, b.indices);
  const float c = std::cos(0.7f), s = std::sin(0.7f);
  for (size_t i = 0; i < a.vertices.size(); ++i) {
    const SurfaceVertex &u = a.vertices[i], &v = b.vertices[i];
    ASSERT_NEAR(v.px, 10.0f + c * u.px + s * u.pz, 1e-4f);
    ASSERT_NEAR(v.py, 2.0f + u.py, 1e-5f);
    ASSERT_NEAR(v.pz, -5.0f - s * u.px + c * u.pz, 1e-4f);
    ASSERT_NEAR(v.nx, c * u.nx + s * u.nz, 1e-5f);
    ASSERT_NEAR(v.ny, u.ny, 1e-5f);
    ASSERT_NEAR(v.nz, -s * u.nx + c * u.nz, 1e-5f);
  }
  EXPECT_NEAR(w->still_water_level(), 2.0f + advanced(no_spray(16), 0)->still_water_level(), 1e-6f);
}

TEST(Placement, TheLinesFollowACurvedCoast) {
  const float radius = 20.0f;  // the synthetic flume is 6 m: no fold
  FrameGeometry a, b;
  View all;
  all.cull = false;
  const WaveSettings s = no_spray(64);
  ASSERT_TRUE(advanced(s, 150)->build(all, a).ok());
  const WavePlacement p = bay(radius, 3.0f);
  ASSERT_TRUE(advanced(s, 150, &p)->build(all, b).ok());
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  testing::expect_sane(b);
  double outward = 0;
  for (size_t i = 0; i < a.vertices.size(); ++i) {
    const SurfaceVertex &u = a.vertices[i], &v = b.vertices[i];
    // Flume x is the distance in from the arc towards its centre; z the arc length.
    const float r = std::hypot(v.px - radius, v.pz);
    ASSERT_NEAR(r, radius - u.px, 2e-3f) << i;
    // Arc length (the spline through 17 points of the arc is within a mm of the circle).
    ASSERT_NEAR(std::atan2(v.pz, radius - v.px) * radius, u.pz, 2e-3f) << i;
    ASSERT_EQ(v.py, u.py);
    outward += v.ny;
  }
  EXPECT_GT(outward / double(b.vertices.size()), 0.8);  // still facing up
}

TEST(Placement, RefusesBadPlacements) {
  auto w = make_instance(beach(), no_spray(64));
  const auto refused = [&](const WavePlacement& p, const char* names) {
    const Status s = w->set_placement(p);
    EXPECT_FALSE(s.ok());
    EXPECT_NE(s.message().find(names), std::string::npos) << s.message();
  };
  WavePlacement p;
  p.position[1] = NAN;
  refused(p, "position[1]");
  p = {};
  p.heading = INFINITY;
  refused(p, "heading");
  p = {};
  p.coast = {{0, 0}};
  refused(p, "at least two points");
  p.coast = {{0, 0}, {0, 1}, {0, 1}, {0, 2}};
  refused(p, "coast[2] repeats coast[1]");
  p.coast = {{0, 0}, {NAN, 1}};
  refused(p, "coast[1] is not finite");
  p.coast = {{0, 0}, {0, 0.5f}};
  refused(p, "lines need");
  refused(bay(4.0f, 3.0f), "radius of curvature");  // tighter than the 6 m flume
  p = {};
  p.taper.offshore = -1;
  refused(p, "taper.offshore");
  // A refused placement leaves the old one.
  EXPECT_TRUE(w->placement().coast.empty());
  EXPECT_TRUE(w->set_placement(bay(12.0f, 2.0f)).ok());
}

// The height of the built mesh at (x, z): the highest triangle over that point, or NaN.
float mesh_height(const FrameGeometry& g, float x, float z) {
  float best = NAN;
  for (size_t t = 0; t + 2 < g.indices.size(); t += 3) {
    const SurfaceVertex &a = g.vertices[g.indices[t]], &b = g.vertices[g.indices[t + 1]],
                        &c = g.vertices[g.indices[t + 2]];
    const float d = (b.px - a.px) * (c.pz - a.pz) - (c.px - a.px) * (b.pz - a.pz);
    if (std::abs(d) < 1e-12f) continue;
    const float u = ((x - a.px) * (c.pz - a.pz) - (c.px - a.px) * (z - a.pz)) / d;
    const float v = ((b.px - a.px) * (z - a.pz) - (x - a.px) * (b.pz - a.pz)) / d;
    if (u < 0 || v < 0 || u + v > 1) continue;
    const float y = a.py + u * (b.py - a.py) + v * (c.py - a.py);
    if (!(y <= best)) best = y;
  }
  return best;
}

struct HeightError {
  double max = 0, rms = 0;
  int points = 0;
};

// Queries against the mesh over a grid of the wave (inside its first and last line).
HeightError height_error(const WavePlacement* p) {
  const WaveSettings s = no_spray(64);
  auto w = advanced(s, 180, p);
  FrameGeometry g;
  View all;
  all.cull = false;
  EXPECT_TRUE(w->build(all, g).ok());
  const WorldBox box = w->frame_bounds();
  HeightError e;
  double sum = 0;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 24; ++j) {
      const float x = box.lo[0] + (box.hi[0] - box.lo[0]) * (float(i) + 0.5f) / 60;
      const float z = box.lo[2] + (box.hi[2] - box.lo[2]) * (float(j) + 0.5f) / 24;
      const float hm = mesh_height(g, x, z);
      bool on = false;
      const Result<float> hq = w->water_height(x, z, &on);
      EXPECT_TRUE(hq.ok());
      if (std::isnan(hm) || !on) continue;
      const double d = std::abs(double(hq.value()) - hm);
      e.max = std::max(e.max, d);
      sum += d * d;
      ++e.points;
    }
  e.rms = e.points ? std::sqrt(sum / e.points) : 0;
  return e;
}

TEST(WaterQueries, HeightsMatchTheBuiltMesh) {
  const HeightError straight = height_error(nullptr);
  const WavePlacement p = bay(20.0f, 2.0f);
  const HeightError curved = height_error(&p);
  std::printf(
      "query height - mesh height: straight max %.2e RMS %.2e m (%d points); bay max %.2e RMS %.2e "
      "m (%d)\n",
      straight.max, straight.rms, straight.points, curved.max, curved.rms, curved.points);
  EXPECT_GT(straight.points, 500);
  EXPECT_GT(curved.points, 300);
  EXPECT_LT(straight.max, 1e-3);
  EXPECT_LT(curved.max, 1e-3);
}

TEST(WaterQueries, OffTheWaveIsStillWaterAndSaysSo) {
  const WavePlacement p = bay(20.0f, 2.0f);
  auto w = advanced(no_spray(32), 0, &p);  // before the first advance: t = 0, a valid time
  bool on = true;
  const Result<float> h = w->water_height(-50.0f, -50.0f, &on);
  ASSERT_TRUE(h.ok());
  EXPECT_FALSE(on);
  EXPECT_EQ(h.value(), w->still_water_level());
  const Result<WaterSample> s = w->sample_water(-50.0f, 3.0f);
  ASSERT_TRUE(s.ok());
  EXPECT_FALSE(s->on_wave);
  EXPECT_EQ(s->normal, (std::array<float, 3>{0, 1, 0}));
  EXPECT_EQ(s->velocity, (std::array<float, 3>{}));
  // On the wave at t = 0.
  EXPECT_TRUE(w->water_height(1.5f, 0.2f, &on).ok());
  EXPECT_TRUE(on);
}

TEST(WaterQueries, BatchMatchesSingleAndRefusesBadInput) {
  auto w = advanced(no_spray(32), 100);
  std::vector<std::array<float, 2>> xz;
  for (int i = 0; i < 200; ++i) xz.push_back({-1.0f + 0.04f * float(i), 0.003f * float(i)});
  std::vector<WaterSample> out(xz.size());
  std::vector<float> heights(xz.size());
  std::vector<uint8_t> on(xz.size());
  ASSERT_TRUE(w->sample_water(xz, out).ok());
  ASSERT_TRUE(w->water_heights(xz, heights, on).ok());
  int on_wave = 0, moving = 0;
  for (size_t i = 0; i < xz.size(); ++i) {
    const Result<WaterSample> one = w->sample_water(xz[i][0], xz[i][1]);
    ASSERT_EQ(out[i].height, one->height);
    ASSERT_EQ(out[i].normal, one->normal);
    ASSERT_EQ(out[i].velocity, one->velocity);
    ASSERT_EQ(heights[i], one->height);
    ASSERT_EQ(bool(on[i]), one->on_wave);
    ASSERT_EQ(w->surface_normal(xz[i][0], xz[i][1]).value(), one->normal);
    ASSERT_EQ(w->water_velocity(xz[i][0], xz[i][1]).value(), one->velocity);
    const auto& n = one->normal;
    ASSERT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0f, 1e-5f);
    ASSERT_TRUE(std::isfinite(one->velocity[0]) && std::isfinite(one->velocity[1]));
    on_wave += one->on_wave;
    moving += std::abs(one->velocity[1]) > 1e-3f;
  }
  EXPECT_GT(on_wave, 100);
  EXPECT_GT(moving, 5);  // the crest moves
  // Bad input: a named point or span, and nothing written.
  std::vector<float> untouched(xz.size(), -7.0f);
  xz[17][1] = NAN;
  Status st = w->water_heights(xz, untouched);
  EXPECT_NE(st.message().find("xz[17]"), std::string::npos) << st.message();
  EXPECT_TRUE(std::all_of(untouched.begin(), untouched.end(), [](float h) { return h == -7.0f; }));
  xz[17][1] = 0;
  st = w->water_heights(xz, std::span<float>(untouched).first(10));
  EXPECT_NE(st.message().find("heights holds 10"), std::string::npos) << st.message();
  EXPECT_TRUE(std::all_of(untouched.begin(), untouched.end(), [](float h) { return h == -7.0f; }));
  EXPECT_FALSE(w->water_height(INFINITY, 0).ok());
  EXPECT_NE(w->surface_normal(0, NAN).status().message().find("surface_normal"), std::string::npos);
}

// Every vertex of every build in both boxes, over a whole loop of the segment.
void expect_in_bounds(const WavePlacement* p) {
  WaveSettings s = no_spray(48);
  auto w = advanced(s, 0, p);
  const WorldBox loop = w->loop_bounds();
  FrameGeometry g;
  View all;
  all.cull = false;
  for (int f = 0; f < 420; f += 3) {  // the synthetic loop is 400 stored frames at 120 Hz
    w->advance(3.0 / 60);
    const WorldBox now = w->frame_bounds();
    ASSERT_TRUE(w->build(all, g).ok());
    for (const SurfaceVertex& v : g.vertices) {
      const float q[3] = {v.px, v.py, v.pz};
      for (int a = 0; a < 3; ++a) {
        ASSERT_GE(q[a], now.lo[a]) << "axis " << a << " frame " << f;
        ASSERT_LE(q[a], now.hi[a]) << "axis " << a << " frame " << f;
        ASSERT_GE(q[a], loop.lo[a]);
        ASSERT_LE(q[a], loop.hi[a]);
      }
    }
    for (int a = 0; a < 3; ++a) {
      ASSERT_LE(loop.lo[a], now.lo[a]);
      ASSERT_GE(loop.hi[a], now.hi[a]);
    }
  }
}

TEST(Bounds, EveryBuiltVertexLiesInTheFrameAndLoopBoxes) {
  expect_in_bounds(nullptr);
  WavePlacement p = bay(15.0f, 2.0f);
  p.position = {100.0f, -3.0f, 40.0f};
  p.heading = -2.0f;
  p.taper = {0.3f, 0.5f};
  expect_in_bounds(&p);
}

TEST(EdgeTaper, TheOpenEdgesMeetStillWater) {
  WavePlacement p;
  p.taper = {0.2f, 0.4f};
  auto w = advanced(no_spray(32), 150, &p);
  FrameGeometry g;
  View all;
  all.cull = false;
  ASSERT_TRUE(w->build(all, g).ok());
  testing::expect_sane(g);
  const float level = w->still_water_level(), last_z = 31 * 0.02f;
  float x_first = INFINITY;
  for (const SurfaceVertex& v : g.vertices) x_first = std::min(x_first, v.px);
  int ends = 0, far_inside = 0;
  for (const SurfaceVertex& v : g.vertices) {
    if (v.pz == 0.0f || v.pz == last_z) {  // the first and last lines: flat at still water
      ASSERT_NEAR(v.py, level, 1e-6f);
      ++ends;
    }
    far_inside +=
        v.pz > 0.25f && v.pz < last_z - 0.25f && v.px > 1.0f && std::abs(v.py - level) > 1e-3f;
  }
  EXPECT_GT(ends, 0);
  EXPECT_GT(far_inside, 0);  // beyond the taper the wave is untouched
  // The paddle-side end of every outline is at still water.
  for (size_t i = 0; i < g.vertices.size(); ++i)
    if (i == 0 || g.vertices[i].pz != g.vertices[i - 1].pz) {
      ASSERT_NEAR(g.vertices[i].py, level, 1e-6f) << i;
    }
  // The queries see the same taper.
  bool on = false;
  EXPECT_NEAR(w->water_height(1.5f, 0.0f, &on).value(), level, 1e-6f);
  EXPECT_TRUE(on);
  EXPECT_NEAR(w->water_height(x_first + 0.001f, 0.3f).value(), level, 1e-3f);
}

TEST(CallerBuffers, BuildIntoSpansMatchesBuildAndRefusesShortSpans) {
  WaveSettings s = default_wave_settings();
  s.lines = 48;
  WavePlacement p = bay(15.0f, 2.0f);
  p.taper = {0.2f, 0.3f};
  auto a = advanced(s, 200, &p), b = advanced(s, 200, &p);
  FrameGeometry g;
  ASSERT_TRUE(a->build(View{}, g).ok());
  const FrameCounts most = b->output_bounds();
  const FrameCounts before_create = WaveInstance::output_bounds(*beach(), s);
  EXPECT_GE(before_create.vertices, most.vertices);
  EXPECT_GE(before_create.indices, most.indices);
  EXPECT_EQ(before_create.sprites, most.sprites);
  std::vector<SurfaceVertex> v(most.vertices);
  std::vector<uint32_t> idx(most.indices, 7u);
  std::vector<SpraySprite> sprites(most.sprites);
  std::vector<std::array<float, 3>> vel(most.vertices);
  // Too short: named, nothing written.
  FrameCounts written;
  FrameSpans short_indices{v, std::span<uint32_t>(idx).first(most.indices - 1), sprites, {}};
  Status st = b->build_into(View{}, short_indices, written);
  EXPECT_NE(st.message().find("indices holds"), std::string::npos) << st.message();
  EXPECT_TRUE(std::all_of(idx.begin(), idx.end(), [](uint32_t i) { return i == 7u; }));
  st = b->build_into(View{}, FrameSpans{v, idx, sprites, std::span(vel).first(3)}, written);
  EXPECT_NE(st.message().find("velocities holds 3"), std::string::npos) << st.message();
  // Exactly the bound: the same frame as build().
  FrameStats stats;
  ASSERT_TRUE(b->build_into(View{}, FrameSpans{v, idx, sprites, vel}, written, &stats).ok());
  ASSERT_EQ(written.vertices, g.vertices.size());
  ASSERT_EQ(written.indices, g.indices.size());
  ASSERT_EQ(written.sprites, g.sprites.size());
  EXPECT_EQ(stats.vertices, g.stats.vertices);
  EXPECT_EQ(std::memcmp(v.data(), g.vertices.data(), g.vertices.size() * sizeof(SurfaceVertex)), 0);
  EXPECT_TRUE(std::equal(g.indices.begin(), g.indices.end(), idx.begin()));
  EXPECT_EQ(std::memcmp(sprites.data(), g.sprites.data(), g.sprites.size() * sizeof(SpraySprite)),
            0);
  // Velocities: normal to the surface, moving where the crest moves, still at the tapered ends.
  int moving = 0;
  for (size_t i = 0; i < written.vertices; ++i) {
    const auto& u = vel[i];
    ASSERT_TRUE(std::isfinite(u[0]) && std::isfinite(u[1]) && std::isfinite(u[2]));
    const SurfaceVertex& q = v[i];
    const float speed = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    ASSERT_NEAR(std::abs(u[0] * q.nx + u[1] * q.ny + u[2] * q.nz), speed, 1e-4f + 1e-3f * speed);
    moving += speed > 1e-2f;
  }
  EXPECT_GT(moving, 10);
  EXPECT_EQ(vel[0], (std::array<float, 3>{0, 0, 0}));  // line 0 lies at still water
}

}  // namespace
}  // namespace breakwave
