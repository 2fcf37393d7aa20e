// breakwave-bake plan SCENE --scale LAMBDA --distance D --resolution H [--fov DEG] [--tolerance PX]
// Prints the cheapest bake preset, line count and LOD settings whose surface error stays under
// the tolerance for that camera (trade_plan.hpp), from the trade study's measured curves.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "breakwave/bake/trade_plan.hpp"
#include "commands.hpp"

#ifndef BREAKWAVE_TRADE_CURVES
#define BREAKWAVE_TRADE_CURVES "data/trade/curves.toml"
#endif

namespace breakwave::bake_cli {
namespace {

struct PlanOptions {
  std::string scene, curves = BREAKWAVE_TRADE_CURVES, metric = "p99";
  bool any_breaker = false;
  bake::PlanRequest request;
};

int run_plan_command(PlanOptions o) {
  auto fail = [](const std::string& what) {
    std::fprintf(stderr, "breakwave-bake plan: %s\n", what.c_str());
    return 1;
  };
  // A scene file or a scene name: the curves are keyed by the scene's name (beach.toml -> beach).
  o.request.scene = std::filesystem::path(o.scene).stem().string();
  o.request.same_breaker = !o.any_breaker;
  o.request.metric = o.metric == "rms"   ? bake::ErrorMetric::rms
                     : o.metric == "max" ? bake::ErrorMetric::max
                                         : bake::ErrorMetric::p99;
  auto curves = bake::load_trade_curves(o.curves);
  if (!curves.ok()) return fail(curves.status().message());
  auto made = bake::make_plan(curves.value(), o.request);
  if (!made.ok()) return fail(made.status().message());
  const bake::Plan& p = made.value();
  const bake::PlanRequest& r = o.request;
  std::printf(
      "%s at world scale %g, seen from %g m on %g px (field of view %g deg): tolerance %g px (%s "
      "error)\n",
      r.scene.c_str(), r.scale, r.distance, r.resolution_px, r.fov_degrees, r.tolerance_px,
      o.metric.c_str());
  std::printf("bake:    %s (l0 = %g m): breakwave-bake bake %s -o %s.bwave", p.bake.label.c_str(),
              p.bake.l0, o.scene.c_str(), r.scene.c_str());
  if (p.bake.label == p.bake.preset)
    std::printf(" --preset %s\n", p.bake.preset.c_str());
  else
    std::printf(" --set physics.l0=%g\n", p.bake.l0);
  std::printf(
      "         surface envelope %.2f px from the finest bake; %s breakers; measured %.0f s (%.2fx "
      "the default "
      "preset, load %s)\n",
      p.bake_error_px, p.bake.breaker_type.c_str(), p.bake.seconds, p.bake.seconds_over_default,
      p.bake.load.c_str());
  std::printf(
      "runtime: lines = %u, line_spacing = %g (asset m); at %g m thinning keeps every %u of them "
      "(%u lines built, %.2f px)\n",
      p.lines, p.line_spacing, r.distance, p.stride, p.built_lines, p.stride_error_px);
  std::printf("         lod.decimation_tolerance = %g (asset m, %.2f px); smoothing.passes = %u",
              p.decimation_tolerance, p.decimation_error_px, p.smoothing_passes);
  if (p.smoothing_passes == 0) std::printf(" (%.2f px)", p.smoothing_error_px);
  std::printf("\n         lod.thinning_distance = %g (world m), lod.max_thinning = %u\n",
              p.thinning_distance, p.max_thinning);
  std::printf(
      "cost:    build about %.2f ms per frame on one core (at most: farther lines thin more)",
      p.build_ms);
  if (p.fps_full_quality > 0)
    std::printf(
        "; llvmpipe, full quality, this many lines: %.0f fps as the study measured it "
        "(load-dependent)",
        p.fps_full_quality);
  std::printf("\n");
  for (const std::string& n : p.notes) std::printf("note:    %s\n", n.c_str());
  return 0;
}

}  // namespace

void add_plan_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand("plan",
                                     "Pick the cheapest bake preset and runtime settings whose "
                                     "surface error stays under a pixel tolerance");
  cmd->add_option("scene", o->scene,
                  "Scene file or name (its measured curves are looked up by name)")
      ->required();
  cmd->add_option("--scale", o->request.scale, "World scale lambda (Froude: lengths x lambda)")
      ->required()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--distance", o->request.distance,
                  "Camera distance to the nearest part of the wave [world m]")
      ->required()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--resolution", o->request.resolution_px, "Vertical resolution [px]")
      ->required()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--fov", o->request.fov_degrees,
                  "Vertical field of view [deg] (default 50, breakwave-play's)")
      ->check(CLI::Range(0.1, 179.0));
  cmd->add_option("--tolerance", o->request.tolerance_px, "Largest surface error [px] (default 1)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--crest", o->request.crest_length,
                  "Crest length to cover [world m] (default 256 measured lines)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--metric", o->metric,
                  "Which error must stay under the tolerance: rms, p99 (default) or max")
      ->check(CLI::IsMember({"rms", "p99", "max"}));
  cmd->add_flag("--any-breaker", o->any_breaker,
                "Also pick a bake whose breaker type differs from the finest bake's");
  cmd->add_option("--curves", o->curves,
                  "The study's curves (default: the source tree's data/trade/curves.toml)");
  cmd->callback([o, &exit_code] { exit_code = run_plan_command(*o); });
}

}  // namespace breakwave::bake_cli
