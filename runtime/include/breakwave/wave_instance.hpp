// WaveInstance: one breaking wave in the world, expanded from a shared Asset.
// advance() moves every line along the loop segment at its own fBm-jittered pace
// (the seed paper's eqs. 8-11); build() tiles the lines' outlines into a surface
// and emits spray (sections 3.2, 3.3, 4).
//
// Coordinates: x along the flume, y up, z along the crest; line k lies at
// z = k * line_spacing * world_scale. Lengths scale by world_scale (lambda) and times by
// sqrt(lambda) (Froude similarity). Time is an integer tick counter plus a bounded remainder.
// set_placement() maps that frame into the world (placement.hpp); the output, View, the
// queries and the bounds are all in world space (the default placement is the identity).
//
// Threads: an instance is used by one thread at a time, except that the stages of one build
// may run over disjoint item ranges on several threads (the job interface below). Instances
// sharing an asset are independent. No call throws; errors come back as a Status.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>

#include "breakwave/asset.hpp"
#include "breakwave/frame_geometry.hpp"
#include "breakwave/placement.hpp"
#include "breakwave/status.hpp"
#include "breakwave/wave_settings.hpp"

namespace breakwave {

// What build() needs to know about the camera.
struct View {
  std::array<float, 16> view_projection{};  // column-major clip-from-world matrix (GL clip space)
  std::array<float, 3> eye{};               // camera position [m] in world space, for distance LOD
  bool cull = true;                         // false: build every line
};

class WaveInstance;
class SpraySystem;  // internal (runtime/src/spray.hpp), for white-box tests
using WaveInstancePtr = std::unique_ptr<WaveInstance>;

// Scratch one thread needs to run build stages (tiling and neighbour sums). Make one per
// worker thread with WaveInstance::make_worker(); reuse it every frame.
class BuildWorker {
 public:
  BuildWorker();
  ~BuildWorker();
  BuildWorker(BuildWorker&&) noexcept;
  BuildWorker& operator=(BuildWorker&&) noexcept;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The FrameStats phase a build stage's time counts towards.
enum class BuildPhase : uint8_t { tiling, smoothing, normals, spray };

// The stages of a build, run in order; items of one stage are independent.
struct BuildPlan {
  uint32_t stage_count = 0;
  std::array<uint32_t, 24> items{};    // items of each stage (lines or strips)
  std::array<BuildPhase, 24> phase{};  // the phase of each stage, for a job system's timings
};

class WaveInstance {
 public:
  static Result<WaveInstancePtr> create(std::shared_ptr<const Asset> asset,
                                        const WaveSettings& settings);
  ~WaveInstance();
  // Moves playback on by `seconds` (>= 0), in O(lines) however far.
  Status advance(double seconds);
  // Exact time: jumps to playback time `seconds` (>= 0, forward or back) in O(lines). The
  // state is the one advancing from 0 to `seconds` gives, bit for bit, and what a build shows
  // (mesh, foam, spray) depends only on that time, not on earlier builds.
  Status set_time(double seconds);
  void reset();  // back to time 0
  // Level of detail between frames (not during a build): the thinning distance takes effect
  // at the next build; a new decimation tolerance re-decimates every stored outline once.
  Status set_lod(const LodSettings& lod);
  // Builds the frame for `view` into `out` (all stages on the calling thread).
  Status build(const View& view, FrameGeometry& out);
  // The same on `threads` threads: the caller's plus threads - 1 of a small pool the instance
  // starts on the first call (and again when `threads` changes) and joins when destroyed, so
  // steady-state calls with the same count allocate nothing.
  Status build_parallel(const View& view, FrameGeometry& out, uint32_t threads);

  // The same into caller spans (FrameSpans), each at least output_bounds() long, else an
  // invalid_argument naming the span and nothing written. `written` gets the counts; the
  // velocities, when given, are each vertex's velocity normal to the surface (the top of the
  // water at its x moving between the line's stored frame and the next: approximate under a
  // curl). All stages on the calling thread.
  Status build_into(const View& view, const FrameSpans& out, FrameCounts& written,
                    FrameStats* stats = nullptr);
  // The most vertices, indices and sprites a build of this instance writes (meshoptimizer
  // style); the static form needs only the asset and the settings (it ignores decimation,
  // which only lowers the count).
  FrameCounts output_bounds() const;
  static FrameCounts output_bounds(const Asset& asset, const WaveSettings& settings);

  // Job interface (ozz-style): begin_build() culls, sizes `out` and returns the plan; then for
  // each stage s in order, run_stage(s, begin, end, worker) over [0, plan.items[s]) split in
  // any ranges on any threads (one worker each), all ranges of s done before s + 1; then
  // end_build(). `out` must stay the same object throughout.
  Result<BuildPlan> begin_build(const View& view, FrameGeometry& out);
  void run_stage(uint32_t stage, uint32_t begin, uint32_t end, BuildWorker& worker,
                 FrameGeometry& out);
  Status end_build(FrameGeometry& out);
  BuildWorker make_worker() const;

  // Placement (placement.hpp): where the flume frame lies in the world. Call between builds;
  // it allocates (a few floats per line), so not every frame. On error the old one stays.
  Status set_placement(const WavePlacement& placement);
  const WavePlacement& placement() const;
  // [m] world y of still water: the level the ocean around the wave should be drawn at.
  float still_water_level() const;

  // Water queries at world (x, z) for the current time (time_seconds(); before the first
  // advance that is t = 0, a valid time). They describe the surface build() outputs at full
  // line resolution (no thinning; smoothing and edge taper included), whether or not it was
  // built. Const, allocation-free, safe from many threads while nothing advances or places
  // the instance. Off the wave: the still-water level, *on_wave = false. Error: x or z not
  // finite. The batch forms check every point first and write nothing on error.
  Result<float> water_height(float x, float z, bool* on_wave = nullptr) const;
  Result<std::array<float, 3>> surface_normal(float x, float z, bool* on_wave = nullptr) const;
  // The water's velocity normal to the surface, from the kinematic boundary condition
  // (dh/dt between the line's stored frame now and the next, over the frame interval x
  // sqrt(world_scale)); the part along the surface is not in the asset and is left 0.
  Result<std::array<float, 3>> water_velocity(float x, float z, bool* on_wave = nullptr) const;
  Result<WaterSample> sample_water(float x, float z) const;
  Status water_heights(std::span<const std::array<float, 2>> xz, std::span<float> heights,
                       std::span<uint8_t> on_wave = {}) const;
  Status sample_water(std::span<const std::array<float, 2>> xz, std::span<WaterSample> out) const;

  // Bounds of the surface (not the spray) in world space: the current frame's box (every
  // vertex a build now could output) and a box over the whole loop (every time).
  WorldBox frame_bounds() const;
  WorldBox loop_bounds() const;

  const WaveSettings& settings() const;
  uint64_t ticks() const;                    // sampler steps taken
  double time_seconds() const;               // playback time: ticks / tick_hz + the remainder
  double base_rate() const;                  // ds actually used [stored frames per tick]
  uint32_t line_frame(uint32_t line) const;  // the stored frame line k shows now
  const SpraySystem& spray() const;

 private:
  WaveInstance();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace breakwave
