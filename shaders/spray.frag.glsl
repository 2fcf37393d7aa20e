#version 330 core
// A soft round sprite: opacity falls off smoothly to the rim.
in vec4 v_color;
out vec4 o_color;
void main() {
  float r = length(gl_PointCoord * 2.0 - 1.0);
  if (r > 1.0) discard;
  o_color = vec4(v_color.rgb, v_color.a * (1.0 - smoothstep(0.3, 1.0, r)));
}
