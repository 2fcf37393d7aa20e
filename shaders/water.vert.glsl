#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_foam;
uniform mat4 u_view_proj;
// Two varyings, not three: software rasterizers (llvmpipe) pay per interpolated vec4.
out vec4 v_world_foam;  // xyz: world position [m], w: foam
out vec3 v_normal;
void main() {
  v_world_foam = vec4(a_position, a_foam);
  v_normal = a_normal;
  gl_Position = u_view_proj * vec4(a_position, 1.0);
}
