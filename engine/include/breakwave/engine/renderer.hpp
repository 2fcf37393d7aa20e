// Renderer: draws a FrameGeometry (water surface, spray) over a ground mesh, an ocean and a
// sky.
//
// Per frame: upload() copies the geometry into GPU buffers that are reused (they grow
// only when a frame is larger than any before); draw() renders the passes, one file each
// (engine/src/*_pass.cpp), one draw call per kind:
//   1. ground: the asset's profile, into an offscreen scene target (colour + depth), and
//      with GroundDesc::surroundings the beach continued beyond the slab to the horizon;
//   2. that target is copied so the water can read it (screen-space refraction and the
//      thickness of water for absorption);
//   3. water: the surface, with reflection of the procedural sky (per pixel), Schlick
//      Fresnel, Beer-Lambert absorption (depth colour), light through the thin lip, a sun
//      glint and procedural foam (shaders/foam.glsl);
//   4. ocean: with surroundings, a still-water sheet around the wave to the horizon, shaded
//      as the wave's water is where it lies still, with the bed it shows computed in its
//      shader (no texture reads; the ground under it is not drawn but where it can show
//      through the wave's footprint);
//   5. sky: the procedural sky, per pixel, only where nothing else was drawn;
//   6. spray: soft point sprites (Gaussian falloff), alpha-blended, sized by distance.
// The result stays in the renderer's framebuffer: read_pixels() or present().
// A GL 3.3+ core context must be current on the calling thread for every call.
#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <limits>
#include <memory>
#include <span>

#include "breakwave/asset.hpp"
#include "breakwave/engine/camera.hpp"
#include "breakwave/engine/image.hpp"
#include "breakwave/frame_geometry.hpp"
#include "breakwave/status.hpp"

namespace breakwave::engine {

// What is fixed at create(): the programs are made from it. Read it
// back with Renderer::settings(); width and height follow resize().
struct RendererSettings {
  int width = 1280;
  int height = 720;
  glm::vec3 sun_direction{0.35f, 0.55f, -0.76f};  // towards the sun; normalised at use
  glm::vec3 sun_color{1.0f, 0.95f, 0.85f};
  glm::vec3 ground_color{0.76f, 0.68f, 0.52f};         // sand
  glm::vec3 water_absorption{2.2f, 0.6f, 0.35f};       // [1/m] per channel (red dies first)
  glm::vec3 water_scatter_color{0.02f, 0.18f, 0.24f};  // deep water
  glm::vec3 water_shallow_color{0.10f, 0.42f, 0.40f};  // thin water: shallows, the lit lip
  float refraction_scale = 0.06f;
  float glint_power = 600.0f;    // the sun glint's Phong exponent (>> 1: sky_common.glsl)
  float max_point_size = 48.0f;  // [px]
};

// What may change between frames (the player's keys): Renderer::toggles().
struct RenderToggles {
  bool refraction = true;  // false: the lean path, no scene copy, no texture reads (sky per pixel)
  bool spray = true;
  bool wireframe = false;   // the water drawn as lines only
  bool outlines = false;    // mesh edges over the shaded water
  bool pass_times = false;  // time each pass (GL timer queries; finish() collects them)
};

// The ground: the asset's 2D profile (x, y) extruded along z over [z_min, z_max]; with
// `surroundings`, the world around the wave as well: the ground continued flat beyond the
// profile's ends (offshore and inland) and along z on both sides, and an ocean at the
// still-water level that covers everything but the wave's footprint (x >= ocean_inner_x,
// z in [z_min, z_max]), both out to `reach` (past the camera's far plane: the sea meets
// the sky at the horizon).
struct GroundDesc {
  std::span<const Vec2f> profile;
  float world_scale = 1.0f;  // profile lengths x lambda
  float z_min = 0.0f, z_max = 1.0f;
  bool surroundings = false;
  float still_water_y = 0.0f;  // [m] world: the ocean's height (drawn a hair below it)
  float ocean_inner_x = 0.0f;  // [m] world: the wave's offshore edge
  float wave_height = 1.0f;    // [m] world: scales the lip's crest cue, the foam's cells and
                               //   the swash edge's fade height (water.frag.glsl)
  float reach = 1.0e5f;        // [m] world
  // [m] world: the highest run-up; with surroundings, the ground beyond it is a beach and
  // dunes instead of the profile's end (ground_mesh.hpp shore_profile). Infinite: keep all.
  float run_up_x = std::numeric_limits<float>::infinity();
};

// What the last upload()/draw() cost [ms] and drew.
struct RenderTimings {
  double upload_ms = 0;  // CPU time to copy the frame into GPU buffers
  double draw_ms = 0;    // CPU time to issue the passes
  double finish_ms = 0;  // glFinish after draw(): the GPU (or llvmpipe) catching up
  // With RenderToggles::pass_times, per pass (RenderPass order; 0 for a pass that did not
  // run): the GPU time from a GL timer query, collected by finish(), and the wall time of
  // the pass between two glFinish calls (what a software rasterizer's pass costs; the
  // finishes serialise the frame, so time the whole frame without pass_times), and the
  // process's CPU time over the same span (std::clock: a software rasterizer's threads
  // included; unlike the wall time, it does not grow when other work shares the cores).
  std::array<double, 6> pass_gpu_ms{};
  std::array<double, 6> pass_wall_ms{};
  std::array<double, 6> pass_cpu_ms{};
  uint32_t triangles = 0;
  uint32_t sprites = 0;
};

// The passes, in the order draw() runs them; names for reports.
enum class RenderPass : uint8_t { ground, scene_copy, water, ocean, sky, spray };
inline constexpr std::array<const char*, 6> kRenderPassNames = {"ground", "scene copy", "water",
                                                                "ocean",  "sky",        "spray"};

class Renderer {
 public:
  static Result<std::unique_ptr<Renderer>> create(const RendererSettings& settings);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  Status set_ground(const GroundDesc& ground);
  // Resizes the offscreen targets (a window resize). Sizes must be >= 1.
  Status resize(int width, int height);
  const RendererSettings& settings() const { return settings_; }
  RenderToggles& toggles() { return toggles_; }
  const RenderToggles& toggles() const { return toggles_; }

  void upload(const FrameGeometry& geometry);
  // The same, drawing the surface nearest-first as seen from `eye`: when the mesh's last
  // triangle is nearer the eye than its first (a runtime emits line pairs in z order), the
  // triangle order is reversed on upload, so the depth test rejects hidden water before
  // it is shaded. The picture is the same; measured here (llvmpipe, 101k triangles,
  // 1280x720) it saved about 1 ms of a 22 ms rasterisation, near the noise. Costs one copy
  // of the indices (into a buffer kept between frames).
  void upload(const FrameGeometry& geometry, const glm::vec3& eye);
  void draw(const OrbitCamera& camera);
  // Waits for the GPU and records finish_ms; call after draw() when timing.
  void finish();
  const RenderTimings& timings() const { return timings_; }

  // Copies the last frame into `out` (top row first), resizing it on first use.
  Status read_pixels(Image& out);
  // Copies the last frame to the default framebuffer of the current context (a window).
  void present(int window_width, int window_height);

 private:
  Renderer();
  void upload_surface(const FrameGeometry& geometry, const glm::vec3* eye);
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RendererSettings settings_;
  RenderToggles toggles_;
  RenderTimings timings_;
};

}  // namespace breakwave::engine
