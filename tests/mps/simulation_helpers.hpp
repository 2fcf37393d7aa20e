// Shared pieces of the validation tests: run a scene file and measure free-surface
// quantities from the particle arrays.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "breakwave/bake/scene.hpp"

namespace breakwave::bake::test {

std::string scene_path(const std::string& name);

// Loads data/scenes/NAME with overrides and builds its solver; fails the test on error.
std::unique_ptr<mps::Solver> load_solver(const std::string& name, const std::vector<std::string>& overrides = {},
                                         Scene* scene_out = nullptr);

// Leading edge of the water on the floor: the largest x + l0/2 of a fluid particle below
// y = 2 l0 that has at least two fluid neighbours within 2 l0 (a lone droplet thrown ahead
// is not the front).
double surge_front(const mps::Solver& solver);

// Free-surface elevation at x: the highest fluid particle within |x_i - x| <= l0, plus l0/2.
double surface_elevation(const mps::Solver& solver, double x);

// Mean of |model(t) - z| over the reference points inside the model's time range, with
// the model linearly interpolated; `count` receives the number of points used.
double mean_abs_difference(const std::vector<double>& t, const std::vector<double>& z,
                           const std::vector<std::pair<double, double>>& reference, int* count = nullptr);

// The reference curves of tests/data/dambreak_front.csv by set name (ko_mps,
// ko_experiment, martin_moyce), as (T, Z) points; empty if the file cannot be read.
std::map<std::string, std::vector<std::pair<double, double>>> dambreak_reference();

// The dam break's surge front, Z = x/a against T = t sqrt(2g/a) with a = 0.25 m, from T = 0
// until the front reaches the far wall or the scene ends; `status` holds a solver failure.
struct SurgeFront {
  std::vector<double> T{0.0}, Z{1.0};
  double poisson_iterations = 0.0, surface_particles = 0.0;  // summed over the steps
  breakwave::Status status;
};
SurgeFront run_surge_front(mps::Solver& solver, const Scene& scene);

}  // namespace breakwave::bake::test
