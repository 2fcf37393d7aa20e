// The set-up `bake` and `measure` share (bake_setup.hpp).
#include "bake_setup.hpp"

#include <cstdio>
#include <new>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "breakwave/bake/output/printable.hpp"
#include "commands.hpp"

namespace breakwave::bake_cli {

void add_bake_job_options(CLI::App& cmd, BakeJobOptions& o, const std::string& set_example) {
  cmd.add_option("scene", o.scene, "Scene file (TOML)")->required()->check(CLI::ExistingFile);
  cmd.add_option("--preset", o.preset, "Resolution: draft (l0 x 2), default, fine (l0 / 2)")
      ->check(CLI::IsMember({"draft", "default", "fine"}));
  cmd.add_option("--set", o.overrides,
                 "Override a scene key, e.g. --set " + set_example + " (repeatable)");
  cmd.add_option("--min-periods", o.min_periods, "Shortest loop segment, in wave periods")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--max-periods", o.max_periods,
                 "Longest loop segment, in wave periods (0: no limit)")
      ->check(CLI::NonNegativeNumber);
  cmd.add_option(
      "--seam-blend", o.seam_blend,
      "Stored frames crossfaded into the frames before the loop's start, so the wrap does not jump "
      "(0: none; at most the frames recorded before the loop)");
  cmd.add_option("--outline", o.outline,
                 "Outline border: grid (the paper's, on grid points), bilinear or quadratic "
                 "(sub-cell refined)")
      ->check(CLI::IsMember({"grid", "bilinear", "quadratic"}));
  cmd.add_option("--threads", o.threads, "OpenMP threads (0 = default)")
      ->check(CLI::NonNegativeNumber);
  add_max_memory_option(cmd, o.max_memory);
}

Result<BakeJob> prepare_bake_job(const BakeJobOptions& o, const std::string& output) {
#ifdef _OPENMP
  if (o.threads > 0) omp_set_num_threads(o.threads);
#endif
  Result<bake::Preset> preset = bake::parse_preset(o.preset);
  if (!preset.ok()) return preset.status();
  BakeJob job;
  Result<bake::Scene> scene =
      bake::load_baked_scene(o.scene, preset.value(), o.overrides, &job.settings.bake_settings);
  if (!scene.ok()) return scene.status();
  job.scene = std::move(scene).value();
  for (const std::string& note : job.scene.notes)
    std::fprintf(stderr, "%s\n", bake::printable(note).c_str());
  if (Status s = bake::check_cost(job.scene, o.max_memory); !s.ok())
    return Status(s.code(), s.message() + "; " + output + " not written");
  // grid: the paper's border on grid points; bilinear/quadratic: sub-cell refinement.
  job.settings.outline.refine = o.outline != "grid";
  job.settings.outline.splat =
      o.outline == "bilinear" ? bake::OutlineSplat::bilinear : bake::OutlineSplat::quadratic;
  job.settings.loop.min_periods = o.min_periods;
  job.settings.loop.max_periods = o.max_periods;
  job.settings.seam_blend_frames = o.seam_blend;
  return job;
}

Result<bake::BakeOutput> run_bake_job(
    const BakeJob& job, const BakeJobOptions& o,
    const std::function<void(const bake::BakeProgress&)>& progress,
    const std::atomic<bool>* cancel) {
  const std::string named = o.scene + ": scene " + job.scene.name + ": ";
  try {
    Result<bake::BakeOutput> baked = bake::run_bake(job.scene, job.settings, progress, cancel);
    // An allocation that failed inside the job names neither the file nor the scene.
    if (!baked.ok() && baked.status().code() == StatusCode::out_of_memory &&
        baked.status().message().find(o.scene) == std::string::npos)
      return Status(StatusCode::out_of_memory, named + baked.status().message());
    return baked;
  } catch (const std::bad_alloc&) {
    return Status(StatusCode::out_of_memory,
                  o.scene + ": out of memory baking scene " + job.scene.name + " (estimated " +
                      std::to_string(bake::estimate_cost(job.scene).particles()) + " particles)");
  }
}

}  // namespace breakwave::bake_cli
