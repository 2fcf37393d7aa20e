// The default beach, baked as shipped (no lid over the tank): its waves overturn on the slope
// near the break point and nowhere over the flat bed, and its splash candidates are spray,
// not the surface row, its loop does not jump at the wrap, and the runtime plays them as spray
// without belts across the lines.
// About half a minute of CPU (11,000 solver steps).
#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <string>

#include "../runtime/belt_measure.hpp"
#include "breakwave/bake/bake_job.hpp"
#include "seam_jump.hpp"

namespace breakwave::bake {
namespace {

// Every recorded frame scanned for overturning, over the flat bed and on the slope.
void survey_overturning(const Scene& s, const Recording& rec) {
  ASSERT_FALSE(s.slopes.empty());
  ASSERT_GT(rec.frames.size(), 500u);

  // The flat bed ends at the slope's toe; the slope meets the still water at the shoreline.
  const Slope& slope = s.slopes[0];
  const double depth = s.fluid.at(0).y_max;
  double shoreline = slope.x.back();
  for (size_t k = 0; k + 1 < slope.x.size(); ++k)
    if (slope.y[k] <= depth && slope.y[k + 1] >= depth)
      shoreline = slope.x[k] + (depth - slope.y[k]) / (slope.y[k + 1] - slope.y[k]) *
                                   (slope.x[k + 1] - slope.x[k]);
  // A pocket at least one particle high: the resolved curl of a plunger, not a wobble.
  OverturnSettings flat, beach;
  flat.min_gap = beach.min_gap = static_cast<float>(s.solver.l0);
  flat.x_max = static_cast<float>(slope.x.front());
  beach.x_min = flat.x_max;
  beach.x_max = static_cast<float>(shoreline);

  size_t on_slope = 0, on_flat = 0;
  std::set<long> periods;  // wave periods (since t = 0) with an overturning frame
  Overturn tallest;
  double tallest_time = 0;
  for (const RecordedFrame& f : rec.frames) {
    if (const Overturn o = find_overturn(f.outline, flat); o.overturns()) {
      ++on_flat;
      ADD_FAILURE() << "an overturn over the flat bed at t = " << f.time << " s: pocket " << o.gap
                    << " m at x = " << o.x << " m, lip " << o.lip << " m";
    }
    const Overturn o = find_overturn(f.outline, beach);
    if (!o.overturns()) continue;
    ++on_slope;
    periods.insert(static_cast<long>(f.time / s.wavemaker->motion.period));
    if (o.gap > tallest.gap) tallest = o, tallest_time = f.time;
  }
  std::printf(
      "overturning on the slope in %zu of %zu frames (%zu wave periods), on the flat bed in %zu; "
      "tallest "
      "pocket %.3f m at x = %.3f m (toe %.2f m, shoreline %.2f m), lip %.3f m above the bed's "
      "zero, t = %.3f s\n",
      on_slope, rec.frames.size(), periods.size(), on_flat, tallest.gap, tallest.x, slope.x.front(),
      shoreline, tallest.lip, tallest_time);
  // An ejected particle landing back on a crest over the flat bed made a hook there (issues
  // 3 and 4: 5 of 721 frames before the sheet rule of the free-surface check).
  EXPECT_EQ(on_flat, 0u);
  // The recording spans five periods; every breaking wave should curl, allow two to miss.
  EXPECT_GE(periods.size(), 3u);
  EXPECT_GE(tallest.x, beach.x_min);
  EXPECT_LE(tallest.x, beach.x_max);
  EXPECT_GT(tallest.lip, depth);  // the lip is a crest above the still water
}

// One test for all the checks: ctest runs each test in its own process, each would bake anew.
TEST(BeachValidation, OverturnsOnTheSlopeNeverOverTheFlatBedAndSplashIsSpray) {
  BakeSettings settings;
  auto scene = load_baked_scene(std::string(BREAKWAVE_SOURCE_DIR) + "/data/scenes/beach.toml",
                                Preset::standard, {}, &settings.bake_settings);
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  const Scene& s = scene.value();
  auto baked = run_bake(s, settings);
  ASSERT_TRUE(baked.ok()) << baked.status().message();
  const Recording& rec = baked.value().recording;
  survey_overturning(s, rec);
  // Splash candidates: spray, not the free-surface row (about width / l0 particles), of
  // which an n/n0 < 0.8 test alone takes about half (90 per frame).
  double candidates = 0;
  for (const RecordedFrame& f : rec.frames) candidates += double(f.splash.size());
  candidates /= double(rec.frames.size());
  const double surface_row = s.tank.width / s.solver.l0;
  std::printf("splash candidates %.1f per frame; surface row about %.0f particles\n", candidates,
              surface_row);
  EXPECT_LT(candidates, 0.25 * surface_row);

  // The seam blend: a line's step at the wrap of the output surface is at most twice its mean
  // step, both with all lines in phase (2 lines) and at the default fBm pace (8 lines). Without
  // the blend (the stored outlines put back as recorded) it measured RMS 1.47x / max 1.77x in
  // phase and 2.67x / 3.84x at the default pace (seam_report prints these).
  const BakeOutput& out = baked.value();
  ASSERT_GT(out.report.seam.frames, 0u);
  AssetData plain = out.asset;
  for (size_t f = 0; f < plain.frames.size(); ++f)
    plain.frames[f].outline = rec.frames[out.report.loop.start + f].outline;
  for (const bool in_phase : {true, false}) {
    testing::SeamJumpSettings js;
    js.in_phase = in_phase;
    js.lines = in_phase ? 2 : 8;
    auto measured_before = testing::measure_seam_jump(plain, js);
    auto measured_after = testing::measure_seam_jump(out.asset, js);
    ASSERT_TRUE(measured_before.ok()) << measured_before.status().message();
    ASSERT_TRUE(measured_after.ok()) << measured_after.status().message();
    const testing::SeamJump &before = measured_before.value(), &after = measured_after.value();
    std::printf(
        "%s: step at the wrap / mean step on the output surface: RMS %.2f -> %.2f, max %.2f -> "
        "%.2f after a %u-frame seam blend\n",
        in_phase ? "2 lines in phase" : "8 lines, default pace", before.ratio_rms(),
        after.ratio_rms(), before.ratio_max(), after.ratio_max(), out.report.seam.frames);
    EXPECT_LE(after.ratio_rms(), 2.0);
    EXPECT_LE(after.ratio_max(), 2.0);
    EXPECT_LT(after.ratio_rms(), before.ratio_rms());
    EXPECT_LT(after.ratio_max(), before.ratio_max());
  }

  // Spray played by the runtime from this asset: no belts across the lines (belt_measure.hpp).
  auto asset = Asset::from_data(baked.value().asset);
  ASSERT_TRUE(asset.ok()) << asset.status().message();
  testing::expect_no_belts(asset.value(), "beach", 100);
}

}  // namespace
}  // namespace breakwave::bake
