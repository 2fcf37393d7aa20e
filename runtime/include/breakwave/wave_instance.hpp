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
#include "breakwave/noise.hpp"
#include "breakwave/resource_limits.hpp"
#include "breakwave/spray.hpp"
#include "breakwave/status.hpp"
#include "breakwave/tiling.hpp"

namespace breakwave {

// What build() needs to know about the camera.
struct View {
  std::array<float, 16> view_projection{};  // column-major clip-from-world matrix (GL clip space)
  std::array<float, 3> eye{};               // camera position [m], for distance LOD
  bool cull = true;                         // false: build every line
};

struct SmoothingSettings {
  float weight = 0.5f;    // second pass (sec. 3.3): p += weight * (mean of the nearest tiling
                          //   neighbours on the adjacent lines - p), the part across the outline only
  uint32_t passes = 1;    // 0 .. 16
};

struct LodSettings {
  float decimation_tolerance = 0.0f;  // [m] asset units: Douglas-Peucker tolerance on outlines; 0 = off
  float thinning_distance = 0.0f;     // [m] world: beyond d use every 2nd line, beyond 2d every 4th ...; 0 = off
  uint32_t max_thinning = 8;          // largest line stride (power of two, 1 .. 64)
};

// Per-vertex foam (FrameGeometry's SurfaceVertex::foam): whitecaps where the wave breaks.
// Computed once per stored frame at create (the outlines are fixed), so a build only copies
// it. Two cues, the larger wins: the overturning lip (the outline runs backwards, against
// the wave travel, on the underside of a curl; spread along the outline from there so the
// tip and the top of the curl foam too) and splash candidates of that frame near the vertex.
struct FoamSettings {
  bool enabled = true;          // false: foam is 0 everywhere
  float lip_spread = 0.06f;     // [m] asset units: foam falls off linearly over this arc length
                                //   from where the outline runs backwards
  float splash_radius = 0.04f;  // [m] asset units: splash candidates this close add foam
  float splash_full = 3.0f;     // kernel-weighted candidates that make full foam (> 0)
};

struct WaveSettings {
  uint64_t seed = 1;
  uint32_t lines = 256;          // n: parallel 2D lines along z (1 .. 65536)
  float line_spacing = 0.02f;    // distance between lines along z, in asset metres
  float world_scale = 1.0f;      // lambda: lengths x lambda, times x sqrt(lambda) (Froude)
  double tick_hz = 60.0;         // sampler steps per second of playback (one step of eq. 8)
  double ds = 0.0;               // base rate: stored frames per tick; 0 = real time, i.e.
                                 //   1 / (tick_hz * frame_interval * sqrt(world_scale))
  uint32_t dk = 20;              // lines move on dk noise rows each time t wraps the table; 0 = off
  NoiseSettings noise;           // fBm: beta 2, table length 1024, values in [0.75, 1.25]
  SpraySettings spray;
  SmoothingSettings smoothing;
  FoamSettings foam;
  LodSettings lod;
  TilingWeights tiling_weights = TilingWeights::ekoule;
  ResourceLimits limits;         // what create may spend on an asset (resource_limits.hpp)
};

WaveSettings default_wave_settings();

class WaveInstance;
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
  std::array<uint32_t, 24> items{};     // items of each stage (lines or strips)
  std::array<BuildPhase, 24> phase{};   // the phase of each stage, for a job system's timings
};

class WaveInstance {
 public:
  static Result<WaveInstancePtr> create(std::shared_ptr<const Asset> asset,
                                        const WaveSettings& settings);
  ~WaveInstance();
  // Moves playback on by `seconds` (>= 0, at most 600 per call).
  Status advance(double seconds);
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
  void run_stage(uint32_t stage, uint32_t begin, uint32_t end, BuildWorker& worker, FrameGeometry& out);
  Status end_build(FrameGeometry& out);
  BuildWorker make_worker() const;

  const WaveSettings& settings() const;
  uint64_t ticks() const;           // sampler steps taken
  double time_seconds() const;      // playback time: ticks / tick_hz + the remainder
  double base_rate() const;         // ds actually used [stored frames per tick]
  uint32_t line_frame(uint32_t line) const;  // the stored frame line k shows now
  const SpraySystem& spray() const;

 private:
  WaveInstance();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace breakwave
