#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_foam;
uniform mat4 u_view_proj;
out vec3 v_world;
out vec3 v_normal;
out float v_foam;
void main() {
  v_world = a_position;
  v_normal = a_normal;
  v_foam = a_foam;
  gl_Position = u_view_proj * vec4(a_position, 1.0);
}
