// WaveInstance: one breaking wave in the world, expanded from a shared Asset.
// advance() moves every line along the loop segment at its own fBm-jittered pace
// (the seed paper's eqs. 8-11); build() tiles the lines' outlines into a surface
// and emits spray (sections 3.2, 3.3, 4).
//
// Coordinates: x along the flume, y up, z along the crest; line k lies at
// z = k * line_spacing * world_scale. Lengths scale by world_scale (lambda) and times by
// sqrt(lambda) (Froude similarity). Time is an integer tick counter plus a bounded remainder.
//
// Threads: an instance is used by one thread at a time, except that the stages of one build
// may run over disjoint item ranges on several threads (the job interface below). Instances
// sharing an asset are independent. No call throws; errors come back as a Status.
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "breakwave/asset.hpp"
#include "breakwave/frame_geometry.hpp"
#include "breakwave/status.hpp"
#include "breakwave/wave_settings.hpp"

namespace breakwave {

// What build() needs to know about the camera.
struct View {
  std::array<float, 16> view_projection{};  // column-major clip-from-world matrix (GL clip space)
  std::array<float, 3> eye{};               // camera position [m], for distance LOD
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

  // Job interface (ozz-style): begin_build() culls, sizes `out` and returns the plan; then for
  // each stage s in order, run_stage(s, begin, end, worker) over [0, plan.items[s]) split in
  // any ranges on any threads (one worker each), all ranges of s done before s + 1; then
  // end_build(). `out` must stay the same object throughout.
  Result<BuildPlan> begin_build(const View& view, FrameGeometry& out);
  void run_stage(uint32_t stage, uint32_t begin, uint32_t end, BuildWorker& worker,
                 FrameGeometry& out);
  Status end_build(FrameGeometry& out);
  BuildWorker make_worker() const;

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
