// WaveInstance::create on the crafted assets of issue 15: its work is O(n log n) in the
// asset (counted, not timed), its memory is estimated and refused over settings.limits before
// anything large is allocated, and what it accepts builds finite geometry.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>

#include "breakwave/wave_instance.hpp"
#include "crafted_assets.hpp"
#include "instance_helpers.hpp"
#include "synthetic_asset.hpp"
#include "wave_instance_impl.hpp"

namespace breakwave {
namespace {

std::shared_ptr<const Asset> asset_of(AssetData d) {
  auto a = Asset::from_data(std::move(d));
  EXPECT_TRUE(a.ok()) << a.status().message();
  return a ? a.value() : nullptr;
}

std::shared_ptr<const Asset> crafted(const std::string& name) {
  for (const test::CraftedFile& f : test::crafted_files())
    if (f.name == name) {
      auto a = Asset::load_memory(f.bytes, name);
      EXPECT_TRUE(a.ok()) << a.status().message();
      return a ? a.value() : nullptr;
    }
  ADD_FAILURE() << "no crafted file " << name;
  return nullptr;
}

double n_log_n(double n) { return n * std::max(1.0, std::log2(n)); }

// Distance from p to the segment ab.
float segment_distance(Vec2f p, Vec2f a, Vec2f b) {
  const float dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const float t =
      len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0f, 1.0f) : 0.0f;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

TEST(CreateCost, DecimationOfAZigzagIsNLogNAndStaysWithinTolerance) {
  std::vector<uint8_t> keep;
  std::vector<std::pair<uint32_t, uint32_t>> stack;
  for (uint32_t n : {10000u, 40000u, 200000u}) {
    SCOPED_TRACE(n);
    const std::vector<Vec2f> o = test::zigzag_asset(n).frames[0].outline;
    const float tolerance =
        0.001f;  // below the zigzag's 2 cm: textbook DP keeps every vertex in n^2 / 2 tests
    const uint64_t work = decimate_outline(o, tolerance, keep, stack);
    EXPECT_LE(double(work), 65536 + 16 * n_log_n(n)) << work;
    // Every dropped vertex lies within the tolerance of the kept polyline around it.
    ASSERT_TRUE(keep.front() && keep.back());
    uint32_t last = 0;
    for (uint32_t i = 1; i < n; ++i) {
      if (!keep[i]) continue;
      for (uint32_t j = last + 1; j < i; ++j)
        ASSERT_LE(segment_distance(o[j], o[last], o[i]), tolerance) << j;
      last = i;
    }
  }
}

TEST(CreateCost, DecimationOfTheBeachNeverLeavesTheExactPath) {
  // A 300-vertex outline needs at most 300^2 / 2 tests, below the fixed part of the budget
  // (2^16), so the LOD figures measured on the synthetic beach (lod_error) are unchanged.
  const AssetData d = testing::make_synthetic_asset_data();
  std::vector<uint8_t> keep;
  std::vector<std::pair<uint32_t, uint32_t>> stack;
  for (const AssetFrame& f : d.frames) {
    ASSERT_LE(f.outline.size() * f.outline.size() / 2, 65536u);
    EXPECT_LE(decimate_outline(f.outline, 0.005f, keep, stack),
              f.outline.size() * f.outline.size() / 2);
  }
}

// The foam sum over every candidate (the definition, no search structure).
std::vector<float> brute_force_foam(std::span<const Vec2f> p,
                                    std::span<const SplashParticle> splash, const FoamSettings& s) {
  std::vector<float> foam(p.size());
  const float R2 = s.splash_radius * s.splash_radius;
  for (size_t i = 0; i < p.size(); ++i) {
    double sum = 0;
    for (const SplashParticle& q : splash) {
      const float d2 = (q.x - p[i].x) * (q.x - p[i].x) + (q.y - p[i].y) * (q.y - p[i].y);
      if (d2 < R2) sum += (1 - d2 / R2) * (1 - d2 / R2);
    }
    foam[i] = std::min(1.0f, float(sum / s.splash_full));
  }
  return foam;
}

TEST(CreateCost, FoamOfDenseSplashIsBoundedAndClose) {
  FoamSettings s;
  s.lip_spread = 1e-9f;  // no lip foam: only the splash term
  s.splash_full = 1e5f;  // unsaturated, so the sum itself is compared
  std::vector<uint32_t> order;
  for (uint32_t n : {2000u, 20000u}) {
    SCOPED_TRACE(n);
    const AssetData d = test::dense_splash_asset(n, n);
    const AssetFrame& f = d.frames[0];
    std::vector<float> foam(n);
    const uint64_t work = outline_foam(f.outline, f.splash, s, order, foam);
    // The exact sum would visit n x n pairs; the bound is linear with a constant of 19 x 18
    // cells a vertex, plus the counting pass's binary searches.
    EXPECT_LE(double(work), 2.0 * 19 * 18 * n + 8 * n_log_n(2.0 * n)) << work;
    if (n > 2000) continue;  // the brute force is n^2
    const std::vector<float> exact = brute_force_foam(f.outline, f.splash, s);
    for (uint32_t i = 0; i < n; i += 7) {
      // Merged candidates sit at their cell's centroid, at most R / 8 x sqrt(2) / 2 away.
      EXPECT_NEAR(foam[i], exact[i], 0.15 * exact[i] + 1e-6) << i;
      EXPECT_GT(foam[i], 0.0f);
    }
  }
}

TEST(CreateCost, FoamOfTheBeachIsTheExactSum) {
  const AssetData d = testing::make_synthetic_asset_data();
  FoamSettings s;
  s.lip_spread = 1e-9f;  // lip foam only where the outline runs backwards
  std::vector<uint32_t> order;
  size_t with_foam = 0;
  for (size_t fi = 0; fi < d.frames.size(); fi += 10) {
    const AssetFrame& f = d.frames[fi];
    std::vector<float> foam(f.outline.size());
    const uint64_t work = outline_foam(f.outline, f.splash, s, order, foam);
    EXPECT_LE(work, (uint64_t(1) << 20) + 64 * (f.outline.size() + f.splash.size()));
    std::vector<float> lip(f.outline.size());  // the overturned vertices' own foam
    outline_foam(f.outline, {}, s, order, lip);
    const std::vector<float> exact = brute_force_foam(f.outline, f.splash, s);
    for (size_t i = 0; i < foam.size(); ++i) {
      ASSERT_NEAR(foam[i], std::max(lip[i], exact[i]), 1e-5f) << fi << " " << i;
      with_foam += foam[i] > 0;
    }
  }
  EXPECT_GT(with_foam, 0u);
}

TEST(CreateCost, HugeCountsAreRefusedNamingTheLimit) {
  const std::shared_ptr<const Asset> a = crafted("huge-counts");  // 891 bytes
  ASSERT_TRUE(a);
  EXPECT_EQ(a->max_outline_vertices(), 1u << 20);
  EXPECT_EQ(a->max_splash_particles(), 5u << 18);
  WaveSettings s;
  auto r = WaveInstance::create(a, s);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("limits.max_splash_particles"), std::string::npos)
      << r.status().message();
  s.limits.max_splash_particles = 8u << 20;
  r = WaveInstance::create(a, s);  // 256 lines x 2^20 vertices
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("limits.max_line_vertices"), std::string::npos)
      << r.status().message();
  // At 4 lines the stateless spray keeps no per-line emitter state (the old code reserved
  // 2 x lines x max splash emitters, 3.5 GB here), so the estimate is under the default limit
  // and create pays it; with the limit below the estimate it is refused before allocating.
  s.lines = 4;
  // The estimate counts the spray's sources of every stored frame (under 4 x their size as
  // push_back grows them), a threshold and a record per line, the frame index and the flights.
  const CreateCost c = estimate_create_cost(*a, s);
  const uint64_t window =
      spray_window_ticks(s.spray, std::sqrt(double(s.world_scale)), 1 / s.tick_hz);
  EXPECT_EQ(c.spray_bytes, 4 * sizeof(SpraySystem::Source) * a->total_splash_particles() +
                               4 * (4 + spray_record_bytes(window)) + 4 * (a->frame_count() + 1) +
                               20 * window);
  EXPECT_LT(c.bytes, s.limits.max_create_bytes);
  s.limits.max_create_bytes = c.bytes - 1;
  r = WaveInstance::create(a, s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::out_of_memory);
  EXPECT_NE(r.status().message().find("spray state"), std::string::npos) << r.status().message();
  EXPECT_NE(r.status().message().find("limits.max_create_bytes"), std::string::npos)
      << r.status().message();
  EXPECT_EQ(c.line_vertices, 4u << 20);
  s.limits.max_outline_vertices = 1000;
  EXPECT_NE(WaveInstance::create(a, s).status().message().find("limits.max_outline_vertices"),
            std::string::npos);
}

