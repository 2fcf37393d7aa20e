// Foam that reads as whitewater: a bright, dense, aerated mass on the lip and the bore's
// front with a few irregular soft holes, dragged into streaks along the flow on the back,
// thinning to patchy lace where the runtime's per-vertex foam (0..1) is low. Value noise in
// three octaves (foam_mass), not a cellular search: a cellular pattern drew a net of cells
// (chicken wire) and cost nine hashes a cell search. The pattern lies in world space (in
// two planes, see foam_cover), so it is the same from frame to frame; where its cells get
// smaller than about two pixels it gives way to its mean cover, so distant foam does not
// shimmer. No texture, so the lean path can use it too. u_foam_scale: cells per metre.
uniform float u_foam_scale;

// A hash of a lattice cell without sin() (on llvmpipe sin is a long polynomial per pixel):
// Dave Hoskins' "hash without sine" (hash12).
float foam_hash(vec2 c) {
  vec3 p = fract(vec3(c.xyx) * 0.1031);
  p += dot(p, p.yzx + 33.33);
  return fract((p.x + p.y) * p.z);
}

// Value noise in [0, 1]: the cell corners' hashes, blended smoothly (four hashes).
float foam_value_noise(vec2 p) {
  vec2 c = floor(p), f = fract(p);
  vec2 s = f * f * (3.0 - 2.0 * f);
  float a = foam_hash(c), b = foam_hash(c + vec2(1.0, 0.0));
  float d = foam_hash(c + vec2(0.0, 1.0)), e = foam_hash(c + vec2(1.0, 1.0));
  return mix(mix(a, b, s.x), mix(d, e, s.x), s.y);
}

// The pattern in one plane: (fraction of the pixel that is foam, its brightness) for the
// vertex foam `amount` at pattern point `q` [cells], `pixel` cells per pixel.
// Three octaves of value noise (twelve hashes): a coarse one that makes the cover wander in
// patches and bends the two finer ones (a domain warp), which make the foam's body. Where
// the runtime's foam is high the body is a dense mass with a few soft holes (its lowest
// dips); where it is low, only the body's highest crests are left: patchy lace. The finer
// octaves are stretched by 1 / `streak` along the plane's first axis, the flow's, so the
// foam on the back is dragged into streaks.
vec2 foam_mass(float amount, vec2 q, float pixel, float streak) {
  float patches = foam_value_noise(q * 0.21 + 5.0);
  // None at or below the vertex foam kFoamShown (water_pass.cpp), where the triangles
  // switch to the variant without foam.
  float cover = clamp((amount - 0.12) * (1.1 + 1.3 * patches), 0.0, 1.0);
  vec2 w = q + vec2(2.4, 1.3) * (patches - 0.5);
  float body = foam_value_noise(w * vec2(streak, 1.0));
  // The second octave turned by about 37 degrees (so the two lattices do not line up) and
  // bent by the first; it fades to its mean where its cells get smaller than two pixels.
  vec2 w2 = mat2(1.6, 1.2, -1.2, 1.6) * (w * vec2(streak, 1.0)) + 1.7 * body;
  float fine = foam_value_noise(w2);
  float detail = 1.0 - smoothstep(0.25, 0.5, 2.0 * pixel);
  float field = 0.6 * body + 0.4 * mix(0.5, fine, detail);  // about 0.2 .. 0.8
  // Foam where the field is above a threshold that falls as the cover grows; the rim is
  // soft, at least a pixel wide (the field changes by about 1 per cell).
  float threshold = 0.92 - 0.7 * cover;
  float soft = 0.1 + pixel;
  float pattern = smoothstep(threshold - soft, threshold + soft, field);
  // Thicker foam is brighter: deep inside the mass and where the cover is high.
  float shade = 0.72 + 0.28 * clamp((field - threshold) * 4.0 + 0.3 * cover, 0.0, 1.0);
  // The mean of the pattern, what a pixel covering many cells sees: a fit to the pattern's
  // mean over many random cells, within 0.04 for every amount (scripts/foam-mean-fit.py).
  float far = smoothstep(0.3, 0.7, pixel);
  float mean = 0.96 * smoothstep(0.19, 0.73, amount);
  return vec2(mix(pattern, mean, far), mix(shade, 0.88, far));
}

// For the vertex foam `amount` at world point `p` with normal `n`: (fraction of the pixel
// that is foam, its brightness: 1 deep in the foam, less at its rims).
vec2 foam_cover(float amount, vec3 p, vec3 n) {
  // A plane pattern stretches into streaks where the surface is edge-on to its plane, and
  // a curl is edge-on to any one plane somewhere (one plane under the old single projection
  // hung icicles down the face below the lip). So two planes, both containing z: the
  // ground plane where the surface is flatter than about 45 degrees, the vertical plane
  // where it is steeper, so neither is stretched by more than about 2; they crossfade
  // between 32 and 60 degrees. Each is evaluated once, with no branch around it: llvmpipe
  // runs both sides of a branch. The flow runs along x on the flat and up (y) the steep
  // face: the first axis of each plane, along which foam_mass draws its streaks.
  vec2 q_flat = vec2(p.x, p.z) * u_foam_scale;
  vec2 q_steep = vec2(p.y, p.z) * u_foam_scale;
  float flat_share = smoothstep(0.5, 0.85, abs(n.y) / max(length(n.xy), 1e-4));
  return mix(foam_mass(amount, q_steep, length(fwidth(q_steep)), 0.85),
             foam_mass(amount, q_flat, length(fwidth(q_flat)), 0.6), flat_share);
}

// Foam's own colour: bubbles scatter light many times, so foam is bright white from every
// side (a large ambient share, wrapped sun) and is not tinted by the water's depth colour.
vec3 foam_radiance(vec3 n, vec3 sun_dir, vec3 sun_color) {
  float wrapped = 0.5 + 0.5 * dot(n, sun_dir);  // half-Lambert: no black side
  return vec3(0.74, 0.78, 0.82) + sun_color * (0.1 + 0.16 * wrapped);
}
