// The ocean sheet (ocean_pass.cpp: OceanVertex); assembled after version330.glsl,
// sky_common.glsl and ground_common.glsl.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec2 a_bed;     // (depth of the bed below this point [m], the slope of
                                        // its segment dy/dx)
layout(location = 2) in vec4 a_beyond;  // (x_lo, slope below x_lo, x_hi, slope above x_hi)
uniform mat4 u_view_proj;
uniform vec3 u_eye;
out vec3 v_ray;  // from the eye to the point [m]: linear over the sheet, so exact per pixel
out float v_depth;
flat out float v_slope;  // one segment per cell: constant
flat out vec4 v_beyond;
flat out vec3 v_lit, v_lit_lo, v_lit_hi;  // the sunlit bed of the segment and of those beyond
vec3 bed_lit(float slope) { return ground_lit(normalize(vec3(-slope, 1.0, 0.0))); }  // build_ground_mesh's normal
void main() {
  v_ray = a_position - u_eye;
  v_depth = a_bed.x;
  v_slope = a_bed.y;
  v_beyond = a_beyond;
  v_lit = bed_lit(a_bed.y);
  v_lit_lo = bed_lit(a_beyond.y);
  v_lit_hi = bed_lit(a_beyond.w);
  gl_Position = u_view_proj * vec4(a_position, 1.0);
}
