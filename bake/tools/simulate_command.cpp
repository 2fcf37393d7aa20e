// breakwave-bake simulate SCENE.toml --out DIR: runs the MPS solver over the scene and
// writes particle snapshots (VTK .vtu + .pvd series, and CSV) at the output interval.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <new>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "breakwave/bake/output/printable.hpp"
#include "breakwave/bake/output/snapshot_writer.hpp"
#include "breakwave/bake/scene.hpp"
#include "commands.hpp"

namespace breakwave::bake_cli {
namespace {

struct SimulateOptions {
  std::string scene;
  std::string out;
  std::vector<std::string> overrides;
  int threads = 0;
  std::uint64_t max_memory = bake::kDefaultMaxMemory;
  bool no_csv = false, no_vtu = false, quiet = false;
};

// Progress: one redrawn line on a terminal, otherwise a plain line every few seconds (a
// log file then reads line by line, as `bake`'s does).
class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0) {}
  void operator()(const bake::mps::Solver& solver, double end_time, std::size_t snapshots) {
    if (quiet_) return;
    const double now =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (now - last_ < (tty_ ? 0.1 : 5.0)) return;
    last_ = now;
    std::fprintf(
        stderr,
        "%st = %8.4f / %.4f s  step %7lld  dt %.2e  Courant %.3f  Poisson it %3d  snapshots %zu%s",
        tty_ ? "\r" : "", solver.time(), end_time, static_cast<long long>(solver.step_count()),
        solver.last_step().dt, solver.last_step().courant, solver.last_step().poisson_iterations,
        snapshots, tty_ ? "   " : "\n");
    drew_ = tty_;
  }
  // Ends a redrawn line, so that what follows starts on its own.
  void end_line() {
    if (drew_) std::fprintf(stderr, "\n");
    drew_ = false;
  }

 private:
  bool quiet_, tty_, drew_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double last_ = -1e9;
};

int fail(Progress& progress, const std::string& what) {
  progress.end_line();
  std::fprintf(stderr, "breakwave-bake simulate: %s\n", bake::printable(what).c_str());
  return 1;
}

int simulate(const SimulateOptions& o, const bake::Scene& s, Progress& progress) {
  auto made = bake::make_solver(s);
  if (!made.ok()) return fail(progress, made.status().message());  // make_solver names the file
  bake::mps::Solver& solver = *made.value();
  // Staged: the files appear in --out only when the whole run has succeeded.
  bake::SeriesWriter series(o.out, s.name, !o.no_csv, !o.no_vtu);
  const auto t_start = std::chrono::steady_clock::now();
  // Snapshot k is the first state at or after t = spin_up + k * interval.
  std::int64_t next = 0;
  double iterations = 0.0;
  auto record_due = [&] {
    return solver.time() + 1e-12 >= s.spin_up + double(next) * s.output_interval;
  };
  const std::string nothing = "; nothing written to " + o.out;
  // Out of memory inside the solver comes back as a Status; name the scene as for a throw.
  const auto failed = [&](const Status& st) {
    return fail(
        progress,
        (st.code() == StatusCode::out_of_memory ? s.source + ": scene " + s.name + ": " : "") +
            st.message() + nothing);
  };
  while (true) {
    if (record_due()) {
      if (Status st = series.add(solver); !st.ok()) return failed(st);
      while (record_due()) ++next;
    }
    progress(solver, s.end_time, series.count());
    if (solver.time() >= s.end_time - 1e-12) break;
    if (Status st = solver.step(); !st.ok()) return failed(st);
    iterations += solver.last_step().poisson_iterations;
  }
  if (Status st = series.finish(); !st.ok()) return failed(st);
  progress.end_line();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  const double steps = double(std::max<std::int64_t>(solver.step_count(), 1));
  std::fprintf(stderr,
               "%s: %lld steps, %zu particles (%zu fluid), %s, %.1f Poisson iterations/step, "
               "%.3f s (%.3f ms/step), %zu snapshots in %s\n",
               s.name.c_str(), static_cast<long long>(solver.step_count()),
               solver.particles().size(), solver.fluid_count(),
               bake::mps::courant_summary(solver.courant_limit(), solver.max_courant(),
                                          solver.retried_steps())
                   .c_str(),
               iterations / steps, seconds, 1e3 * seconds / steps, series.count(), o.out.c_str());
  if (solver.escaped_count() > 0)
    std::fprintf(stderr, "%s: %zu fluid particles left the tank and were removed\n", s.name.c_str(),
                 solver.escaped_count());
  return 0;
}

int run_simulate(const SimulateOptions& o) {
#ifdef _OPENMP
  if (o.threads > 0) omp_set_num_threads(o.threads);
#endif
  Progress progress(o.quiet);
  auto scene = bake::load_scene(o.scene, o.overrides);
  if (!scene.ok()) return fail(progress, scene.status().message());
  const bake::Scene& s = scene.value();
  for (const std::string& note : s.notes) std::fprintf(stderr, "%s\n", note.c_str());
  if (Status st = bake::check_cost(s, o.max_memory); !st.ok()) return fail(progress, st.message());
  try {
    return simulate(o, s, progress);
  } catch (const std::bad_alloc&) {
    // The series' staging folder is gone with the unwinding: nothing is left in --out.
    return fail(progress, s.source + ": out of memory simulating scene " + s.name + " (estimated " +
                              std::to_string(bake::estimate_cost(s).particles()) +
                              " particles); nothing written to " + o.out);
  }
}

}  // namespace

void add_simulate_command(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Run the 2D MPS simulation of a scene and write particle snapshots");
  cmd->add_option("scene", opts->scene, "Scene file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", opts->out, "Output folder for the .vtu/.pvd/.csv series")->required();
  cmd->add_option("--set", opts->overrides,
                  "Override a scene key, e.g. --set solver.tolerance=1e-8 (repeatable)");
  cmd->add_option("--threads", opts->threads, "OpenMP threads (0 = default)")
      ->check(CLI::NonNegativeNumber);
  add_max_memory_option(*cmd, opts->max_memory);
  cmd->add_flag("--no-csv", opts->no_csv, "Do not write CSV snapshots");
  cmd->add_flag("--no-vtu", opts->no_vtu, "Do not write VTK snapshots");
  cmd->add_flag("--quiet", opts->quiet, "No progress line");
  cmd->callback([opts, &exit_code] { exit_code = run_simulate(*opts); });
}

}  // namespace breakwave::bake_cli
