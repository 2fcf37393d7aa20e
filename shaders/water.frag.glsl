// Water: Schlick-Fresnel blend of the sky's reflection and the refracted scene below,
// the latter absorbed by the thickness of water the ray crosses (depth colour); light
// scattered through a thin lip; a sun glint; foam (foam.glsl). Assembled after
// version330.glsl (and water_lean.glsl for the lean path; water_plain.glsl or
// water_swash.glsl for the triangles without foam, or also without a thin film, where those
// terms are zero and not evaluated),
// sky_common.glsl, which declares u_sun_dir and u_sun_color, and foam.glsl. The reflected
// sky is evaluated per pixel (sky_radiance), as the ocean and the background do: on
// llvmpipe a few ALU operations cost less than a cube-map fetch (measured 3.5 ms of 48 ms
// CPU per frame at the default view), and the sun's reflection is as sharp as the sun. The
// lean path reads no texture: the deep-water colour stands for what is below.
// The wave's water fades out where it is thin above the ground profile (the swash film on
// the sand): its edge follows a height above the ground, not the end of each line's
// outline, and a band of wet, darker sand lies under the thinnest film. The refracting
// path mixes in what lies behind itself; the lean one has no copy of it and blends.
in vec4 v_world_foam;  // xyz: world position, w: foam
#ifdef BREAKWAVE_NO_SWASH
in vec3 v_normal;
#else
in vec4 v_normal_film;  // xyz: normal, w: the swash film (water.vert.glsl)
#endif
uniform sampler2D u_scene_color;   // sky + ground, rendered before the water
uniform sampler2D u_scene_depth;
uniform mat4 u_view;
uniform vec3 u_eye;
uniform vec2 u_inv_viewport;
uniform vec2 u_depth_params;       // (near, far) of the perspective projection
uniform vec3 u_absorption;         // per-channel extinction [1/m]: red dies first
uniform vec3 u_scatter_color;      // colour of deep water, what replaces absorbed light
uniform vec3 u_shallow_color;      // in-scattered colour of thin water (the lit lip)
uniform float u_refraction_scale;  // screen-space offset per unit normal tilt per metre
uniform float u_glint_power;
uniform vec2 u_crest;              // (still-water y [m], 1 / wave height [1/m])
out vec4 o_color;

const float kF0 = 0.02;  // reflectance at normal incidence for water, ((1.33 - 1) / (1.33 + 1))^2

// Window-space depth in [0, 1] to the positive view-space distance along -z.
float linear_depth(float d) {
  float n = u_depth_params.x, f = u_depth_params.y;
  return n * f / (f - d * (f - n));
}

void main() {
  vec3 v_world = v_world_foam.xyz;
  float v_foam = v_world_foam.w;
#ifdef BREAKWAVE_NO_SWASH
  vec3 n = normalize(v_normal);
#else
  vec3 n = normalize(v_normal_film.xyz);
#endif
  vec3 v = normalize(u_eye - v_world);
  bool underside = dot(n, v) < 0.0;
  if (underside) n = -n;  // the inside of an overturning lip faces the camera
  float cos_theta = clamp(dot(n, v), 0.0, 1.0);
  float m = 1.0 - cos_theta, m2 = m * m;
  float fresnel = kF0 + (1.0 - kF0) * (m2 * m2 * m);  // Schlick 1994; (1 - cos)^5 without pow()
  vec3 r = reflect(-v, n);
  vec3 reflected = sky_radiance(r);
#ifdef BREAKWAVE_LEAN_WATER
  vec3 refracted = u_scatter_color;
#else
  vec3 refracted;
  {
    vec2 uv = gl_FragCoord.xy * u_inv_viewport;
    float surface = linear_depth(gl_FragCoord.z);
    float behind = linear_depth(texture(u_scene_depth, uv).r);
    // Bend the lookup by the view-space tilt of the normal, more through thicker water.
    vec2 tilt = (mat3(u_view) * n).xy;
    vec2 uv_bent = uv - tilt * u_refraction_scale * min(behind - surface, 1.0) / surface;
    float behind_bent = linear_depth(texture(u_scene_depth, uv_bent).r);
    if (behind_bent < surface) {  // the bent ray hit something in front of the water
      uv_bent = uv;
      behind_bent = behind;
    }
    float thickness = max(behind_bent - surface, 0.0);
    vec3 transmittance = exp(-u_absorption * thickness);  // Beer-Lambert
    // Depth colour: shallow water in-scatters a lighter green-blue, deep water the dark one.
    vec3 body = mix(u_scatter_color, u_shallow_color, exp(-0.8 * thickness));
    refracted = mix(body, texture(u_scene_color, uv_bent).rgb, transmittance);
  }
#endif

  vec3 color = mix(refracted, reflected, fresnel);
  float glint = sun_glint(r, u_glint_power);
  // Light through the thin lip: no depth of the wave itself is at hand, so the thickness
  // is estimated from cues: the underside of a curl (the normal faced away), high on the
  // crest, and seen edge-on (a sheet is thinnest along its normal, so a grazing view sees
  // the most light through its thin edge). Strongest against the sun (forward scattering).
  float crest = clamp((v_world.y - u_crest.x) * u_crest.y, 0.0, 1.0);
  float thin = crest * (underside ? 1.0 : m2);
  float against_sun = max(dot(-v, u_sun_dir), 0.0);
  vec3 scattered = u_shallow_color * u_sun_color * thin * (0.35 + 0.65 * against_sun * against_sun);

  color += scattered;
#ifdef BREAKWAVE_NO_FOAM
  color += u_sun_color * glint * 3.0;
#else
  vec2 foam = foam_cover(v_foam, v_world, n);
  color += u_sun_color * glint * 3.0 * (1.0 - foam.x);
  color = mix(color, foam.y * foam_radiance(n, u_sun_dir, u_sun_color), foam.x);
#endif

  float alpha = 1.0;
#ifndef BREAKWAVE_NO_SWASH
  // The swash edge: as the water thins towards the ground it goes from opaque to a dark
  // veil (wet sand seen through a film) to nothing. The outlines are the tops of the
  // bake's particles, so they end a few particle sizes above the ground: the fade starts
  // above it, and its edge is a height above the ground, not the end of each line.
  float film = v_normal_film.w;
  if (film < 1.0) {
    float body_alpha = smoothstep(0.3, 1.0, film);
    alpha = mix(0.4 * smoothstep(0.0, 0.3, film), 1.0, body_alpha);
    color = mix(vec3(0.09, 0.07, 0.05), color, body_alpha);
#ifndef BREAKWAVE_LEAN_WATER
    // Over what lies behind, here rather than by blending (which would cost every pixel).
    color = mix(texture(u_scene_color, gl_FragCoord.xy * u_inv_viewport).rgb, color, alpha);
    alpha = 1.0;
#endif
  }
#endif
  o_color = vec4(color, alpha);  // the lean path blends (the swash triangles)
}
