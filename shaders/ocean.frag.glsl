// The ocean around the wave: still water shaded as water.frag.glsl shades the wave's water
// where it lies flat at still water (normal up, no crest, no foam), so the two meet without
// a seam: a Schlick-Fresnel blend of the sky's reflection and what lies below, absorbed by
// the thickness of water the view ray crosses (depth colour), and the sun's glint. What
// lies below is computed here instead of read from a copy of the scene: the view ray is
// continued to the bed (the ground profile under the sheet: the segment under the cell,
// or the next one where the ray passes its end) and the bed shaded as the ground pass shades it (ground_common.glsl). So the ground
// under the ocean is not drawn and no texture is read; on llvmpipe, where a frame's cost
// is per fragment, that is most of what the world around the wave costs.
// Assembled after version330.glsl (and water_lean.glsl for the lean path: the deep-water
// colour stands for what lies below, as in the lean water), sky_common.glsl and
// ground_common.glsl.
in vec3 v_ray;
in float v_depth;
flat in float v_slope;
flat in vec4 v_beyond;
flat in vec3 v_lit, v_lit_lo, v_lit_hi;
uniform vec3 u_eye;
uniform vec3 u_forward;        // the camera's unit view direction: view depth = dot(ray, forward)
uniform vec3 u_absorption;     // per-channel extinction [1/m]
uniform vec3 u_scatter_color;  // deep water
uniform vec3 u_shallow_color;  // thin water
uniform float u_glint_power;
out vec4 o_color;

const float kF0 = 0.02;  // water's reflectance at normal incidence, as in water.frag.glsl

// How much farther than the sheet (in units of v_ray) the view ray meets the bed's plane
// that lies `depth` below the sheet at dx metres along x from the sheet's point and rises by
// `slope` per metre of x: the ray goes down by -v_ray.y (the eye's height above the sheet)
// and along by v_ray.x per unit, so depth - slope * (t * v_ray.x - dx) = t * -v_ray.y.
float to_bed(float depth, float dx, float slope) {
  float towards = slope * v_ray.x - v_ray.y;
  return towards > 0.0 ? max(depth + slope * dx, 0.0) / towards : 1.0e6;
}

void main() {
  float inv_length = inversesqrt(dot(v_ray, v_ray));
  // The view ray mirrored by the sheet (normal up): reflect(-v, n), and n.v = r.y.
  vec3 r = vec3(v_ray.x, -v_ray.y, v_ray.z) * inv_length;
  float m = 1.0 - clamp(r.y, 0.0, 1.0), m2 = m * m;
  float fresnel = kF0 + (1.0 - kF0) * (m2 * m2 * m);  // Schlick 1994
  vec3 reflected = sky_radiance(r);
#ifdef BREAKWAVE_LEAN_WATER
  vec3 refracted = u_scatter_color;
#else
  // The view ray, continued through the sheet, meets the bed segment under the cell, or
  // where it passes that segment's end first, the next one (the segments are metres long
  // and the bed shows through a few metres of water). The thickness is a difference of
  // view depths, as the wave's water measures it from the depth buffer.
  vec3 sheet = u_eye + v_ray;
  vec3 lit = v_lit;
  float t = to_bed(v_depth, 0.0, v_slope);
  float x_bed = sheet.x + t * v_ray.x;
  if (x_bed > v_beyond.z || x_bed < v_beyond.x) {
    bool high = x_bed > v_beyond.z;
    float dx = (high ? v_beyond.z : v_beyond.x) - sheet.x;
    t = to_bed(v_depth - v_slope * dx, dx, high ? v_beyond.w : v_beyond.y);
    lit = high ? v_lit_hi : v_lit_lo;
  }
  float thickness = t * dot(v_ray, u_forward);
  vec3 transmittance = exp(-u_absorption * thickness);  // Beer-Lambert
  vec3 refracted = mix(u_scatter_color, u_shallow_color, exp(-0.8 * thickness));
  vec2 bed_xz = sheet.xz + t * v_ray.xz;
  vec2 bed_footprint = fwidth(bed_xz);  // outside the branch: derivatives need every pixel
  if (transmittance.b > 0.004) {  // over deep water nothing shows through (most of the ocean)
    vec3 bed = lit * ground_ripple(bed_xz, bed_footprint);
    refracted = mix(refracted, bed, transmittance);
  }
#endif
  float glint = sun_glint(r, u_glint_power);
  o_color = vec4(mix(refracted, reflected, fresnel) + u_sun_color * glint * 3.0, 1.0);
}
