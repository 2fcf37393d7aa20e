// Tiling the strip between two adjacent lines' outlines into triangles (paper sec. 3.2).
//
// The two outlines (each paddle to shore, possibly overturning) are cut into segment pairs
// at x positions where the vertical line crosses each outline exactly once (the F = 1
// partition); each segment pair is then tiled by the criterion of eq. (12): step along the
// outline whose normalised cumulative weight W stays closest to the other's. The weights are
// those of Ekoule, Peyrin & Odet (1991): vertices of concave sections are projected
// recursively onto the convex hull and w_i = |P'_i P'_{i+1}|, so a deep pocket or a curled
// lip in one outline does not pull the other outline's vertices into it (no folded
// triangles). Every edge of both outlines lies in exactly one triangle.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "breakwave/asset.hpp"
#include "breakwave/wave_settings.hpp"

namespace breakwave {

struct TilingOptions {
  TilingWeights weights = TilingWeights::ekoule;
  bool partition = true;  // false: tile the whole strip as one segment pair (for comparison)
};

// A tiling edge joining vertex a of the first outline and vertex b of the second (local indices).
struct CrossEdge {
  uint32_t a, b;
};

// Triangles of a strip: (na - 1) + (nb - 1) when both outlines have vertices, else 0.
inline uint32_t strip_triangle_count(size_t na, size_t nb) {
  return na && nb ? uint32_t(na - 1 + nb - 1) : 0;
}
// Cross edges of a strip: one more than its triangles when both outlines have vertices.
inline uint32_t strip_edge_count(size_t na, size_t nb) {
  return na && nb ? strip_triangle_count(na, nb) + 1 : 0;
}

// Working memory for tile_strip, reused across calls (grows only on first use).
class TilingScratch {
 public:
  void reserve(size_t max_vertices);

 private:
  friend struct TilingWork;
  std::vector<float> bound;  // suffix minima of x
  std::vector<uint32_t> clean_a, clean_b;
  std::vector<CrossEdge> cuts;
  std::vector<float> weight_a, weight_b;
  std::vector<Vec2f> projected;
  std::vector<uint32_t> order, hull, kept;
  std::vector<uint8_t> on_hull;
};

// Tiles the strip. Writes strip_triangle_count(na, nb) triangles to `triangles` (3 indices
// each: base_a + i for outline a, base_b + j for outline b; counter-clockwise seen from +y
// when a lies at smaller z than b) and strip_edge_count(na, nb) cross edges to `edges`.
// Deterministic; allocation-free once `scratch` has reserved max(na, nb).
void tile_strip(std::span<const Vec2f> a, std::span<const Vec2f> b, uint32_t base_a,
                uint32_t base_b, const TilingOptions& options, TilingScratch& scratch,
                uint32_t* triangles, CrossEdge* edges);

// The normalised cumulative weights W_0 = 0 .. W_m = 1 of the chain p (exposed for tests).
void chain_weights(std::span<const Vec2f> p, TilingWeights weights, TilingScratch& scratch,
                   std::span<float> w);

}  // namespace breakwave
