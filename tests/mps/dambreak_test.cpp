// Validation 1: dam break in the Koshizuka & Oka 1996 geometry (a = 0.25 m, l0 = 0.01 m).
// Surge front Z = x/a against T = t sqrt(2g/a) until the front reaches the far wall,
// compared with the K&O MPS curve, the K&O experiment and Martin & Moyce 1952.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "simulation_helpers.hpp"

using namespace breakwave::bake;

namespace {

std::map<std::string, std::vector<std::pair<double, double>>> read_reference() {
  // tests/data holds the reference (BREAKWAVE_TEST_DATA_DIR points at the area folder).
  std::ifstream in(std::string(BREAKWAVE_SOURCE_DIR) + "/tests/data/dambreak_front.csv");
  EXPECT_TRUE(in.good());
  std::map<std::string, std::vector<std::pair<double, double>>> sets;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("set,", 0) == 0) continue;
    std::istringstream row(line);
    std::string name, t, z;
    std::getline(row, name, ',');
    std::getline(row, t, ',');
    std::getline(row, z, ',');
    sets[name].emplace_back(std::stod(t), std::stod(z));
  }
  return sets;
}

struct FrontErrors {
  double ko_mps = 1e30, ko_experiment = 1e30, martin_moyce = 1e30;
  int n_mps = 0, n_exp = 0, n_mm = 0;
};

// Runs the dam break until the front reaches the far wall; mean |dZ| against each set.
FrontErrors run_dam_break(const std::vector<std::string>& overrides) {
  FrontErrors e;
  const auto reference = read_reference();
  EXPECT_EQ(reference.size(), 3u);
  if (reference.size() != 3u) return e;
  Scene scene;
  auto solver = test::load_solver("dambreak.toml", overrides, &scene);
  EXPECT_TRUE(solver);
  if (!solver) return e;
  const double a = 0.25, g = 9.81, wall = scene.tank.width;
  std::vector<double> T{0.0}, Z{a / a};
  double iterations = 0.0;
  while (solver->time() < scene.end_time) {
    const breakwave::Status st = solver->step();
    EXPECT_TRUE(st.ok()) << st.message();
    if (!st.ok()) return e;
    iterations += solver->last_step().poisson_iterations;
    const double front = test::surge_front(*solver);
    T.push_back(solver->time() * std::sqrt(2.0 * g / a));
    Z.push_back(front / a);
    if (front >= wall - 1e-9) break;  // reached the far wall
  }
  e.ko_mps = test::mean_abs_difference(T, Z, reference.at("ko_mps"), &e.n_mps);
  e.ko_experiment = test::mean_abs_difference(T, Z, reference.at("ko_experiment"), &e.n_exp);
  e.martin_moyce = test::mean_abs_difference(T, Z, reference.at("martin_moyce"), &e.n_mm);
  std::printf("dam break: %lld steps to T = %.3f, %zu particles, %.1f Poisson iterations/step, max Courant %.3f\n",
              static_cast<long long>(solver->step_count()), T.back(), solver->particles().size(),
              iterations / double(solver->step_count()), solver->max_courant());
  std::printf("mean |dZ|: K&O MPS %.3f (%d points), K&O experiment %.3f (%d), Martin & Moyce %.3f (%d)\n", e.ko_mps,
              e.n_mps, e.ko_experiment, e.n_exp, e.martin_moyce, e.n_mm);
  return e;
}

}  // namespace

// The scene as shipped, with the corrected divergence: the front within the 0.03 of the
// reference open-source MPS code (issue 3). The figure moves with a 1-2 % change of dt_max:
// 0.015-0.028 over five such runs (scripts/dambreak-front-screen.sh).
TEST(MpsValidation, DamBreakSurgeFront) {
  const FrontErrors e = run_dam_break({});
  RecordProperty("front_error_ko_mps", std::to_string(e.ko_mps));
  RecordProperty("front_error_ko_experiment", std::to_string(e.ko_experiment));
  RecordProperty("front_error_martin_moyce", std::to_string(e.martin_moyce));
  EXPECT_GE(e.n_mps, 5);
  EXPECT_GE(e.n_exp, 7);
  EXPECT_LE(e.ko_mps, 0.03);
  EXPECT_LE(e.ko_experiment, 0.35);
}

// The plain divergence, which the wave scenes keep (with the corrected one the beach's
// breakers curl over the flat bed): issue 3's bars. 0.050 here (0.034-0.058 over five
// perturbed runs), ahead of the K&O MPS curve.
TEST(MpsValidation, DamBreakSurgeFrontPlainDivergence) {
  const FrontErrors e = run_dam_break({"solver.divergence=plain"});
  RecordProperty("front_error_ko_mps", std::to_string(e.ko_mps));
  EXPECT_GE(e.n_mps, 5);
  EXPECT_GE(e.n_exp, 7);
  EXPECT_LE(e.ko_mps, 0.10);
  EXPECT_LE(e.ko_experiment, 0.35);
}
