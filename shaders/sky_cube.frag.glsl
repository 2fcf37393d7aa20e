// Renders one face of the environment cube map from the procedural sky at start-up.
uniform int u_face;         // 0..5: +X -X +Y -Y +Z -Z
uniform float u_face_size;  // texels per side
out vec4 o_color;

// Face-local (sc, tc) in [-1, 1] to a direction, by the GL cube-map convention
// (OpenGL 4.5 spec, table 8.19).
vec3 face_direction(int face, float sc, float tc) {
  if (face == 0) return vec3(1.0, -tc, -sc);
  if (face == 1) return vec3(-1.0, -tc, sc);
  if (face == 2) return vec3(sc, 1.0, tc);
  if (face == 3) return vec3(sc, -1.0, -tc);
  if (face == 4) return vec3(sc, -tc, 1.0);
  return vec3(-sc, -tc, -1.0);
}

void main() {
  vec2 st = gl_FragCoord.xy / u_face_size * 2.0 - 1.0;
  o_color = vec4(sky_radiance(normalize(face_direction(u_face, st.x, st.y))), 1.0);
}
