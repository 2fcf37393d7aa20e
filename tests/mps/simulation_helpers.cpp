#include "simulation_helpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace breakwave::bake::test {

std::string scene_path(const std::string& name) { return std::string(BREAKWAVE_SOURCE_DIR) + "/data/scenes/" + name; }

std::unique_ptr<mps::Solver> load_solver(const std::string& name, const std::vector<std::string>& overrides, Scene* scene_out) {
  auto scene = load_scene(scene_path(name), overrides);
  EXPECT_TRUE(scene.ok()) << scene.status().message();
  if (!scene.ok()) return nullptr;
  if (scene_out != nullptr) *scene_out = scene.value();
  auto solver = make_solver(scene.value());
  EXPECT_TRUE(solver.ok()) << solver.status().message();
  return solver.ok() ? std::move(solver.value()) : nullptr;
}

double surge_front(const mps::Solver& solver) {
  const mps::Particles& p = solver.particles();
  const double l0 = solver.settings().l0;
  std::vector<std::size_t> low;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.type[i] == mps::ParticleType::fluid && p.y[i] < 4.0 * l0) low.push_back(i);  // candidates and their neighbours
  double front = -1e30;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.type[i] != mps::ParticleType::fluid || p.y[i] >= 2.0 * l0 || p.x[i] <= front) continue;
    int near = 0;
    for (std::size_t j : low)
      if (j != i && std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]) < 2.0 * l0 && ++near == 2) break;
    if (near >= 2) front = p.x[i];
  }
  return front + 0.5 * l0;
}

double surface_elevation(const mps::Solver& solver, double x) {
  const mps::Particles& p = solver.particles();
  const double l0 = solver.settings().l0;
  double top = -1e30;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.type[i] == mps::ParticleType::fluid && std::abs(p.x[i] - x) <= l0) top = std::max(top, p.y[i]);
  return top + 0.5 * l0;
}

double mean_abs_difference(const std::vector<double>& t, const std::vector<double>& z,
                           const std::vector<std::pair<double, double>>& reference, int* count) {
  double sum = 0.0;
  int n = 0;
  for (const auto& [tr, zr] : reference) {
    if (t.empty() || tr < t.front() || tr > t.back()) continue;
    std::size_t k = 1;
    while (k < t.size() && t[k] < tr) ++k;
    if (k >= t.size()) k = t.size() - 1;
    const double f = t[k] > t[k - 1] ? (tr - t[k - 1]) / (t[k] - t[k - 1]) : 0.0;
    sum += std::abs(z[k - 1] + f * (z[k] - z[k - 1]) - zr);
    ++n;
  }
  if (count != nullptr) *count = n;
  return n > 0 ? sum / n : 1e30;
}

std::map<std::string, std::vector<std::pair<double, double>>> dambreak_reference() {
  std::ifstream in(std::string(BREAKWAVE_SOURCE_DIR) + "/tests/data/dambreak_front.csv");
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

SurgeFront run_surge_front(mps::Solver& solver, const Scene& scene) {
  SurgeFront run;
  const double a = 0.25, g = 9.81, wall = scene.tank.width;
  while (solver.time() < scene.end_time) {
    run.status = solver.step();
    if (!run.status.ok()) break;
    run.poisson_iterations += solver.last_step().poisson_iterations;
    run.surface_particles += solver.last_step().surface_particles;
    const double front = surge_front(solver);
    run.T.push_back(solver.time() * std::sqrt(2.0 * g / a));
    run.Z.push_back(front / a);
    if (front >= wall - 1e-9) break;  // reached the far wall
  }
  return run;
}

}  // namespace breakwave::bake::test