// Indices are 32-bit: the budget refuses a mesh whose indices they cannot address before
// create allocates (create's buffers hold lines x max_outline_vertices, the budget's
// line_vertices, so create needs no check of its own), and only such a mesh.
TEST(CreateCost, MeshesPast32BitIndicesAreRefusedByTheBudget) {
  const std::shared_ptr<const Asset> a = crafted("huge-counts");  // 2^20 vertices a frame
  ASSERT_TRUE(a);
  WaveSettings s;
  s.limits.max_splash_particles = 8u << 20;
  s.limits.max_line_vertices = UINT64_MAX;
  s.lines = 683;  // 6 x 683 x 2^20 indices > UINT32_MAX
  auto r = WaveInstance::create(a, s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::invalid_argument);
  EXPECT_NE(r.status().message().find("32-bit indices"), std::string::npos) << r.status().message();
  s.lines = 682;  // 6 x 682 x 2^20 <= UINT32_MAX: addressable, refused for its memory instead
  r = WaveInstance::create(a, s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::out_of_memory);
  EXPECT_EQ(r.status().message().find("32-bit"), std::string::npos) << r.status().message();
}

TEST(CreateCost, TheEstimateCoversWhatCreateAllocates) {
  // The estimate is an upper bound: with the limit at the estimate create succeeds, and the
  // estimate scales with lines x vertices.
  const std::shared_ptr<const Asset> beach = testing::make_synthetic_asset();
  WaveSettings s;
  const CreateCost c = estimate_create_cost(*beach, s);
  EXPECT_EQ(c.line_vertices, 256 * beach->max_outline_vertices());
  EXPECT_LT(c.bytes, 64u << 20);  // the default beach at defaults: tens of MiB
  s.limits.max_create_bytes = c.bytes;
  EXPECT_TRUE(WaveInstance::create(beach, s).ok());
  s.limits.max_create_bytes = c.bytes - 1;
  EXPECT_EQ(WaveInstance::create(beach, s).status().code(), StatusCode::out_of_memory);
}

