// breakwave-bake measure SCENE.toml --json OUT.json [-o OUT.bwave] [--preset P] [--set
// key=value]... Runs the same bake job as `bake` and writes what the convergence study
// (docs/trade-study.md, scripts/trade-report.sh) compares between resolutions: bake time, peak
// memory and, over every recorded frame, the top surface's envelope at fixed stations, the
// overturning pocket, the shoreline and the splash count. The derived observables (wave height
// before breaking, breaking point, breaker type, run-up) are computed from this file by
// scripts/trade/analyse.py, so a change of their definition does not need a new bake.
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "asset_file_io.hpp"  // the runtime's write_file_atomic (runtime/src, not installed)
#include "bake_setup.hpp"
#include "breakwave/bake/bake_job.hpp"
#include "breakwave/bake/output/printable.hpp"
#include "commands.hpp"

namespace breakwave::bake_cli {
namespace {

struct MeasureOptions {
  BakeJobOptions job;
  std::string json, out;
  double station_dx = 0.02;  // [m], the same for every preset so stations line up
};

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

// JSON number; a NaN (no crossing) is null.
std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// Highest crossing of the vertical line at x with the outline (NaN when none): the surface
// elevation a wave gauge at x would read (the lip's top where the crest overturns).
float top_at(const std::vector<Vec2f>& outline, float x) {
  float best = NAN;
  for (size_t k = 0; k + 1 < outline.size(); ++k) {
    const Vec2f a = outline[k], b = outline[k + 1];
    if ((a.x <= x) == (b.x <= x)) continue;
    const float y = a.y + (x - a.x) / (b.x - a.x) * (b.y - a.y);
    if (!(y <= best)) best = y;
  }
  return best;
}

int run_measure_command(const MeasureOptions& o) {
  auto fail = [](const std::string& what) {
    std::fprintf(stderr, "breakwave-bake measure: %s\n", bake::printable(what).c_str());
    return 1;
  };
  Result<BakeJob> job = prepare_bake_job(o.job, o.json);
  if (!job.ok()) return fail(job.status().message());
  const std::string load_before = load_average();
  Result<bake::BakeOutput> baked = run_bake_job(job.value(), o.job);
  if (!baked.ok()) return fail(baked.status().message() + "; " + o.json + " not written");
  const std::string load_after = load_average();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const bake::BakeOutput& b = baked.value();
  const bake::BakeReport& r = b.report;
  if (!o.out.empty())
    if (Status s = write_asset_file(b.asset, o.out); !s.ok()) return fail(s.message());

  const bake::Scene& sc = job.value().scene;
  const int stations = static_cast<int>(std::floor(sc.tank.width / o.station_dx));
  std::vector<double> eta_max(size_t(stations), NAN), eta_min(size_t(stations), NAN);
  bake::OverturnSettings pocket;  // as run_bake counts overturning frames
  pocket.min_gap = static_cast<float>(sc.solver.l0);
  std::ostringstream frames;
  for (size_t f = 0; f < b.recording.frames.size(); ++f) {
    const bake::RecordedFrame& fr = b.recording.frames[f];
    for (int s = 0; s < stations; ++s) {
      const float e = top_at(fr.outline, static_cast<float>((s + 0.5) * o.station_dx));
      if (!std::isfinite(e)) continue;
      eta_max[size_t(s)] =
          std::isfinite(eta_max[size_t(s)]) ? std::max(eta_max[size_t(s)], double(e)) : e;
      eta_min[size_t(s)] =
          std::isfinite(eta_min[size_t(s)]) ? std::min(eta_min[size_t(s)], double(e)) : e;
    }
    // The shore end: the vertex with the largest x (the outline runs paddle -> shore).
    Vec2f shore{NAN, NAN}, crest{NAN, NAN};
    for (const Vec2f& v : fr.outline) {
      if (!(v.x <= shore.x) || (v.x == shore.x && v.y > shore.y)) shore = v;
      if (!(v.y <= crest.y)) crest = v;
    }
    const bake::Overturn ov = bake::find_overturn(fr.outline, pocket);
    frames << (f ? ",\n    [" : "\n    [") << num(fr.time) << ',' << fr.splash.size() << ','
           << num(ov.gap) << ',' << num(ov.x) << ',' << num(ov.overturns() ? ov.x_lo : NAN) << ','
           << num(ov.lip) << ',' << num(shore.x) << ',' << num(shore.y) << ',' << num(crest.x)
           << ',' << num(crest.y) << ']';
  }
  auto list = [](const std::vector<double>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + num(v[i]);
    return s + "]";
  };
  const AssetMetadata& m = b.asset.meta;
  std::ostringstream j;
  j << "{\n  \"scene\": \"" << sc.name << "\",\n  \"scene_file\": \"" << o.job.scene
    << "\",\n  \"preset\": \"" << o.job.preset << "\",\n  \"l0\": " << num(sc.solver.l0)
    << ",\n  \"particles\": " << r.particles << ",\n  \"fluid_particles\": " << r.fluid_particles
    << ",\n  \"escaped\": " << r.escaped << ",\n  \"steps\": " << r.steps
    << ",\n  \"simulated_time\": " << num(r.simulated_time)
    << ",\n  \"seconds\": {\"simulate\": " << num(r.timings.simulate)
    << ", \"record\": " << num(r.timings.record) << ", \"loop\": " << num(r.timings.loop)
    << ", \"build\": " << num(r.timings.build) << ", \"total\": " << num(r.timings.total)
    << ", \"cpu_user\": "
    << num(double(usage.ru_utime.tv_sec) + 1e-6 * double(usage.ru_utime.tv_usec))
    << "},\n  \"peak_rss_mib\": " << num(double(usage.ru_maxrss) / 1024.0)
    << ",\n  \"load_before\": \"" << load_before << "\",\n  \"load_after\": \"" << load_after
    << "\",\n  \"frame_interval\": " << num(sc.output_interval)
    << ",\n  \"spin_up\": " << num(sc.spin_up)
    << ",\n  \"loop\": {\"frames\": " << b.asset.frames.size()
    << ", \"seam_error_max\": " << num(m.seam_error_max)
    << ", \"seam_error_rms\": " << num(m.seam_error_rms)
    << ", \"wave_height\": " << num(m.wave_height)
    << ", \"frame_motion_rms\": " << num(r.loop.frame_motion_rms)
    << "},\n  \"frames_recorded\": " << r.frames_recorded
    << ",\n  \"frames_overturning\": " << r.frames_overturning
    << ",\n  \"largest_pocket\": {\"gap\": " << num(r.overturn.gap)
    << ", \"x\": " << num(r.overturn.x) << ", \"frame\": " << r.overturn_frame
    << "},\n  \"mean_splash_stored\": " << num(r.mean_splash)
    << ",\n  \"mean_outline_vertices\": " << num(r.mean_outline_vertices)
    << ",\n  \"stations\": {\"dx\": " << num(o.station_dx) << ", \"eta_max\": " << list(eta_max)
    << ", \"eta_min\": " << list(eta_min) << "},\n"
    << "  \"frame_columns\": [\"time\", \"splash\", \"pocket\", \"pocket_x\", \"overturn_x_lo\", "
       "\"lip\", \"shore_x\", "
       "\"shore_y\", \"crest_x\", \"crest_y\"],\n  \"frames\": ["
    << frames.str() << "\n  ]\n}\n";
  // The runtime's atomic writer, as for assets: an interrupted run never leaves half a file.
  const std::string text = j.str();
  if (Status s = asset_format::write_file_atomic(o.json, std::as_bytes(std::span(text))); !s.ok())
    return fail(s.message());
  std::printf(
      "%s (%s, l0 = %.4g m): %zu particles, %lld steps, %.1f s (simulation %.1f s), peak %.0f MiB, "
      "load %s -> %s; "
      "%zu of %zu frames overturn -> %s\n",
      sc.name.c_str(), o.job.preset.c_str(), sc.solver.l0, r.particles,
      static_cast<long long>(r.steps), r.timings.total, r.timings.simulate,
      double(usage.ru_maxrss) / 1024.0, load_before.c_str(), load_after.c_str(),
      r.frames_overturning, r.frames_recorded, o.json.c_str());
  return 0;
}

}  // namespace

void add_measure_command(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<MeasureOptions>();
  CLI::App* cmd = app.add_subcommand(
      "measure", "Bake a scene and write the convergence study's measurements (JSON)");
  add_bake_job_options(*cmd, opts->job, "physics.l0=0.014");
  cmd->add_option("--json", opts->json, "Measurements (JSON); written atomically")->required();
  cmd->add_option("-o,--out", opts->out, "Also write the asset (.bwave)");
  cmd->add_option("--station-dx", opts->station_dx, "Spacing of the surface stations [m]")
      ->check(CLI::PositiveNumber);
  cmd->callback([opts, &exit_code] { exit_code = run_measure_command(*opts); });
}

}  // namespace breakwave::bake_cli
