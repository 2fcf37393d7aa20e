// Foam that reads as foam: bright aerated water broken by holes of clear water, not a flat
// tint. The runtime's per-vertex foam (0..1) sets how much of a cellular (Worley) pattern
// is foam: where foam is low, a thin lace along the cells' borders (the residual foam on a
// bore's back); as it grows the lace thickens and brightens and the holes close, to a
// white sheet on the lip. The local cover wanders in patches, so the foam's edge breaks
// up. The cells are stretched along the flow, the way a breaker drags its foam into
// streaks, and lie in world space (in two planes, see foam_cover), so they are the same
// from frame to frame; where a cell is smaller than about two pixels the pattern
// gives way to its mean cover, so distant foam does not shimmer. No texture, so the lean
// path can use it too. u_foam_scale: cells per metre.
uniform float u_foam_scale;

// Two hashes of a lattice cell without sin() (on llvmpipe sin is a long polynomial per
// pixel): Dave Hoskins' "hash without sine" (hash22).
vec2 foam_hash2(vec2 c) {
  vec3 p = fract(vec3(c.xyx) * vec3(0.1031, 0.1030, 0.0973));
  p += dot(p, p.yzx + 33.33);
  return fract((p.xx + p.yz) * p.zy);
}

// Cellular noise: (distance to the nearest feature point, to the second nearest, that
// cell's random value), feature points jittered in each unit cell of p.
vec3 foam_cells(vec2 p) {
  vec2 c = floor(p), f = fract(p);
  float d1 = 8.0, d2 = 8.0, id = 0.0;
  for (int j = -1; j <= 1; ++j)
    for (int i = -1; i <= 1; ++i) {
      vec2 o = vec2(float(i), float(j));
      vec2 h = foam_hash2(c + o);
      vec2 r = o + 0.1 + 0.8 * h - f;
      float d = dot(r, r);
      if (d < d1) {
        d2 = d1;
        d1 = d;
        id = h.x;
      } else {
        d2 = min(d2, d);
      }
    }
  return vec3(sqrt(d1), sqrt(d2), id);
}

float foam_hash(vec2 c) {
  vec3 p = fract(vec3(c.xyx) * 0.1031);
  p += dot(p, p.yzx + 33.33);
  return fract((p.x + p.y) * p.z);
}

float foam_value_noise(vec2 p) {
  vec2 c = floor(p), f = fract(p);
  vec2 s = f * f * (3.0 - 2.0 * f);
  float a = foam_hash(c), b = foam_hash(c + vec2(1.0, 0.0));
  float d = foam_hash(c + vec2(0.0, 1.0)), e = foam_hash(c + vec2(1.0, 1.0));
  return mix(mix(a, b, s.x), mix(d, e, s.x), s.y);
}

// The pattern in one plane: (fraction of the pixel that is foam, its brightness) for the
// vertex foam `amount` at pattern point `q` [cells], `pixel` cells per pixel.
vec2 foam_lace(float amount, vec2 q, float pixel) {
  // Patches a few cells wide: the local cover wanders around the runtime's amount.
  float patches = foam_value_noise(q * 0.3 + 5.0);
  float a = clamp(amount * (0.45 + 1.1 * patches), 0.0, 1.0);
  // The same noise bends the lattice (a domain warp, up to 0.8 cells along the diagonal):
  // the cells shear and vary in size from patch to patch instead of a regular net, for
  // no more noise lookups.
  vec3 cell = foam_cells(q + 1.6 * (patches - 0.5));
  // Foam is a lace along the cells' borders (F2 - F1 small) around holes of clear water;
  // as the cover grows the lace widens and the holes close (each cell's hole its own
  // size), to a sheet. The rim is soft, at least a pixel wide.
  float border = cell.y - cell.x;
  float width = (1.1 * a * a - 0.04) * (0.6 + 0.8 * cell.z);  // none under a ~ 0.2
  float soft = 0.06 + pixel;
  float pattern = 1.0 - smoothstep(width - soft, width + soft, border);
  // Brighter deep inside the lace (thicker foam), each cell a little different.
  float inside = clamp((width - border) / max(width, 1e-3), 0.0, 1.0);
  float shade = (0.72 + 0.28 * inside) * (0.9 + 0.1 * cell.z);
  // The mean of the pattern, what a pixel covering many cells sees.
  float far = smoothstep(0.25, 0.6, pixel);
  float mean = 0.8 * smoothstep(0.12, 1.0, amount);
  return vec2(mix(pattern, mean, far), mix(shade, 0.85, far));
}

// For the vertex foam `amount` at world point `p` with normal `n`: (fraction of the pixel
// that is foam, its brightness: 1 deep in the foam, less at its rims).
vec2 foam_cover(float amount, vec3 p, vec3 n) {
  // Below 0.12 the lace below has no width anywhere (cover < 0.19): skip the pattern.
  if (amount <= 0.12) return vec2(0.0);
  // A plane pattern stretches into streaks where the surface is edge-on to its plane, and
  // a curl is edge-on to any one plane somewhere (one plane under the old single projection
  // hung icicles down the face below the lip). So two planes, both containing z: the
  // ground plane where the surface is flatter than about 45 degrees, the vertical plane
  // where it is steeper, so neither is stretched by more than about 2; they crossfade
  // between 32 and 60 degrees (both evaluated only there). Streaks along the flow:
  // stretched along x, and along y on the steep face (where the flow runs up the lip).
  vec2 q_flat = vec2(p.x * 0.7, p.z) * u_foam_scale;
  vec2 q_steep = vec2(p.y * 0.7, p.z) * u_foam_scale;
  float pixel_flat = length(fwidth(q_flat)), pixel_steep = length(fwidth(q_steep));
  float flat_share = smoothstep(0.5, 0.85, abs(n.y) / max(length(n.xy), 1e-4));
  if (flat_share >= 1.0) return foam_lace(amount, q_flat, pixel_flat);
  if (flat_share <= 0.0) return foam_lace(amount, q_steep, pixel_steep);
  return mix(foam_lace(amount, q_steep, pixel_steep), foam_lace(amount, q_flat, pixel_flat),
             flat_share);
}

// Foam's own colour: bubbles scatter light many times, so foam is bright white from every
// side (a large ambient share, wrapped sun) and is not tinted by the water's depth colour.
vec3 foam_radiance(vec3 n, vec3 sun_dir, vec3 sun_color) {
  float wrapped = 0.5 + 0.5 * dot(n, sun_dir);  // half-Lambert: no black side
  return vec3(0.74, 0.78, 0.82) + sun_color * (0.1 + 0.16 * wrapped);
}
