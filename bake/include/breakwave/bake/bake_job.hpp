// A bake job: scene -> MPS solver steps (spin-up, then recording at a fixed interval) ->
// outlines and splash candidates per frame -> loop segment -> AssetData. The CLI
// (`breakwave-bake bake`) writes the result with breakwave::write_asset_file, so a failed
// or interrupted bake never touches the output file.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "breakwave/asset.hpp"
#include "breakwave/bake/pipeline/loop_finder.hpp"
#include "breakwave/bake/pipeline/outline.hpp"
#include "breakwave/bake/pipeline/overturn.hpp"
#include "breakwave/bake/pipeline/recording.hpp"
#include "breakwave/bake/pipeline/seam_blend.hpp"
#include "breakwave/bake/scene.hpp"
#include "breakwave/status.hpp"

namespace breakwave::bake {

// Resolution presets: l0 times 2 (draft), 1 (default) or 1/2 (fine), so each is about a
// factor 4 in particle count from the next.
enum class Preset : uint8_t { draft, standard, fine };

// "draft" | "default" | "fine"; anything else is invalid_argument naming the value.
Result<Preset> parse_preset(const std::string& name);
const char* preset_name(Preset preset);

// Loads `path` with the overrides, then applies the preset by scaling physics.l0 (after the
// overrides, so `--set physics.l0=...` is scaled too). `bake_settings` receives the scene
// text with the preset and overrides, for AssetMetadata::bake_settings.
Result<Scene> load_baked_scene(const std::string& path, Preset preset,
                               const std::vector<std::string>& overrides,
                               std::string* bake_settings = nullptr);

struct BakeSettings {
  // Loop segment length, in wavemaker periods (scenes without a wavemaker: see loop.min_frames).
  LoopSettings loop;
  OutlineSettings outline;
  float splash_max_density_ratio = 0.95f;  // SplashSettings::max_density_ratio
  // Stored frames crossfaded into the run-up to the loop's start (seam_blend.hpp); 0: none.
  uint32_t seam_blend_frames = 24;
  // Stored in the asset's metadata (load_baked_scene fills it); the bake appends a comment
  // line with the seam blend asked for and used.
  std::string bake_settings;
};

enum class BakePhase : uint8_t { spin_up, record, loop, build };
const char* phase_name(BakePhase phase);

struct BakeProgress {
  BakePhase phase = BakePhase::spin_up;
  int64_t step = 0;
  double time = 0, end_time = 0;  // simulated [s]
  size_t frames = 0;              // recorded so far
  double elapsed = 0;             // wall time since the start [s]
};

// Wall time of each phase [s]: what the summary and docs/performance.md compare.
struct BakeTimings {
  double simulate = 0;  // solver steps only
  double record = 0;    // capture + outline + splash of the recorded frames
  double loop = 0;      // loop search
  double build = 0;     // AssetData assembly and validation, the overturning report
  double total = 0;
};

struct BakeReport {
  size_t particles = 0, fluid_particles = 0;
  size_t escaped = 0;  // fluid particles that left the tank and were removed (mps::Solver)
  int64_t steps = 0;
  double simulated_time = 0;
  // Step control (mps::Solver): time.courant (0 with a fixed time.dt), the largest Courant
  // number of the steps taken, and how many steps were redone at a smaller dt to hold it.
  double courant_requested = 0, max_courant = 0;
  int64_t retried_steps = 0;
  size_t frames_recorded = 0;
  double mean_outline_vertices = 0;  // over the stored frames
  double mean_splash = 0;            // splash candidates per stored frame
  // Overturning (overturn.hpp, air pocket >= l0) over every recorded frame: how many
  // frames overturn, and the tallest pocket seen, in which frame.
  size_t frames_overturning = 0;
  size_t overturn_frame = 0;
  Overturn overturn;
  LoopResult loop;       // loop.seam_error_*: D(sa, sb), before the seam blend
  SeamBlendResult seam;  // the blend and the seam error after it (what the metadata holds)
  BakeTimings timings;
};

struct BakeOutput {
  AssetData asset;
  BakeReport report;
  Recording recording;  // every recorded frame's outline and splash candidates (no particles)
};

// Runs the whole bake. `progress` (may be empty) is called about every `progress_every`
// steps and at each phase change. When `*cancel` becomes true the bake stops at the next
// step and fails with a message saying it was interrupted. Failures name the step, time or
// setting; nothing is written here.
Result<BakeOutput> run_bake(const Scene& scene, const BakeSettings& settings,
                            const std::function<void(const BakeProgress&)>& progress = {},
                            const std::atomic<bool>* cancel = nullptr, int64_t progress_every = 50);

// The static ground / wall polyline of a scene for rendering: the bed, slopes and grounded
// obstacles as heights over [0, width], with vertical jumps as two points at the same x.
std::vector<Vec2f> scene_ground_profile(const Scene& scene);

}  // namespace breakwave::bake
