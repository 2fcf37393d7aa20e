#version 330 core
layout(location = 0) in vec4 a_position_size;  // xyz [m], world diameter [m]
layout(location = 1) in vec4 a_color;
uniform mat4 u_view_proj;
uniform float u_pixels_per_unit;  // viewport height * P[1][1] / 2: pixels per metre at distance 1
uniform float u_max_point_size;
out vec4 v_color;
void main() {
  gl_Position = u_view_proj * vec4(a_position_size.xyz, 1.0);
  // Perspective size: world diameter over distance (clip w) in pixels.
  float size = a_position_size.w * u_pixels_per_unit / max(gl_Position.w, 1e-4);
  gl_PointSize = clamp(size, 1.0, u_max_point_size);
  // A droplet smaller than a pixel covers only part of it: fade it instead of growing it.
  v_color = vec4(a_color.rgb, a_color.a * clamp(size, 0.0, 1.0));
}
