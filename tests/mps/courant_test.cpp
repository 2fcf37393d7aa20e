// Validation: the step control holds time.courant (issue 15). The Courant number of a step is
// C = max |u_i| dt / l0 over the fluid at the end of the step, the largest fluid displacement
// of the step in spacings (StepStats::courant). Asked for 0.1, 0.5 and 1.0, the dam break
// through the wall impact and the beach through its first breakers must keep C at or under
// the request in every step taken, with no tolerance, and stay valid: every step succeeds
// (no NaN, the Poisson solve converges) and no fluid particle leaves the tank.
// Before the measured check in Solver::step() (the step chosen from the start velocity
// only), these runs measured: dam break 0.123 / 0.591 / 0.705 (with the shipped 0.6 m
// walls 0.157 / 1.246 / 6.154, 2 particles lost at 1.0); beach 0.114 / 2.432 / failed at
// t = 5.66 s with 16 particles out of the domain.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "simulation_helpers.hpp"

using namespace breakwave::bake;

namespace {

void expect_courant_held(const std::string& scene_file, double courant,
                         std::vector<std::string> overrides) {
  Scene scene;
  overrides.push_back("time.courant=" + std::to_string(courant));
  auto solver = test::load_solver(scene_file, overrides, &scene);
  ASSERT_TRUE(solver);
  ASSERT_EQ(solver->courant_limit(), courant);
  const std::size_t fluid = solver->fluid_count();
  double largest = 0.0;
  while (solver->time() < scene.end_time - 1e-12) {
    const breakwave::Status st = solver->step();
    ASSERT_TRUE(st.ok()) << st.message();
    ASSERT_LE(solver->last_step().courant, courant)
        << "step " << solver->step_count() << ", t = " << solver->time();
    largest = std::max(largest, solver->last_step().courant);
  }
  std::printf(
      "%s, time.courant %.1f, dt_max %.3g s, to t = %.2f s: %lld steps, %lld redone, max Courant "
      "%.4f\n",
      scene_file.c_str(), courant, solver->settings().dt_max, solver->time(),
      static_cast<long long>(solver->step_count()), static_cast<long long>(solver->retried_steps()),
      largest);
  EXPECT_EQ(solver->max_courant(), largest);
  EXPECT_EQ(solver->fluid_count(), fluid);
  EXPECT_EQ(solver->escaped_count(), 0u);
}

}  // namespace

// The whole scene (to t = 0.6 s, the scene's dt_max): the front reaches the far wall at
// t ~ 0.34 s and its jet runs up the wall; the tank walls are raised from 0.6 to 1.2 m so
// the jet, which rises above 0.6 m, stays in the tank (below 0.6 m the tank is the same).
const std::vector<std::string> kDamBreak{"tank.height=1.2"};
TEST(MpsValidation, CourantHeldDamBreak01) { expect_courant_held("dambreak.toml", 0.1, kDamBreak); }
TEST(MpsValidation, CourantHeldDamBreak05) { expect_courant_held("dambreak.toml", 0.5, kDamBreak); }
TEST(MpsValidation, CourantHeldDamBreak10) { expect_courant_held("dambreak.toml", 1.0, kDamBreak); }

// To t = 6 s at dt_max 5 ms: the first waves of the ramped paddle overturn on the slope
// between t = 3 and 6 s (a bake recording from t = 3 s to 6 s: 21 of 361 frames overturn,
// the tallest air pocket at t = 5.3 s).
const std::vector<std::string> kBeach{"time.end=6", "time.dt_max=0.005"};
TEST(MpsValidation, CourantHeldBeach01) { expect_courant_held("beach.toml", 0.1, kBeach); }
TEST(MpsValidation, CourantHeldBeach05) { expect_courant_held("beach.toml", 0.5, kBeach); }
TEST(MpsValidation, CourantHeldBeach10) { expect_courant_held("beach.toml", 1.0, kBeach); }
