// Assembled after version330.glsl, sky_common.glsl and ground_common.glsl. The lighting is
// per vertex (the normals are per face), so the fragments only add the ripples.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_view_proj;
out vec3 v_lit;
out vec2 v_ground_xz;
void main() {
  v_lit = ground_lit(a_normal);
  v_ground_xz = a_position.xz;
  gl_Position = u_view_proj * vec4(a_position, 1.0);
}
