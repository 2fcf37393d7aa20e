// The planner's picks on the beach: a short default beach bake (2.5 s recorded, the loop of
// the shipped bake's resolution), played with the runtime settings `make_plan` picks from the
// study's curves (data/trade/curves.toml) for a camera at the planned distance, and compared
// with full quality: the surface error in pixels must stay under the tolerance.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "breakwave/bake/bake_job.hpp"
#include "breakwave/bake/trade_plan.hpp"
#include "breakwave/wave_instance.hpp"
#include "surface_error.hpp"

namespace breakwave::bake {
namespace {

const std::string kSource = BREAKWAVE_SOURCE_DIR;

std::shared_ptr<const Asset> short_beach() {
  static std::shared_ptr<const Asset> asset = [] {
    BakeSettings settings;
    // From t = 5 s the breakers plunge (docs/trade-study.md); three seconds hold a 2-period loop.
    auto scene = load_baked_scene(kSource + "/data/scenes/beach.toml", Preset::standard,
                                  {"time.end=8.0"}, &settings.bake_settings);
    EXPECT_TRUE(scene.ok()) << scene.status().message();
    auto baked = run_bake(scene.value(), settings);
    EXPECT_TRUE(baked.ok()) << baked.status().message();
    EXPECT_GT(baked.value().report.frames_overturning, 0u)
        << "the short beach must have plunging lips to measure";
    auto a = Asset::from_data(std::move(baked.value().asset));
    EXPECT_TRUE(a.ok()) << a.status().message();
    return a.value();
  }();
  return asset;
}

struct Case {
  double scale, distance, resolution, tolerance;
};

// Plays full quality and the plan side by side and returns the plan's error at the camera
// `distance` world metres in front of line 0, over the break zone.
testing::SurfaceError planned_error(const Plan& plan, const Case& c,
                                    const std::shared_ptr<const Asset>& asset) {
  WaveSettings full;
  full.world_scale = float(c.scale);
  full.lines = plan.lines;
  full.line_spacing = float(plan.line_spacing);
  WaveSettings planned = full;
  planned.lod.decimation_tolerance = float(plan.decimation_tolerance);
  planned.lod.thinning_distance = float(plan.thinning_distance);
  planned.lod.max_thinning = plan.max_thinning;
  planned.smoothing.passes = plan.smoothing_passes;
  auto a = WaveInstance::create(asset, full);
  auto b = WaveInstance::create(asset, planned);
  EXPECT_TRUE(a.ok() && b.ok());
  testing::ErrorCamera camera;
  camera.eye = {float(2.5 * c.scale), float(1.0 * c.scale), float(-c.distance)};
  camera.height_px = uint32_t(c.resolution);
  camera.fov_y_degrees = 50;
  View view;
  view.eye = camera.eye;
  view.cull = false;
  testing::SurfaceErrorMeter meter(camera);
  FrameGeometry ga, gb;
  for (int f = 0; f < 300; ++f) {
    a.value()->advance(1.0 / 60);
    b.value()->advance(1.0 / 60);
    EXPECT_TRUE(a.value()->build(view, ga).ok());
    EXPECT_TRUE(b.value()->build(view, gb).ok());
    if (f >= 60 && f % 12 == 0) meter.add(ga, gb);
  }
  return meter.result();
}

TEST(TradePlanBeach, PicksStayUnderTheTolerance) {
#ifdef _OPENMP
  omp_set_num_threads(1);  // a loaded 2-core machine: barriers cost more than they gain
#endif
  auto curves = load_trade_curves(kSource + "/data/trade/curves.toml");
  ASSERT_TRUE(curves.ok()) << curves.status().message();
  const auto asset = short_beach();
  ASSERT_TRUE(asset);
  // Near, middle and far at the asset's scale, and a 10x shore seen from 60 m (Froude).
  for (const Case& c :
       {Case{1, 3, 720, 1}, Case{1, 12, 720, 1}, Case{1, 40, 1080, 1}, Case{10, 60, 1080, 1}}) {
    PlanRequest r;
    r.scene = "beach";
    r.scale = c.scale;
    r.distance = c.distance;
    r.resolution_px = c.resolution;
    r.tolerance_px = c.tolerance;
    auto plan = make_plan(curves.value(), r);
    ASSERT_TRUE(plan.ok()) << plan.status().message();
    const Plan& p = plan.value();
    const testing::SurfaceError e = planned_error(p, c, asset);
    std::printf(
        "scale %g, %g m, %g px: decimation %g m, smoothing %u, thinning from %g m (max %u): "
        "p99 %.3f px, RMS %.3f px, max %.2f px over %zu vertices\n",
        c.scale, c.distance, c.resolution, p.decimation_tolerance, p.smoothing_passes,
        p.thinning_distance, p.max_thinning, e.p99_px, e.rms_px, e.max_px, e.samples);
    EXPECT_GT(e.samples, 1000u);
    EXPECT_LE(e.p99_px, c.tolerance) << "scale " << c.scale << ", distance " << c.distance;
  }
}

}  // namespace
}  // namespace breakwave::bake
