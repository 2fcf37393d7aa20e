// run_bake (bake_job.hpp): drives the solver, the recorder, the loop finder and the asset
// builder, timing each phase.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <string>

#include "breakwave/bake/bake_job.hpp"
#include "breakwave/bake/pipeline/asset_builder.hpp"
#include "breakwave/bake/pipeline/recorder.hpp"

namespace breakwave::bake {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The still-water level [m]: the top of the initial water at the paddle side, i.e. of the
// water boxes that hold the paddle face at rest (or, without a wavemaker, the leftmost
// water). That is the level the waves travel on before they shoal; 0 without water.
double still_water_level(const Scene& scene) {
  if (scene.fluid.empty()) return 0.0;
  double x = scene.fluid.front().x_min;
  for (const Box& b : scene.fluid) x = std::min(x, b.x_min);
  if (scene.wavemaker) x = std::max(x, scene.wavemaker->x);
  double top = 0.0;
  for (const Box& b : scene.fluid)
    if (b.x_min <= x && x <= b.x_max) top = std::max(top, b.y_max);
  return top;
}

// The MPS solver seen as a particle source for the recorder.
class SolverSource final : public ParticleSource {
 public:
  SolverSource(const mps::Solver& solver, double omega) : solver_(solver), omega_(omega) {}
  double time() const override { return solver_.time(); }
  void capture(ParticleFrame& out) const override {
    const mps::Particles& p = solver_.particles();
    out.resize(p.size());
    out.time = solver_.time();
    out.wavemaker_phase = omega_ * solver_.time();
    out.l0 = solver_.settings().l0;
    for (size_t i = 0; i < p.size(); ++i) {
      out.id[i] = static_cast<uint32_t>(p.id[i]);
      out.type[i] = static_cast<ParticleType>(p.type[i]);  // same numbering (fluid, wall, dummy)
      out.x[i] = static_cast<float>(p.x[i]);
      out.y[i] = static_cast<float>(p.y[i]);
      out.vx[i] = static_cast<float>(p.vx[i]);
      out.vy[i] = static_cast<float>(p.vy[i]);
      out.density_ratio[i] = static_cast<float>(solver_.density_ratio(i));
    }
  }

 private:
  const mps::Solver& solver_;
  double omega_;
};

}  // namespace

const char* phase_name(BakePhase phase) {
  switch (phase) {
    case BakePhase::spin_up:
      return "spin-up";
    case BakePhase::record:
      return "record";
    case BakePhase::loop:
      return "loop";
    case BakePhase::build:
      return "build";
  }
  return "?";
}

