// Sand or concrete (ground_common.glsl); assembled after version330.glsl, sky_common.glsl
// and ground_common.glsl.
in vec3 v_lit;
in vec2 v_ground_xz;
out vec4 o_color;
void main() { o_color = vec4(v_lit * ground_ripple(v_ground_xz, fwidth(v_ground_xz)), 1.0); }
