#version 330 core
// A soft round droplet cloud: opacity falls off as a Gaussian from the centre (no hard
// rim, so overlapping sprites merge into mist), scaled by the sprite's own alpha.
in vec4 v_color;
out vec4 o_color;
void main() {
  vec2 p = gl_PointCoord * 2.0 - 1.0;
  float r2 = dot(p, p);
  if (r2 > 1.0) discard;
  float falloff = (exp(-2.5 * r2) - 0.082) / 0.918;  // 1 at the centre, 0 at the rim
  o_color = vec4(v_color.rgb, v_color.a * falloff);
}
