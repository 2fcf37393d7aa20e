// The ground or wharf mesh: a 2D profile extruded along z; and the world around the wave
// (the ground continued beyond the slab).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "breakwave/asset.hpp"

namespace breakwave::engine::detail {

struct GroundVertex {
  float px, py, pz;
  float nx, ny, nz;
};

// Appends four vertices and two triangles per profile segment and z band [z_breaks[k],
// z_breaks[k+1]], with the segment's own normal (so a wharf's wall and deck keep a sharp edge). The
// normal is the profile tangent turned left: up for a floor running along +x, towards -x (the
// water) for a wall rising at the shore end. Degenerate (zero-length) segments are skipped.
// `normals`, when given (one per profile point, unit), replaces the segment's normal at the
// points where it is not {0, 0} (smooth_normals).
void build_ground_mesh(std::span<const Vec2f> profile, float scale, std::span<const float> z_breaks,
                       std::vector<GroundVertex>& vertices, std::vector<uint32_t>& indices,
                       std::span<const Vec2f> normals = {});

// Shading normals for the profile's points: where the profile bends gently (by under 30
// degrees) at a point above `dry_y`, the normal of the chord between its two neighbours (the
// length-weighted mean of its segments' normals), so that a short steep piece between long
// gentle ones (the beach's baked berm, lit from behind by the default sun: a dark strip) and
// the dunes' facets read as one surface; {0, 0}, the segments' own normals, at corners (a
// wharf's wall) and at or below dry_y, where the ocean pass shades the bed per segment.
std::vector<Vec2f> smooth_normals(std::span<const Vec2f> profile, float dry_y);

// The slab only: one z band [z_min, z_max], into emptied vectors.
void build_ground_mesh(std::span<const Vec2f> profile, float scale, float z_min, float z_max,
                       std::vector<GroundVertex>& vertices, std::vector<uint32_t>& indices);

// Breaks around [lo, hi] that widen by twice each step outwards until `reach` beyond
// either end: lo - reach .. lo - step, lo, (`inner` equal pieces), hi, hi + step .. hi + reach.
// Cells near the wave stay small, so attributes interpolated over them stay precise, and
// a few dozen cells reach the horizon.
std::vector<float> widening_breaks(float lo, float hi, float step, float reach, int inner);

// The profile (world units) kept where the water reaches (x <= keep_x: the highest run-up)
// and continued inland as a shore a game shows instead of a flume's end: a 1:10 beach face,
// a gentle backshore and two rounded dunes (sizes in wave heights, `wave_height` [m]), then
// flat. The baked water never sees the difference. Unchanged when keep_x is not inside the
// profile.
std::vector<Vec2f> shore_profile(std::span<const Vec2f> world_profile, float keep_x,
                                 float wave_height);

// The profile (already in world units) continued flat beyond its first point by `reach`
// (offshore) and beyond its last (inland), in widening steps.
std::vector<Vec2f> continued_profile(std::span<const Vec2f> world_profile, float step, float reach);

}  // namespace breakwave::engine::detail
