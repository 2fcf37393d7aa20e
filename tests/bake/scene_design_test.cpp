// The shipped beach scene: its wave breaks as a plunger by the design rules in its comments
// (linear piston-wavemaker theory, Iribarren number), at about the paper's resolution, and
// the presets are a factor of about 4 in particle count apart.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "breakwave/bake/bake_job.hpp"

namespace breakwave::bake {
namespace {

const std::string kScenes = std::string(BREAKWAVE_SOURCE_DIR) + "/data/scenes/";
constexpr double kG = 9.81;

// Solves the linear dispersion relation omega^2 = g k tanh(k h) for k (Newton).
double wavenumber(double omega, double h) {
  double k = omega * omega / kG;  // deep-water start
  for (int i = 0; i < 50; ++i) {
    const double t = std::tanh(k * h);
    const double f = kG * k * t - omega * omega;
    const double df = kG * t + kG * k * h * (1 - t * t);
    k -= f / df;
  }
  return k;
}

struct Counts {
  size_t total = 0, fluid = 0;
};
Counts count_particles(const std::string& file, Preset preset) {
  auto scene = load_baked_scene(kScenes + file, preset, {});
  EXPECT_TRUE(scene.ok()) << scene.status().message();
  if (!scene.ok()) return {};
  auto built = build_particles(scene.value());
  EXPECT_TRUE(built.ok()) << built.status().message();
  if (!built.ok()) return {};
  const auto& p = built.value().particles;
  return {p.size(), p.count(mps::ParticleType::fluid)};
}

TEST(BeachScene, WaveShouldPlungeOnTheSlope) {
  auto loaded = load_scene(kScenes + "beach.toml");
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  const Scene& s = loaded.value();
  ASSERT_TRUE(s.wavemaker.has_value());
  ASSERT_EQ(s.fluid.size(), 1u);
  ASSERT_FALSE(s.slopes.empty());
  const double h = s.fluid[0].y_max;
  const double period = s.wavemaker->motion.period, stroke = s.wavemaker->motion.stroke;
  const double omega = 2 * std::numbers::pi / period;
  const double kh = wavenumber(omega, h) * h;
  // Piston wavemaker transfer function (Dean & Dalrymple, eq. 6.20).
  const double height = stroke * 2 * (std::cosh(2 * kh) - 1) / (std::sinh(2 * kh) + 2 * kh);
  const double l_deep = kG * period * period / (2 * std::numbers::pi);
  // Slope of the segment under the still-water line, where the wave breaks.
  const Slope& slope = s.slopes[0];
  double tan_beta = 0;
  for (size_t i = 1; i < slope.x.size(); ++i)
    if (slope.y[i - 1] < h) tan_beta = (slope.y[i] - slope.y[i - 1]) / (slope.x[i] - slope.x[i - 1]);
  const double iribarren = tan_beta / std::sqrt(height / l_deep);
  EXPECT_GT(iribarren, 0.4) << "surging/collapsing is above 2, spilling below 0.4";
  EXPECT_LT(iribarren, 2.0);
  // Not yet breaking on the flat bed (H/h well under 0.78), so it breaks on the slope.
  EXPECT_LT(height / h, 0.6);
  EXPECT_GT(height / h, 0.15) << "too small a wave to reach H/h = 0.78 before the shore";
  // Intermediate depth: the linear theory the numbers use holds.
  EXPECT_GT(kh, 0.3);
  EXPECT_LT(kh, 3.0);
}

// Default counts within 20% of the paper's; presets a factor 3-4.5 apart in fluid count
// (the draft's coarse lattice loses a little more at the slopes' edges).
void expect_resolution(const std::string& file, double paper_total, double paper_fluid) {
  const Counts draft = count_particles(file, Preset::draft);
  const Counts standard = count_particles(file, Preset::standard);
  const Counts fine = count_particles(file, Preset::fine);
  EXPECT_NEAR(double(standard.total), paper_total, 0.2 * paper_total) << file;
  EXPECT_NEAR(double(standard.fluid), paper_fluid, 0.2 * paper_fluid) << file;
  const double up = double(fine.fluid) / double(standard.fluid);
  const double down = double(standard.fluid) / double(draft.fluid);
  EXPECT_GT(up, 3.5) << file;
  EXPECT_LT(up, 4.5) << file;
  EXPECT_GT(down, 3.0) << file;
  EXPECT_LT(down, 4.5) << file;
}

TEST(BeachScene, ResolutionAboutThePapersAndPresetsAFactorFourApart) { expect_resolution("beach.toml", 2903, 1625); }
TEST(WharfScene, ResolutionAboutThePapersAndPresetsAFactorFourApart) { expect_resolution("wharf.toml", 3993, 2651); }

TEST(WharfScene, StandingWaveAtTheWallOvertopsTheDeck) {
  auto loaded = load_scene(kScenes + "wharf.toml");
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  const Scene& s = loaded.value();
  ASSERT_TRUE(s.wavemaker.has_value());
  // The wharf is the obstacle standing on the bed.
  const Box* wharf = nullptr;
  for (const Box& b : s.obstacles)
    if (b.y_min == 0.0) wharf = &b;
  ASSERT_NE(wharf, nullptr);
  const double h = s.fluid[0].y_max;
  const double period = s.wavemaker->motion.period, stroke = s.wavemaker->motion.stroke;
  const double kh = wavenumber(2 * std::numbers::pi / period, h) * h;
  const double height = stroke * 2 * (std::cosh(2 * kh) - 1) / (std::sinh(2 * kh) + 2 * kh);
  const double freeboard = wharf->y_max - h;
  EXPECT_GT(freeboard, 0.0) << "the deck must stand above the still water";
  // Crest of the standing wave at a reflecting wall: ~ H above still water (2H crest to trough).
  EXPECT_GT(height, freeboard) << "the water would not reach the deck";
  EXPECT_LT(height / h, 0.6) << "the wave would break before the wall";
  // The wall faces the fluid: the block starts where the water ends.
  EXPECT_DOUBLE_EQ(wharf->x_min, s.fluid[0].x_max);
}

TEST(BeachScene, GroundProfileFollowsBedAndSlope) {
  auto loaded = load_scene(kScenes + "beach.toml");
  ASSERT_TRUE(loaded.ok());
  const Scene& s = loaded.value();
  const std::vector<Vec2f> ground = scene_ground_profile(s);
  ASSERT_GE(ground.size(), 2u);
  EXPECT_FLOAT_EQ(ground.front().x, 0.0f);
  EXPECT_FLOAT_EQ(ground.front().y, 0.0f);
  EXPECT_FLOAT_EQ(ground.back().x, float(s.tank.width));
  EXPECT_FLOAT_EQ(ground.back().y, float(s.slopes[0].y.back()));
  for (size_t i = 1; i < ground.size(); ++i) EXPECT_GE(ground[i].x, ground[i - 1].x);
}

TEST(GroundProfile, GroundedBoxIsAStepWithVerticalFaces) {
  Scene s;
  s.tank.width = 3.0;
  s.obstacles.push_back(Box{2.0, 3.0, 0.0, 0.5});
  s.obstacles.push_back(Box{0.5, 0.8, 0.3, 0.4});  // floating: not ground
  const std::vector<Vec2f> g = scene_ground_profile(s);
  // Breakpoints 0, 0.5, 0.8 (flat: the floating box adds nothing above the bed), then the
  // wharf's vertical face at x = 2 as two points, and its deck.
  const std::vector<Vec2f> expected = {{0, 0}, {0.5f, 0}, {0.8f, 0}, {2, 0}, {2, 0.5f}, {3, 0.5f}};
  ASSERT_EQ(g.size(), expected.size());
  for (size_t i = 0; i < g.size(); ++i) {
    EXPECT_FLOAT_EQ(g[i].x, expected[i].x) << i;
    EXPECT_FLOAT_EQ(g[i].y, expected[i].y) << i;
  }
}

}  // namespace
}  // namespace breakwave::bake
