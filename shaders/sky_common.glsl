// Procedural sky radiance for a unit direction (y up): a horizon-to-zenith gradient,
// a darker sea-coloured lower hemisphere, and the sun as a bright disc with a halo.
// Pasted in front of sky_background.frag.glsl (the background), water.frag.glsl and
// ocean.frag.glsl (the water's reflection), so all show the same sky. Powers are written as
// repeated squaring and sqrt: on llvmpipe pow() is exp2(log2()) per pixel and costs several times more.
uniform vec3 u_sun_dir;     // unit, towards the sun
uniform vec3 u_sun_color;

// Below this elevation (d.y < -1/6, about -9.6 degrees) the sky is exactly the flat
// `below` colour, so the renderer clears to it and shades only the rows above
// (kSkyFlatBelow in renderer.cpp must match).
const float kFlatBelow = 1.0 / 6.0;

vec3 sky_radiance(vec3 d) {
  float up = d.y;
  vec3 zenith = vec3(0.18, 0.38, 0.72);
  vec3 horizon = vec3(0.70, 0.80, 0.90);
  vec3 below = vec3(0.20, 0.30, 0.36);
  vec3 c = up >= 0.0 ? mix(horizon, zenith, sqrt(up))
                     : mix(horizon, below, clamp(-up / kFlatBelow, 0.0, 1.0));
  float s = max(dot(d, u_sun_dir), 0.0);
  float s2 = s * s, s4 = s2 * s2, s8 = s4 * s4, s16 = s8 * s8, s64 = s16 * s16 * s16 * s16;
  float fade = clamp(1.0 + up / kFlatBelow, 0.0, 1.0);  // no halo in the flat part
  c += u_sun_color * fade * (0.25 * s8 + 0.6 * s64);
  c += u_sun_color * smoothstep(0.9990, 0.9995, s) * 4.0;  // the disc (~1.5 degrees)
  return c;
}

// The sun's glint off water in the reflected direction r: the cosine of r's angle to the
// sun to the power `power` (a Phong lobe), as exp2(power * log2(e) * (cos - 1)): for a
// sharp glint (power >> 1) the same lobe, since ln(cos) ~ cos - 1 near 1 where the glint is
// and both vanish elsewhere, for one exp2 instead of pow()'s log2 and exp2.
float sun_glint(vec3 r, float power) {
  return exp2(power * 1.442695 * (dot(r, u_sun_dir) - 1.0));
}
