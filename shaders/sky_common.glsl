// Procedural sky radiance for a unit direction (y up): a horizon-to-zenith gradient,
// a warm haze band at the horizon, a darker sea-coloured lower hemisphere, and the sun
// as a bright disc with a halo. Included (pasted) into sky_cube.frag.glsl at load time.
uniform vec3 u_sun_dir;     // unit, towards the sun
uniform vec3 u_sun_color;

vec3 sky_radiance(vec3 d) {
  float up = d.y;
  vec3 zenith = vec3(0.18, 0.38, 0.72);
  vec3 horizon = vec3(0.70, 0.80, 0.90);
  vec3 below = vec3(0.20, 0.30, 0.36);
  vec3 c = up >= 0.0 ? mix(horizon, zenith, pow(up, 0.5))
                     : mix(horizon, below, clamp(-up * 6.0, 0.0, 1.0));
  float s = max(dot(d, u_sun_dir), 0.0);
  c += u_sun_color * (0.25 * pow(s, 8.0) + 0.6 * pow(s, 64.0));
  c += u_sun_color * smoothstep(0.9990, 0.9995, s) * 4.0;  // the disc (~1.5 degrees)
  return c;
}