Result<BakeOutput> run_bake(const Scene& scene, const BakeSettings& settings,
                            const std::function<void(const BakeProgress&)>& progress,
                            const std::atomic<bool>* cancel, int64_t progress_every) {
  const auto t_start = Clock::now();
  auto made = make_solver(scene);
  if (!made.ok()) return made.status();
  mps::Solver& solver = *made.value();
  const double period = scene.wavemaker ? scene.wavemaker->motion.period : 0.0;
  const double omega = period > 0 ? 2.0 * std::numbers::pi / period : 0.0;
  SolverSource source(solver, omega);

  RecorderSettings rec;
  rec.start_time = scene.spin_up;
  rec.frame_interval = scene.output_interval;
  rec.outline = settings.outline;
  rec.splash.max_density_ratio = settings.splash_max_density_ratio;
  Recorder recorder(rec);

  BakeOutput out;
  BakeReport& report = out.report;
  report.particles = solver.particles().size();
  report.fluid_particles = solver.fluid_count();
  BakeProgress state;
  state.end_time = scene.end_time;
  auto tell = [&](BakePhase phase) {
    if (!progress) return;
    state.phase = phase;
    state.step = solver.step_count();
    state.time = solver.time();
    state.frames = recorder.frame_count();
    state.elapsed = seconds_since(t_start);
    progress(state);
  };
  auto observe = [&]() -> Status {
    const auto t0 = Clock::now();
    auto taken = recorder.observe(source);
    report.timings.record += seconds_since(t0);
    return taken.ok() ? Status{} : taken.status();
  };

  tell(BakePhase::spin_up);
  if (Status s = observe(); !s.ok()) return s;
  while (solver.time() < scene.end_time - 1e-12) {
    if (cancel != nullptr && cancel->load(std::memory_order_relaxed))
      return Status(StatusCode::internal, "interrupted at step " +
                                              std::to_string(solver.step_count()) +
                                              ", t = " + std::to_string(solver.time()) + " s");
    const auto t0 = Clock::now();
    Status s = solver.step();
    report.timings.simulate += seconds_since(t0);
    if (!s.ok()) return s;
    if (Status r = observe(); !r.ok()) return r;
    const BakePhase phase = solver.time() < scene.spin_up ? BakePhase::spin_up : BakePhase::record;
    if (progress_every > 0 && (solver.step_count() % progress_every == 0 || phase != state.phase))
      tell(phase);
  }
  report.steps = solver.step_count();
  report.simulated_time = solver.time();
  report.courant_requested = solver.courant_limit();
  report.max_courant = solver.max_courant();
  report.retried_steps = solver.retried_steps();
  report.escaped = solver.escaped_count();
  report.frames_recorded = recorder.frame_count();

  tell(BakePhase::loop);
  auto t0 = Clock::now();
  LoopSettings loop = settings.loop;
  loop.period = period;
  auto found = find_loop(recorder.recording().frames, scene.output_interval, loop);
  report.timings.loop = seconds_since(t0);
  if (!found.ok())
    return Status(found.status().code(), "loop segment: " + found.status().message() + " (" +
                                             std::to_string(report.frames_recorded) +
                                             " frames recorded after the " +
                                             std::to_string(scene.spin_up) + " s spin-up)");
  report.loop = found.value();

  tell(BakePhase::build);
  t0 = Clock::now();
  AssetMetadata meta;
  meta.scene_name = scene.name;
  // The flume including its walls' outer faces is not needed: the tank interior is the domain.
  meta.domain_min = {0.0f, 0.0f};
  meta.domain_max = {static_cast<float>(scene.tank.width), static_cast<float>(scene.tank.height)};
  meta.wavemaker_period = period;
  meta.still_water_level = still_water_level(scene);
  const std::vector<Vec2f> ground = scene_ground_profile(scene);
  auto asset = build_asset(recorder.recording(), report.loop, ground, std::move(meta));
  if (!asset.ok()) return asset.status();
  out.asset = std::move(asset.value());
  auto seam =
      blend_seam(recorder.recording(), report.loop, loop, settings.seam_blend_frames, out.asset);
  if (!seam.ok()) return seam.status();
  report.seam = seam.value();
  // What was asked for and what the recording allowed (frames before the loop's start).
  out.asset.meta.bake_settings = settings.bake_settings + "# --seam-blend " +
                                 std::to_string(settings.seam_blend_frames) + " (" +
                                 std::to_string(report.seam.frames) + " frames blended)\n";
  if (Status s = validate_asset_data(out.asset); !s.ok())
    return Status(StatusCode::internal, "seam blend: " + s.message());
  // Overturning over the whole recording, not only the segment: the scene's claim.
  OverturnSettings pocket;
  pocket.min_gap = static_cast<float>(scene.solver.l0);
  const std::vector<RecordedFrame>& frames = recorder.recording().frames;
  for (size_t f = 0; f < frames.size(); ++f) {
    const Overturn o = find_overturn(frames[f].outline, pocket);
    if (!o.overturns()) continue;
    ++report.frames_overturning;
    if (o.gap > report.overturn.gap) {
      report.overturn = o;
      report.overturn_frame = f;
    }
  }
  report.timings.build = seconds_since(t0);
  double vertices = 0, splash = 0;
  for (const AssetFrame& f : out.asset.frames) {
    vertices += double(f.outline.size());
    splash += double(f.splash.size());
  }
  const double n = double(std::max<size_t>(out.asset.frames.size(), 1));
  report.mean_outline_vertices = vertices / n;
  report.mean_splash = splash / n;
  out.recording = recorder.take();
  report.timings.total = seconds_since(t_start);
  return out;
}

}  // namespace breakwave::bake
