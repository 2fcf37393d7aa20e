#include "tiling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <vector>

namespace breakwave {
namespace {

struct Tiled {
  std::vector<uint32_t> tri;
  std::vector<CrossEdge> edges;
};

constexpr uint32_t kBaseA = 1000, kBaseB = 5000;

Tiled tile(const std::vector<Vec2f>& a, const std::vector<Vec2f>& b,
           TilingWeights w = TilingWeights::ekoule, bool partition = true) {
  TilingScratch scratch;
  Tiled t;
  t.tri.assign(3 * strip_triangle_count(a.size(), b.size()), ~0u);
  t.edges.assign(strip_edge_count(a.size(), b.size()), CrossEdge{~0u, ~0u});
  tile_strip(a, b, kBaseA, kBaseB, TilingOptions{w, partition}, scratch, t.tri.data(),
             t.edges.data());
  return t;
}

// Every triangle joins the two outlines only (two vertices on one, one on the other), and
// every edge of both outlines lies in exactly one triangle.
void expect_watertight(const std::vector<Vec2f>& a, const std::vector<Vec2f>& b, const Tiled& t) {
  std::map<std::pair<uint32_t, uint32_t>, int> uses;
  const auto on_a = [&](uint32_t v) { return v >= kBaseA && v < kBaseA + a.size(); };
  const auto on_b = [&](uint32_t v) { return v >= kBaseB && v < kBaseB + b.size(); };
  for (size_t i = 0; i < t.tri.size(); i += 3) {
    int na = 0, nb = 0;
    for (int c = 0; c < 3; ++c) {
      na += on_a(t.tri[i + c]);
      nb += on_b(t.tri[i + c]);
    }
    ASSERT_EQ(na + nb, 3) << "triangle " << i / 3 << " has a vertex of neither outline";
    ASSERT_TRUE((na == 2 && nb == 1) || (na == 1 && nb == 2)) << "triangle " << i / 3;
    for (int c = 0; c < 3; ++c) {
      const uint32_t u = t.tri[i + c], v = t.tri[i + (c + 1) % 3];
      if (u == v) FAIL() << "degenerate triangle " << i / 3;
      if ((on_a(u) && on_a(v)) || (on_b(u) && on_b(v))) ++uses[{std::min(u, v), std::max(u, v)}];
    }
  }
  for (uint32_t i = 0; i + 1 < a.size(); ++i) {
    const auto it = uses.find({kBaseA + i, kBaseA + i + 1});
    EXPECT_TRUE(it != uses.end() && it->second == 1) << "edge " << i << " of outline a";
  }
  for (uint32_t j = 0; j + 1 < b.size(); ++j) {
    const auto it = uses.find({kBaseB + j, kBaseB + j + 1});
    EXPECT_TRUE(it != uses.end() && it->second == 1) << "edge " << j << " of outline b";
  }
  EXPECT_EQ(uses.size(), a.size() + b.size() - 2)
      << "no edge joins non-adjacent vertices of one outline";
}

std::vector<Vec2f> wave(uint32_t n, float crest, float amp) {
  std::vector<Vec2f> p;
  for (uint32_t i = 0; i < n; ++i) {
    const float x = 6.0f * float(i) / float(n - 1);
    p.push_back({x, 0.5f + amp * std::exp(-(x - crest) * (x - crest) / 0.2f)});
  }
  return p;
}

// A wave whose lip curls over: forward over the top, down, and back underneath.
std::vector<Vec2f> plunging(float crest, float radius, uint32_t lip_n, uint32_t n_side = 60) {
  std::vector<Vec2f> p;
  const float top = 0.65f;
  for (uint32_t i = 0; i < n_side; ++i) {
    const float x = crest * float(i) / float(n_side);
    p.push_back({x, 0.5f + 0.15f * std::exp(-(x - crest) * (x - crest) / 0.25f)});
  }
  for (uint32_t i = 0; i <= lip_n; ++i) {
    const float u = float(i) / float(lip_n);
    const float th = std::numbers::pi_v<float> * (0.5f - 1.5f * u);
    const float r = radius * (1.0f - 0.5f * u);
    p.push_back({crest + radius + r * std::cos(th), top - radius + r * std::sin(th)});
  }
  const float fx = crest + 0.3f * radius, ft = top - 3 * radius;
  for (uint32_t i = 0; i < n_side; ++i) {
    const float x = fx + (6.0f - fx) * float(i) / float(n_side - 1);
    const float s = (x - fx) / 0.25f;
    p.push_back({x, 0.5f + (ft - 0.5f) * std::exp(-s * s)});
  }
  return p;
}

TEST(Tiling, SimilarOutlinesAreWatertight) {
  const auto a = wave(300, 3.0f, 0.15f), b = wave(300, 3.02f, 0.15f);
  expect_watertight(a, b, tile(a, b));
}

TEST(Tiling, VeryDifferentVertexCounts) {
  const auto a = wave(400, 3.0f, 0.15f), b = wave(5, 3.0f, 0.15f);
  expect_watertight(a, b, tile(a, b));
  expect_watertight(b, a, tile(b, a));
}

TEST(Tiling, LipInOnlyOneOutline) {
  const auto a = plunging(3.0f, 0.05f, 40), b = wave(120, 3.0f, 0.15f);
  expect_watertight(a, b, tile(a, b));
  expect_watertight(b, a, tile(b, a));
  const auto c = plunging(3.1f, 0.03f, 20);
  expect_watertight(a, c, tile(a, c));
}

TEST(Tiling, DegenerateOutlines) {
  const std::vector<Vec2f> one = {{1, 1}}, two = {{0, 0}, {1, 0}};
  const auto w = wave(50, 3.0f, 0.1f);
  expect_watertight(one, w, tile(one, w));
  expect_watertight(w, one, tile(w, one));
  expect_watertight(one, one, tile(one, one));
  expect_watertight(two, one, tile(two, one));
  // Zero total weight: every point the same.
  const std::vector<Vec2f> same(7, Vec2f{2, 2});
  expect_watertight(same, w, tile(same, w));
  expect_watertight(same, same, tile(same, same));
  // Duplicate points and a vertical spike.
  std::vector<Vec2f> dup = w;
  dup.insert(dup.begin() + 10, 3, dup[10]);
  std::vector<Vec2f> spike = w;
  spike.insert(spike.begin() + 25, {{spike[25].x, 5.0f}, {spike[25].x, spike[25].y}});
  expect_watertight(dup, spike, tile(dup, spike));
  expect_watertight(spike, dup, tile(spike, dup));
  // Outlines that run backwards (right to left) entirely.
  std::vector<Vec2f> back(w.rbegin(), w.rend());
  expect_watertight(back, w, tile(back, w));
  // Empty outlines give nothing.
  EXPECT_EQ(strip_triangle_count(0, 10), 0u);
  EXPECT_EQ(strip_edge_count(10, 0), 0u);
}

TEST(Tiling, Deterministic) {
  const auto a = plunging(3.0f, 0.05f, 40), b = plunging(3.05f, 0.02f, 10);
  const Tiled x = tile(a, b), y = tile(a, b);
  EXPECT_EQ(x.tri, y.tri);
}

TEST(Tiling, WeightsAreNormalisedAndMonotone) {
  const auto a = plunging(3.0f, 0.05f, 40);
  TilingScratch s;
  std::vector<float> w(a.size());
  for (TilingWeights m : {TilingWeights::ekoule, TilingWeights::arc_length}) {
    chain_weights(a, m, s, w);
    EXPECT_EQ(w.front(), 0.0f);
    EXPECT_EQ(w.back(), 1.0f);
    for (size_t i = 1; i < w.size(); ++i) EXPECT_LE(w[i - 1], w[i]);
  }
}

// Folded (inverted) triangles, as in the contour-tiling literature: with outline b lying
// wholly above outline a, every triangle of a proper tiling, projected onto the xy plane, turns
// clockwise (b is on the left of a's direction of travel); one that turns the other way lies
// folded back over its neighbours.
int folded(const std::vector<Vec2f>& a, const std::vector<Vec2f>& b, const Tiled& t) {
  const auto at = [&](uint32_t v) { return v >= kBaseB ? b[v - kBaseB] : a[v - kBaseA]; };
  int count = 0;
  for (size_t i = 0; i < t.tri.size(); i += 3) {
    const Vec2f p = at(t.tri[i]), q = at(t.tri[i + 1]), r = at(t.tri[i + 2]);
    if ((q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x) > 1e-9f) ++count;
  }
  return count;
}

TEST(Tiling, EkouleWeightsAvoidFoldsThatArcLengthMakes) {
  // a: a flat surface with a deep narrow notch; b: a flat surface just above it. Tiled as one
  // segment pair (the F = 1 partition would slice the notch and hide the weights), plain arc
  // length gives the notch walls a large share of a's weight, so b's vertices far from the
  // notch are tied to the walls from the wrong side; Ekoule's hull projection squeezes the
  // notch into its neck.
  std::vector<Vec2f> a;
  for (float x = 0; x < 4.8f; x += 0.25f) a.push_back({x, 0});
  a.push_back({4.9f, 0});
  for (int i = 1; i <= 12; ++i) a.push_back({4.9f + 0.1f * float(i) / 12, -3.0f * float(i) / 12});
  for (int i = 11; i >= 1; --i) a.push_back({5.1f - 0.1f * float(i) / 12, -3.0f * float(i) / 12});
  a.push_back({5.1f, 0});
  for (float x = 5.25f; x <= 10.0f; x += 0.25f) a.push_back({x, 0});
  std::vector<Vec2f> b;
  for (float x = 0; x <= 10.0f; x += 0.5f) b.push_back({x, 0.3f});
  const Tiled ek = tile(a, b, TilingWeights::ekoule, false),
              len = tile(a, b, TilingWeights::arc_length, false);
  expect_watertight(a, b, ek);
  expect_watertight(a, b, len);
  const int f_ek = folded(a, b, ek), f_len = folded(a, b, len);
  std::printf("folded triangles on the concave pair: ekoule %d, arc length %d (of %zu)\n", f_ek,
              f_len, ek.tri.size() / 3);
  EXPECT_EQ(f_ek, 0);
  EXPECT_GT(f_len, 0);
  // With the partition on, the result is watertight too.
  expect_watertight(a, b, tile(a, b));
}

}  // namespace
}  // namespace breakwave
