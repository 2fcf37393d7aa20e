#version 330 core
// Sand or concrete: Lambert under the sun plus sky ambient, with faint ripples along x so
// refraction through the water has something to bend. The ripples are triangle waves, not
// sin(): the ground now reaches the horizon, and on llvmpipe sin() per pixel is dear.
in vec3 v_world;
in vec3 v_normal;
uniform vec3 u_sun_dir;
uniform vec3 u_sun_color;
uniform vec3 u_ground_color;
uniform float u_ripple_frequency;  // [1/m]
out vec4 o_color;
void main() {
  vec3 n = normalize(v_normal);
  float lambert = abs(dot(n, u_sun_dir));  // double-sided: walls are lit from either side
  vec2 phase = vec2(v_world.x, v_world.z * 0.37) * (u_ripple_frequency * 0.15915494);  // cycles (1 / 2 pi)
  vec2 wave = abs(fract(phase) - 0.5) * 4.0 - 1.0;  // triangle waves in [-1, 1]
  float ripple = 0.92 + 0.08 * wave.x * wave.y;
  vec3 ambient = vec3(0.45, 0.46, 0.50);
  o_color = vec4(u_ground_color * ripple * (ambient + u_sun_color * lambert * 0.9), 1.0);
}
