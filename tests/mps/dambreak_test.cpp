// Validation 1: dam break in the Koshizuka & Oka 1996 geometry (a = 0.25 m, l0 = 0.01 m).
// Surge front Z = x/a against T = t sqrt(2g/a) until the front reaches the far wall,
// compared with the K&O MPS curve, the K&O experiment and Martin & Moyce 1952.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "simulation_helpers.hpp"

using namespace breakwave::bake;

namespace {

struct FrontErrors {
  double ko_mps = 1e30, ko_experiment = 1e30, martin_moyce = 1e30;
  int n_mps = 0, n_exp = 0, n_mm = 0;
};

// Runs the dam break until the front reaches the far wall; mean |dZ| against each set.
FrontErrors run_dam_break(const std::vector<std::string>& overrides) {
  FrontErrors e;
  const auto reference = test::dambreak_reference();
  EXPECT_EQ(reference.size(), 3u);
  if (reference.size() != 3u) return e;
  Scene scene;
  auto solver = test::load_solver("dambreak.toml", overrides, &scene);
  EXPECT_TRUE(solver);
  if (!solver) return e;
  const test::SurgeFront run = test::run_surge_front(*solver, scene);
  EXPECT_TRUE(run.status.ok()) << run.status.message();
  if (!run.status.ok()) return e;
  const std::vector<double>& T = run.T;
  const std::vector<double>& Z = run.Z;
  const double iterations = run.poisson_iterations;
  e.ko_mps = test::mean_abs_difference(T, Z, reference.at("ko_mps"), &e.n_mps);
  e.ko_experiment = test::mean_abs_difference(T, Z, reference.at("ko_experiment"), &e.n_exp);
  e.martin_moyce = test::mean_abs_difference(T, Z, reference.at("martin_moyce"), &e.n_mm);
  std::printf(
      "dam break: %lld steps to T = %.3f, %zu particles, %.1f Poisson iterations/step, max Courant "
      "%.3f\n",
      static_cast<long long>(solver->step_count()), T.back(), solver->particles().size(),
      iterations / double(solver->step_count()), solver->max_courant());
  std::printf(
      "mean |dZ|: K&O MPS %.3f (%d points), K&O experiment %.3f (%d), Martin & Moyce %.3f (%d)\n",
      e.ko_mps, e.n_mps, e.ko_experiment, e.n_exp, e.martin_moyce, e.n_mm);
  return e;
}

}  // namespace

// The bars sit outside the noise of the front: one run's mean |dZ| moves with a 1-2 % change
// of dt_max (the surge is chaotic at the particle scale). Each bar is the largest of seven
// runs at dt_max x 0.98, 0.99, 0.995, 1.00, 1.005, 1.01, 1.02 plus half their range (a run
// beyond the seven may fall past their largest by about that), rounded up to 0.005:
//   FACTORS="0.98 0.99 0.995 1.00 1.005 1.01 1.02" scripts/dambreak-front-screen.sh build [KEYS]

// The scene as shipped, with the corrected divergence. Against the K&O MPS curve the seven
// runs give 0.018 0.012 0.023 0.019 0.035 0.009 0.018 (mean 0.019): bar 0.035 + 0.013 -> 0.05.
TEST(MpsValidation, DamBreakSurgeFront) {
  const FrontErrors e = run_dam_break({});
  RecordProperty("front_error_ko_mps", std::to_string(e.ko_mps));
  RecordProperty("front_error_ko_experiment", std::to_string(e.ko_experiment));
  RecordProperty("front_error_martin_moyce", std::to_string(e.martin_moyce));
  EXPECT_GE(e.n_mps, 5);
  EXPECT_GE(e.n_exp, 7);
  EXPECT_LE(e.ko_mps, 0.05);
  EXPECT_LE(e.ko_experiment, 0.35);
}

// The wave scenes' own solver settings (beach, wavemaker, wharf: the plain divergence, with
// which the beach's breakers do not curl over the flat bed, and collision_distance 0.65),
// the model the product bakes with. Ahead of the K&O MPS curve: the seven runs give
// 0.045 0.040 0.051 0.045 0.049 0.050 0.040 (mean 0.046): bar 0.051 + 0.006 -> 0.06.
TEST(MpsValidation, DamBreakSurgeFrontWaveSceneSettings) {
  const FrontErrors e =
      run_dam_break({"solver.divergence=plain", "solver.collision_distance=0.65"});
  RecordProperty("front_error_ko_mps", std::to_string(e.ko_mps));
  EXPECT_GE(e.n_mps, 5);
  EXPECT_GE(e.n_exp, 7);
  EXPECT_LE(e.ko_mps, 0.06);
  EXPECT_LE(e.ko_experiment, 0.35);
}
