// The wave's water surface, shaded by water.frag.glsl; assembled after version330.glsl and
// the same variant's defines (water_plain.glsl, water_swash.glsl or none.glsl).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_foam;
uniform mat4 u_view_proj;
// Two varyings, not three: software rasterizers (llvmpipe) pay per interpolated vec4.
out vec4 v_world_foam;  // xyz: world position [m], w: foam
#ifdef BREAKWAVE_NO_SWASH
out vec3 v_normal;
#else
out vec4 v_normal_film;  // xyz: normal, w: the swash film's height over the ground (below)
const int kGroundSamples = 128;
uniform float u_ground[kGroundSamples];  // ground profile height [m] at evenly spaced x
// (x of the first sample [m], samples per metre, film height where the fade starts [m],
// 1 / the fade's height [1/m])
uniform vec4 u_ground_x;

// The ground's height under x (linear between samples, flat beyond the ends).
float ground_height(float x) {
  float t = clamp((x - u_ground_x.x) * u_ground_x.y, 0.0, float(kGroundSamples - 1));
  int i = min(int(t), kGroundSamples - 2);
  return mix(u_ground[i], u_ground[i + 1], t - float(i));
}
#endif
void main() {
  v_world_foam = vec4(a_position, a_foam);
#ifdef BREAKWAVE_NO_SWASH
  v_normal = a_normal;
#else
  // The film above the fade's start, in units of the fade (under 1: the swash edge shows),
  // per vertex: the ground is linear along x between its samples, so over a triangle of
  // the swash the film is as linear as the water is, and no pixel looks the ground up.
  // WaterPass::upload picks the swash triangles by the same height.
  v_normal_film =
      vec4(a_normal, (a_position.y - ground_height(a_position.x) - u_ground_x.z) * u_ground_x.w);
#endif
  gl_Position = u_view_proj * vec4(a_position, 1.0);
}
