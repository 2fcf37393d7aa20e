// Dam-break surge front under scene overrides, for screening what moves the front
// (issue 3): `dambreak_front_probe solver.gradient=pmin time.dt_max=0.00099 ...`.
// Prints Z = x/a at the K&O MPS times and mean |dZ| against the three reference sets of
// tests/data/dambreak_front.csv, as the validation test computes them. One run's figure
// moves by about +-0.01 with a 1 % change of dt_max (the surge is chaotic at the particle
// scale), so compare settings by the mean over a few such perturbed runs, not one run.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "simulation_helpers.hpp"

using namespace breakwave::bake;


int main(int argc, char** argv) {
  const std::vector<std::string> overrides(argv + 1, argv + argc);
  Scene scene;
  auto solver = test::load_solver("dambreak.toml", overrides, &scene);
  if (!solver) return 1;
  const auto reference = test::dambreak_reference();
  if (reference.size() != 3u) {
    std::printf("failed: tests/data/dambreak_front.csv not read\n");
    return 1;
  }
  const auto& kKoMps = reference.at("ko_mps");
  const test::SurgeFront run = test::run_surge_front(*solver, scene);
  if (!run.status.ok()) {
    std::printf("failed: %s\n", run.status.message().c_str());
    return 2;
  }
  const std::vector<double>& T = run.T;
  const std::vector<double>& Z = run.Z;
  // Z at each K&O MPS time, by the same linear interpolation as mean_abs_difference().
  std::printf("Z at the K&O MPS times:");
  for (const auto& [tr, zr] : kKoMps) {
    if (tr > T.back()) {
      std::printf(" --");
      continue;
    }
    std::size_t k = 1;
    while (k < T.size() && T[k] < tr) ++k;
    const double f = (tr - T[k - 1]) / (T[k] - T[k - 1]);
    std::printf(" %.3f", Z[k - 1] + f * (Z[k] - Z[k - 1]));
  }
  int n_mps = 0, n_exp = 0, n_mm = 0;
  const double d_mps = test::mean_abs_difference(T, Z, kKoMps, &n_mps);
  const double d_exp = test::mean_abs_difference(T, Z, reference.at("ko_experiment"), &n_exp);
  const double d_mm = test::mean_abs_difference(T, Z, reference.at("martin_moyce"), &n_mm);
  std::printf("\nmean |dZ|: K&O MPS %.3f (%d points), K&O experiment %.3f (%d), Martin & Moyce %.3f (%d); "
              "wall reached at T = %.3f, %lld steps, max Courant %.3f, %.0f free-surface particles per step\n",
              d_mps, n_mps, d_exp, n_exp, d_mm, n_mm, T.back(), static_cast<long long>(solver->step_count()),
              solver->max_courant(), run.surface_particles / double(solver->step_count()));
  return 0;
}
