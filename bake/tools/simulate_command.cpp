// breakwave-bake simulate SCENE.toml --out DIR: runs the MPS solver over the scene and
// writes particle snapshots (VTK .vtu + .pvd series, and CSV) at the output interval.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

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
  bool no_csv = false, no_vtu = false, quiet = false;
};

int run_simulate(const SimulateOptions& o) {
#ifdef _OPENMP
  if (o.threads > 0) omp_set_num_threads(o.threads);
#endif
  auto scene = bake::load_scene(o.scene, o.overrides);
  if (!scene.ok()) {
    std::fprintf(stderr, "breakwave-bake simulate: %s\n", scene.status().message().c_str());
    return 1;
  }
  auto made = bake::make_solver(scene.value());
  if (!made.ok()) {
    std::fprintf(stderr, "breakwave-bake simulate: %s\n", made.status().message().c_str());
    return 1;
  }
  bake::mps::Solver& solver = *made.value();
  const bake::Scene& s = scene.value();
  bake::SeriesWriter series(o.out, s.name, !o.no_csv, !o.no_vtu);
  const auto t_start = std::chrono::steady_clock::now();
  // Snapshot k is the first state at or after t = spin_up + k * interval.
  std::int64_t next = 0;
  double iterations = 0.0;
  auto record_due = [&] { return solver.time() + 1e-12 >= s.spin_up + double(next) * s.output_interval; };
  if (record_due()) {
    if (Status st = series.add(solver); !st.ok()) {
      std::fprintf(stderr, "breakwave-bake simulate: %s\n", st.message().c_str());
      return 1;
    }
    ++next;
  }
  while (solver.time() < s.end_time - 1e-12) {
    if (Status st = solver.step(); !st.ok()) {
      std::fprintf(stderr, "\nbreakwave-bake simulate: %s; no output written\n", st.message().c_str());
      return 1;
    }
    iterations += solver.last_step().poisson_iterations;
    if (record_due()) {
      if (Status st = series.add(solver); !st.ok()) {
        std::fprintf(stderr, "\nbreakwave-bake simulate: %s; no output written\n", st.message().c_str());
        return 1;
      }
      while (record_due()) ++next;
      if (!o.quiet)
        std::fprintf(stderr, "\rt = %8.4f / %.4f s  step %7lld  dt %.2e  Courant %.3f  Poisson it %3d  snapshots %zu   ",
                     solver.time(), s.end_time, static_cast<long long>(solver.step_count()), solver.last_step().dt,
                     solver.last_step().courant, solver.last_step().poisson_iterations, series.count());
    }
  }
  if (Status st = series.finish(); !st.ok()) {
    std::fprintf(stderr, "\nbreakwave-bake simulate: %s\n", st.message().c_str());
    return 1;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  const double steps = double(std::max<std::int64_t>(solver.step_count(), 1));
  std::fprintf(stderr,
               "\n%s: %lld steps, %zu particles (%zu fluid), %s, %.1f Poisson iterations/step, "
               "%.3f s (%.3f ms/step), %zu snapshots in %s\n",
               s.name.c_str(), static_cast<long long>(solver.step_count()),
               solver.particles().size(), solver.fluid_count(),
               bake::mps::courant_summary(solver.courant_limit(), solver.max_courant(),
                                          solver.retried_steps())
                   .c_str(),
               iterations / steps, seconds, 1e3 * seconds / steps, series.count(), o.out.c_str());
  if (solver.escaped_count() > 0)
    std::fprintf(stderr, "%s: %zu fluid particles left the tank and were removed\n", s.name.c_str(), solver.escaped_count());
  return 0;
}

}  // namespace

void add_simulate_command(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand("simulate", "Run the 2D MPS simulation of a scene and write particle snapshots");
  cmd->add_option("scene", opts->scene, "Scene file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", opts->out, "Output folder for the .vtu/.pvd/.csv series")->required();
  cmd->add_option("--set", opts->overrides, "Override a scene key, e.g. --set solver.tolerance=1e-8 (repeatable)");
  cmd->add_option("--threads", opts->threads, "OpenMP threads (0 = default)")->check(CLI::NonNegativeNumber);
  cmd->add_flag("--no-csv", opts->no_csv, "Do not write CSV snapshots");
  cmd->add_flag("--no-vtu", opts->no_vtu, "Do not write VTK snapshots");
  cmd->add_flag("--quiet", opts->quiet, "No progress line");
  cmd->callback([opts, &exit_code] { exit_code = run_simulate(*opts); });
}

}  // namespace breakwave::bake_cli
