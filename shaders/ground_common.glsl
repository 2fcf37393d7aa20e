// The ground's shading, shared by the ground pass and the ocean pass (which shades the bed
// it sees through still water itself, so the ground under it is not drawn): Lambert under
// the sun plus sky ambient, with faint ripples along the shore and a little grain, so the
// sand reads as sand and refraction through the water has something to bend. Assembled
// after sky_common.glsl, which declares u_sun_dir and u_sun_color.
uniform vec3 u_ground_color;
uniform float u_ripple_frequency;  // [1/m]

// The sunlit colour of ground with unit normal n, before the ripples (constant over a
// face: the vertex shaders evaluate it). Double-sided: walls are lit from either side.
vec3 ground_lit(vec3 n) {
  float lambert = abs(dot(n, u_sun_dir));
  vec3 ambient = vec3(0.45, 0.46, 0.50);
  return u_ground_color * (ambient + u_sun_color * lambert * 0.9);
}

// A smooth periodic bump in [0, 1] of t (one per unit; flat where it wraps): a quartic, not
// sin(), which on llvmpipe is a long polynomial per pixel.
float ground_bump(float t) {
  float f = fract(t);
  float g = f * (1.0 - f);
  return 16.0 * g * g;
}

// The sand's brightness at a ground point (x, z), mean 0.92: wave ripples whose crests run
// along the shore (z), bent gently and stronger in some stretches than in others, and a
// little grain. Each fades to its mean where its period gets smaller than a few pixels, so
// the distance is calm instead of a moire: `footprint` is fwidth(xz), the ground a pixel
// covers [m] (taken by the caller: ground_common.glsl is in vertex shaders too, which have
// no derivatives). Triangle waves and a quartic, not sin(): the ground reaches the horizon.
float ground_ripple(vec2 xz, vec2 footprint) {
  // The crests bend: x shifted by two bumps of z, a few metres long (slopes under 10 deg).
  float bend = 0.18 * ground_bump(xz.y * 0.23) + 0.45 * ground_bump(xz.y * 0.071 + 0.37);
  float cycles = u_ripple_frequency * 0.15915494;  // per metre (1 / 2 pi)
  float phase = (xz.x + bend) * cycles;
  float wave = abs(fract(phase) - 0.5) * 4.0 - 1.0;  // triangle in [-1, 1]
  float strength = 0.04 + 0.035 * ground_bump(xz.y * 0.13 + xz.x * 0.05);
  float ripple = strength * wave * (1.0 - smoothstep(0.2, 0.45, footprint.x * cycles));
  // Grain: a random brightness per centimetre, shown only where a grain is one to four
  // pixels (smaller, it would shimmer; larger, it would show squares). The random value is
  // Jimenez's interleaved gradient noise of the grain's cell, a few operations instead of a
  // hash.
  float grain_pixel = 100.0 * length(footprint);
  float noise = fract(52.9829189 * fract(dot(floor(xz * 100.0), vec2(0.06711056, 0.00583715))));
  float grain = 0.06 * (noise - 0.5) * smoothstep(0.2, 0.35, grain_pixel) *
                (1.0 - smoothstep(0.7, 1.0, grain_pixel));
  return 0.92 + ripple + grain;
}
