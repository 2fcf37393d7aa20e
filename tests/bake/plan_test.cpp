// The planner's pick logic (trade_plan.hpp) on a small curves file whose numbers are chosen
// so each pick can be worked out by hand: f = 720 / (2 tan 25 deg) = 772.0 px per radian.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "breakwave/bake/trade_plan.hpp"

namespace breakwave::bake {
namespace {

const std::string kCurves = std::string(BREAKWAVE_TEST_DATA_DIR) + "/trade_curves_small.toml";
constexpr double kFocal = 720.0 / (2.0 * 0.46630765815499858);  // 720 / (2 tan 25 deg)

TradeCurves curves() {
  auto c = load_trade_curves(kCurves);
  EXPECT_TRUE(c.ok()) << c.status().message();
  return c.value();
}

PlanRequest request(double distance, double scale = 1.0) {
  PlanRequest r;
  r.scene = "flume";
  r.scale = scale;
  r.distance = distance;
  r.resolution_px = 720;
  r.fov_degrees = 50;
  return r;
}

TEST(TradePlan, PixelsScaleWithFroudeLengthAndDistance) {
  EXPECT_NEAR(error_pixels(request(1.0), 1e-3), kFocal * 1e-3, 1e-9);
  // lambda 10 at 10 m looks like lambda 1 at 1 m.
  EXPECT_NEAR(error_pixels(request(10.0, 10.0), 1e-3), error_pixels(request(1.0), 1e-3), 1e-12);
}

TEST(TradePlan, FarCameraGetsTheCoarsestBakeNearOneTheReference) {
  const TradeCurves c = curves();
  // draft's envelope max 40 mm: under 1 px from 0.040 * f = 30.9 m on.
  auto far = make_plan(c, request(32.0));
  ASSERT_TRUE(far.ok()) << far.status().message();
  EXPECT_EQ(far.value().bake.preset, "draft");
  EXPECT_LE(far.value().bake_error_px, 1.0);
  auto mid = make_plan(c, request(29.0));  // draft 1.06 px; default's 10 mm 0.27 px
  ASSERT_TRUE(mid.ok());
  EXPECT_EQ(mid.value().bake.preset, "default");
  auto near = make_plan(c, request(5.0));  // default 1.54 px: only the reference is left
  ASSERT_TRUE(near.ok());
  EXPECT_EQ(near.value().bake.preset, "fine");
  EXPECT_TRUE(near.value().bake.is_reference);
  EXPECT_FALSE(near.value().notes.empty());
}

TEST(TradePlan, DecimationStopsAtTheFirstToleranceOverBudget) {
  const TradeCurves c = curves();
  // Budget 1/sqrt(3) px. p99 2 / 4 / 3 mm: at 10 m 0.154 / 0.309 / 0.232 px, all in budget:
  // 5 mm. At 3 m: 0.515 / 1.03 px: 1 mm, and 5 mm is not taken although its p99 is smaller,
  // because 2 mm before it failed.
  auto far = make_plan(c, request(10.0));
  ASSERT_TRUE(far.ok());
  EXPECT_DOUBLE_EQ(far.value().decimation_tolerance, 0.005);
  auto near = make_plan(c, request(3.0));
  ASSERT_TRUE(near.ok());
  EXPECT_DOUBLE_EQ(near.value().decimation_tolerance, 0.001);
  EXPECT_EQ(near.value().smoothing_passes, 1u);  // 4 mm at 3 m: 1.03 px
  EXPECT_EQ(far.value().smoothing_passes, 0u);   // at 10 m: 0.31 px
}

TEST(TradePlan, ThinningDistanceKeepsEveryStrideUnderBudget) {
  const TradeCurves c = curves();
  auto p = make_plan(c, request(3.0));
  ASSERT_TRUE(p.ok());
  // Stride s from s/2 d on: d >= 2 e_s f / (s budget); s = 2: 8 mm -> 10.70 m, s = 4: 16 mm
  // -> 10.70 m.
  const double budget = 1.0 / std::sqrt(3.0);
  const double expected =
      std::max(2 * 0.008 * kFocal / (2 * budget), 2 * 0.016 * kFocal / (4 * budget));
  EXPECT_NEAR(p.value().thinning_distance, expected, 1e-9);
  EXPECT_EQ(p.value().max_thinning, 4u);
  EXPECT_EQ(p.value().stride, 1u);  // 3 m is nearer than the thinning distance: every line
  EXPECT_EQ(p.value().lines, 256u);
  auto far = make_plan(c, request(4.5 * expected));  // past 2 d: stride 4
  ASSERT_TRUE(far.ok());
  EXPECT_EQ(far.value().stride, 4u);
  EXPECT_EQ(far.value().built_lines, 64u);
  EXPECT_LE(far.value().stride_error_px, 1.0 / std::sqrt(3.0));
}

TEST(TradePlan, CostFollowsTheLinesBuiltAndTheSavings) {
  const TradeCurves c = curves();
  auto p = make_plan(c, request(3.0));  // 256 lines (1.0 ms), decimation 1 mm (0.5x)
  ASSERT_TRUE(p.ok());
  EXPECT_NEAR(p.value().build_ms, 0.5, 1e-9);
  EXPECT_NEAR(p.value().fps_full_quality, 25.0, 1e-9);
  PlanRequest longer = request(3.0);
  longer.crest_length = 256 * 0.02 * 4;  // four times the crest: 1024 lines
  auto q = make_plan(c, longer);
  ASSERT_TRUE(q.ok());
  EXPECT_EQ(q.value().lines, 1024u);
  EXPECT_NEAR(q.value().build_ms, 4.0 * 0.5, 1e-9);
}

TEST(TradePlan, ABakeWithAnotherBreakerTypeIsSkippedUnlessAllowed) {
  TradeCurves c = curves();
  c.scenes["flume"][0].breaker_type = "spilling";  // draft
  auto p = make_plan(c, request(32.0));
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.value().bake.preset, "default");
  PlanRequest any = request(32.0);
  any.same_breaker = false;
  EXPECT_EQ(make_plan(c, any).value().bake.preset, "draft");
}

TEST(TradePlan, BadRequestsAndFilesSayWhat) {
  const TradeCurves c = curves();
  PlanRequest unknown = request(3.0);
  unknown.scene = "harbour";
  auto u = make_plan(c, unknown);
  ASSERT_FALSE(u.ok());
  EXPECT_NE(u.status().message().find("harbour"), std::string::npos);
  EXPECT_NE(u.status().message().find("flume"), std::string::npos);
  EXPECT_FALSE(make_plan(c, request(0.0)).ok());
  EXPECT_FALSE(make_plan(c, request(3.0, -1.0)).ok());

  const std::string path =
      (std::filesystem::temp_directory_path() / "breakwave_plan_bad.toml").string();
  {
    std::ofstream f(path);
    f << "[runtime]\nline_spacing = 0.02\n[[runtime.knob]]\ngroup = \"full\"\nvalue = 0\n";  // no
                                                                                             // build_ms
  }
  auto bad = load_trade_curves(path);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find(path), std::string::npos) << bad.status().message();
  EXPECT_NE(bad.status().message().find("runtime.knob.build_ms"), std::string::npos)
      << bad.status().message();
  std::filesystem::remove(path);
  auto missing = load_trade_curves(path);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find(path), std::string::npos);
}

}  // namespace
}  // namespace breakwave::bake
