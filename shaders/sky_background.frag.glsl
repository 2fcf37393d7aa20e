// Sky background, evaluated per pixel from the procedural sky (sky_common.glsl) the water
// reflects.
in vec2 v_ndc;
uniform mat3 u_world_from_view;  // camera rotation
uniform vec2 u_inv_proj_scale;   // (1 / P[0][0], 1 / P[1][1])
out vec4 o_color;
void main() {
  // A view-space ray is linear in NDC (for a perspective without shear), so no inverse
  // of the full view-projection per pixel is needed.
  vec3 ray_view = vec3(v_ndc * u_inv_proj_scale, -1.0);
  o_color = vec4(sky_radiance(normalize(u_world_from_view * ray_view)), 1.0);
}
