// Foam that reads as foam: the runtime's per-vertex foam (0..1) sets how much of the
// surface a procedural pattern covers, so low foam shows as scattered patches and streaks
// and full foam as a white sheet, instead of a flat tint. Two octaves of value noise in
// world space (u_foam_scale: cells per metre), one of them stretched along the crest (z)
// as a breaker's foam lines are. No texture, so the lean path can use it too.
uniform float u_foam_scale;

// A hash of a lattice cell without sin() (on llvmpipe sin is a long polynomial per pixel):
// Dave Hoskins' "hash without sine" (hash12).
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

// Fraction of the pixel that is foam, for the vertex foam `amount` at world point `p`.
float foam_cover(float amount, vec3 p) {
  if (amount <= 0.01) return 0.0;
  // The lip and the bore are steep: fold the height into the pattern's plane.
  vec2 q = vec2(p.x + 0.7 * p.y, p.z) * u_foam_scale;
  float pattern = 0.65 * foam_value_noise(q * vec2(1.0, 0.45)) + 0.35 * foam_value_noise(q * 3.1 + 17.0);
  float threshold = 1.05 - 1.1 * clamp(amount, 0.0, 1.0);
  return 0.92 * smoothstep(threshold - 0.2, threshold + 0.2, pattern);  // a little water shows through
}
