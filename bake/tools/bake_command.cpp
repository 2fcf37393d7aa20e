// breakwave-bake bake SCENE.toml -o OUT.bwave [--preset draft|default|fine] [--set key=value]...
// Runs the bake job (bake_job.hpp), shows progress, writes the asset atomically and prints
// a summary. Ctrl-C stops at the next step; OUT is then left as it was.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "bake_setup.hpp"
#include "breakwave/bake/bake_job.hpp"
#include "breakwave/bake/output/printable.hpp"
#include "commands.hpp"

namespace breakwave::bake_cli {
namespace {

// A signal handler can only reach a global; lock-free atomics are safe to store from it.
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);
extern "C" void on_sigint(int) { g_interrupted.store(true, std::memory_order_relaxed); }

struct BakeOptions {
  BakeJobOptions job;
  std::string out;
  bool quiet = false;
};

// Progress: a redrawn bar on a terminal, otherwise a plain line every few seconds.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(bool quiet) : quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0) {}
  void operator()(const bake::BakeProgress& p) {
    if (quiet_) return;
    const bool phase_changed = p.phase != last_phase_;
    last_phase_ = p.phase;
    if (!tty_ && !phase_changed && p.elapsed - last_line_ < 5.0) return;
    if (tty_ && !phase_changed && p.elapsed - last_line_ < 0.1) return;
    last_line_ = p.elapsed;
    const double fraction = p.end_time > 0 ? std::min(1.0, p.time / p.end_time) : 0.0;
    const double eta = fraction > 0.01 ? p.elapsed * (1.0 - fraction) / fraction : -1.0;
    char eta_text[32];
    if (eta >= 0)
      std::snprintf(eta_text, sizeof eta_text, "%.0f s", eta);
    else
      std::snprintf(eta_text, sizeof eta_text, "?");
    if (tty_) {
      constexpr int kWidth = 30;
      const int filled = static_cast<int>(fraction * kWidth);
      std::string bar(static_cast<size_t>(filled), '#');
      bar.append(static_cast<size_t>(kWidth - filled), '-');
      std::fprintf(stderr, "\r%-8s [%s] step %7lld  t %7.3f / %.3f s  frames %5zu  ETA %-8s",
                   bake::phase_name(p.phase), bar.c_str(), static_cast<long long>(p.step), p.time,
                   p.end_time, p.frames, eta_text);
      drew_ = true;
    } else {
      std::fprintf(stderr, "%s: step %lld, t = %.3f / %.3f s, %zu frames, %.0f s elapsed, ETA %s\n",
                   bake::phase_name(p.phase), static_cast<long long>(p.step), p.time, p.end_time,
                   p.frames, p.elapsed, eta_text);
    }
  }
  void end_line() {
    if (drew_) std::fprintf(stderr, "\n");
    drew_ = false;
  }

 private:
  bool quiet_, tty_;
  bool drew_ = false;
  bake::BakePhase last_phase_ = bake::BakePhase::spin_up;
  double last_line_ = -1e9;
};

