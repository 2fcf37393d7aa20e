// The ground's shading, shared by the ground pass and the ocean pass (which shades the bed
// it sees through still water itself, so the ground under it is not drawn): Lambert under
// the sun plus sky ambient, with faint ripples along x so refraction through the water has
// something to bend. Assembled after sky_common.glsl, which declares u_sun_dir and
// u_sun_color.
uniform vec3 u_ground_color;
uniform float u_ripple_frequency;  // [1/m]

// The sunlit colour of ground with unit normal n, before the ripples (constant over a
// face: the vertex shaders evaluate it). Double-sided: walls are lit from either side.
vec3 ground_lit(vec3 n) {
  float lambert = abs(dot(n, u_sun_dir));
  vec3 ambient = vec3(0.45, 0.46, 0.50);
  return u_ground_color * (ambient + u_sun_color * lambert * 0.9);
}

// The ripples' brightness at a ground point (x, z). Triangle waves, not sin(): the ground
// reaches the horizon, and on llvmpipe sin() per pixel is dear.
float ground_ripple(vec2 xz) {
  vec2 phase = vec2(xz.x, xz.y * 0.37) * (u_ripple_frequency * 0.15915494);  // cycles (1 / 2 pi)
  vec2 wave = abs(fract(phase) - 0.5) * 4.0 - 1.0;  // triangle waves in [-1, 1]
  return 0.92 + 0.08 * wave.x * wave.y;
}
