// Validation 4: extremes. Large Courant numbers, a tiny time step at rest, and a violent
// paddle stroke either run cleanly or stop with a clear error; never NaN, never a particle
// through a wall.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "simulation_helpers.hpp"

using namespace breakwave::bake;
using mps::ParticleType;

namespace {

bool all_finite(const mps::Solver& s) {
  const auto& p = s.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!std::isfinite(p.x[i]) || !std::isfinite(p.y[i]) || !std::isfinite(p.vx[i]) || !std::isfinite(p.vy[i]) ||
        !std::isfinite(p.p[i]))
      return false;
  return true;
}

}  // namespace

TEST(MpsValidation, Courant05StableOrClearError) {
  Scene scene;
  auto s = test::load_solver("dambreak.toml", {"time.courant=0.5", "time.dt_max=0.004", "time.end=0.3"}, &scene);
  ASSERT_TRUE(s);
  breakwave::Status st;
  while (st.ok() && s->time() < scene.end_time) {
    st = s->step();
    if (st.ok()) {
      ASSERT_TRUE(all_finite(*s)) << "t = " << s->time();
    }
  }
  if (!st.ok()) {
    EXPECT_NE(st.message().find("step"), std::string::npos) << st.message();
    std::printf("Courant 0.5 stopped with: %s\n", st.message().c_str());
  } else {
    std::printf("Courant 0.5: ran to t = %.3f s, max Courant %.3f\n", s->time(), s->max_courant());
  }
}

TEST(MpsValidation, TinyTimeStepKeepsRest) {
  // dt = 1e-5 s: 2000 steps of still water in a small tank stay still.
  auto text = parse_scene(
      "[physics]\nl0 = 0.01\n[time]\nend = 0.02\ndt = 1e-5\n[tank]\nwidth = 0.1\nheight = 0.15\n[[fluid]]\nx = [0.0, 0.1]\ny = [0.0, 0.1]\n",
      "tiny_dt.toml");
  ASSERT_TRUE(text.ok()) << text.status().message();
  auto made = make_solver(text.value());
  ASSERT_TRUE(made.ok()) << made.status().message();
  auto& s = made.value();
  for (int k = 0; k < 2000; ++k) ASSERT_TRUE(s->step().ok()) << k;
  std::vector<double> speed;
  const auto& p = s->particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.type[i] == ParticleType::fluid) speed.push_back(std::hypot(p.vx[i], p.vy[i]));
  std::sort(speed.begin(), speed.end());
  const double median = speed[speed.size() / 2], vmax = speed.back();
  std::printf("dt = 1e-5 s, t = %.3f s: median fluid speed %.2e m/s, max %.2e m/s\n", s->time(), median, vmax);
  // At rest: the median well below the hydrostatic bar (0.05 m/s), no particle set moving.
  EXPECT_LT(median, 1e-3);
  EXPECT_LT(vmax, 0.05);
  EXPECT_TRUE(all_finite(*s));
}

TEST(MpsValidation, ViolentPaddleNoNanNoLeak) {
  // A 0.1 m stroke at 0.5 s period in a short flume: far beyond a breaking-wave paddle.
  auto text = parse_scene(R"(
[physics]
l0 = 0.01
[time]
end = 0.5
[tank]
width = 0.8
height = 0.4
[wavemaker]
x = 0.06
stroke = 0.1
period = 0.5
ramp = 0.1
[[fluid]]
x = [0.06, 0.8]
y = [0.0, 0.15]
)",
                          "violent.toml");
  ASSERT_TRUE(text.ok()) << text.status().message();
  auto made = make_solver(text.value());
  ASSERT_TRUE(made.ok()) << made.status().message();
  mps::Solver& s = *made.value();
  const auto& motion = text->wavemaker->motion;
  breakwave::Status st;
  while (st.ok() && s.time() < 0.5) {
    st = s.step();
    if (!st.ok()) break;
    ASSERT_TRUE(all_finite(s));
    const double paddle = text->wavemaker->x + motion.displacement(s.time());
    const auto& p = s.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.type[i] != ParticleType::fluid) continue;
      // Through a wall = beyond the centres of its first particle layer, l0/2 inside it.
      const double half = 0.5 * s.settings().l0;
      ASSERT_GT(p.x[i], paddle - half) << "fluid behind the paddle at t = " << s.time();
      ASSERT_LT(p.x[i], 0.8 + half) << "fluid through the far wall at t = " << s.time();
      ASSERT_GT(p.y[i], -half) << "fluid through the floor at t = " << s.time();
    }
  }
  if (!st.ok()) std::printf("violent paddle stopped with: %s\n", st.message().c_str());
  EXPECT_TRUE(st.ok() || st.message().find("step") != std::string::npos);
}