TEST(CreateCost, ZigzagsCreateOrAreRefusedByTheirSize) {
  WaveSettings s;
  s.lines = 16;
  s.lod.decimation_tolerance = 0.001f;
  auto w = testing::make_instance(crafted("zigzag-40k"), s);
  ASSERT_TRUE(w);
  FrameGeometry g;
  ASSERT_TRUE(w->build(View{}, g).ok());
  testing::expect_sane(g);
  // A million vertices at 16 lines is over the default 1 GiB.
  auto r = WaveInstance::create(asset_of(test::zigzag_asset(1000000)), s);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("limits.max_create_bytes"), std::string::npos)
      << r.status().message();
}

TEST(CreateCost, CoordinatesAFloatBuildCannotHoldAreRefused) {
  AssetData d = test::zigzag_asset(200);
  d.meta.domain_min = {-1e6f, -1e6f};
  d.meta.domain_max = {1e6f, 1e6f};  // margin 2e6: points reach 3e6 m
  for (Vec2f& p : d.frames[0].outline) p = {p.x + 9.9e5f, p.y - 9.9e5f};
  const std::shared_ptr<const Asset> far = asset_of(d);
  WaveSettings s;
  s.lines = 8;
  s.world_scale = 1e6f;
  auto r = WaveInstance::create(far, s);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("world_scale"), std::string::npos) << r.status().message();
  s.world_scale = 300;  // 3e6 m x 300 = 9e8 m: accepted, and every vertex of the builds is finite
  auto w = testing::make_instance(far, s);
  ASSERT_TRUE(w);
  FrameGeometry g;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(w->advance(0.05).ok());
    ASSERT_TRUE(w->build(View{}, g).ok());
    testing::expect_sane(g);
  }
  s = {};
  s.line_spacing = 1e30f;
  EXPECT_NE(WaveInstance::create(far, s).status().message().find("line_spacing"),
            std::string::npos);
}

}  // namespace
}  // namespace breakwave