void print_summary(const bake::BakeReport& r, const AssetData& asset, size_t asset_bytes,
                   const std::string& out, double write_seconds) {
  const auto& m = asset.meta;
  const double frames = double(asset.frames.size());
  const double h = m.wave_height > 0 ? m.wave_height : 1.0;
  const double per_step = r.steps > 0 ? 1e3 * r.timings.simulate / double(r.steps) : 0.0;
  const double total = r.timings.total + write_seconds;
  // Raw data: every particle of every stored frame as the recorder sees it (id, type,
  // position, velocity, n/n0: 25 bytes). Mesh cache: 256 lines x outline vertices x 16 bytes.
  const double raw = double(r.particles) * 25.0 * frames;
  const double mesh_cache = 256.0 * r.mean_outline_vertices * 16.0 * frames;
  std::printf(
      "%s: %zu particles (%zu fluid), %lld steps to t = %.3f s, %s", m.scene_name.c_str(),
      r.particles, r.fluid_particles, static_cast<long long>(r.steps), r.simulated_time,
      bake::mps::courant_summary(r.courant_requested, r.max_courant, r.retried_steps).c_str());
  if (r.escaped > 0) std::printf("; %zu fluid particles left the tank and were removed", r.escaped);
  std::printf("\n");
  std::printf(
      "wall time %.2f s: simulation %.2f s (%.3f ms/step), recording %.2f s, loop %.2f s, build "
      "%.2f s, "
      "write %.2f s; whole bake / simulation = %.3f\n",
      total, r.timings.simulate, per_step, r.timings.record, r.timings.loop, r.timings.build,
      write_seconds, r.timings.simulate > 0 ? total / r.timings.simulate : 0.0);
  std::printf(
      "loop segment: frames %u .. %u of %zu recorded (%.0f frames, %.3f s = %.2f periods), phase "
      "error %.3f rad\n",
      m.loop_start, m.loop_end, r.frames_recorded, frames, frames * m.frame_interval,
      m.wavemaker_period > 0 ? frames * m.frame_interval / m.wavemaker_period : 0.0,
      r.loop.phase_error);
  std::printf(
      "seam error: max %.4f m (%.1f%% of H = %.3f m), RMS %.4f m (%.1f%%) after a %u-frame "
      "seam blend",
      m.seam_error_max, 100 * m.seam_error_max / h, m.wave_height, m.seam_error_rms,
      100 * m.seam_error_rms / h, r.seam.frames);
  std::printf(
      " (D(sa, sb) before it: max %.4f m, RMS %.4f m); frame-to-frame motion: RMS %.4f m, "
      "max %.4f m\n",
      r.loop.seam_error_max, r.loop.seam_error_rms, r.loop.frame_motion_rms,
      r.loop.frame_motion_max);
  if (r.overturn.overturns())
    std::printf(
        "overturning in %zu of %zu recorded frames; tallest air pocket %.3f m under a lip at x = "
        "%.3f m, "
        "y = %.3f m (recorded frame %zu)\n",
        r.frames_overturning, r.frames_recorded, r.overturn.gap, r.overturn.x, r.overturn.lip,
        r.overturn_frame);
  else
    std::printf("overturning in none of %zu recorded frames\n", r.frames_recorded);
  std::printf("frames stored %.0f, %.1f outline vertices and %.1f splash candidates per frame\n",
              frames, r.mean_outline_vertices, r.mean_splash);
  std::printf(
      "asset %s: %zu bytes (%.2f MB); raw particle data %.2f MB (ratio %.1f); per-frame 3D mesh "
      "cache "
      "%.2f MB (ratio %.1f)\n",
      out.c_str(), asset_bytes, asset_bytes / 1e6, raw / 1e6, raw / double(asset_bytes),
      mesh_cache / 1e6, mesh_cache / double(asset_bytes));
}

int run_bake_command(const BakeOptions& o) {
  auto fail = [](const std::string& what) {
    std::fprintf(stderr, "breakwave-bake bake: %s\n", bake::printable(what).c_str());
    return 1;
  };
  Result<BakeJob> job = prepare_bake_job(o.job, o.out);
  if (!job.ok()) return fail(job.status().message());

  g_interrupted.store(false);
  struct sigaction action = {};
  action.sa_handler = on_sigint;
  sigemptyset(&action.sa_mask);
  struct sigaction previous = {};
  sigaction(SIGINT, &action, &previous);
  ProgressPrinter printer(o.quiet);
  Result<bake::BakeOutput> baked = run_bake_job(
      job.value(), o.job, [&](const bake::BakeProgress& p) { printer(p); }, &g_interrupted);
  printer.end_line();
  sigaction(SIGINT, &previous, nullptr);
  if (!baked.ok()) return fail(baked.status().message() + "; " + o.out + " not written");

  const auto t0 = std::chrono::steady_clock::now();
  // Encoded once, by the atomic writer; the summary reads the size back from the file.
  if (Status s = write_asset_file(baked.value().asset, o.out); !s.ok()) return fail(s.message());
  const double write_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::error_code size_error;
  const auto asset_bytes = std::filesystem::file_size(o.out, size_error);
  if (size_error) return fail(o.out + " written but unreadable: " + size_error.message());
  print_summary(baked.value().report, baked.value().asset, static_cast<size_t>(asset_bytes), o.out,
                write_seconds);
  return 0;
}

}  // namespace

void add_bake_command(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<BakeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bake", "Simulate a scene and bake its loop segment into a .bwave wave asset");
  add_bake_job_options(*cmd, opts->job, "time.end=20");
  cmd->add_option("-o,--out", opts->out, "Output asset (.bwave); written atomically")->required();
  cmd->add_flag("--quiet", opts->quiet, "No progress output");
  cmd->callback([opts, &exit_code] { exit_code = run_bake_command(*opts); });
}

}  // namespace breakwave::bake_cli
