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

namespace {
const std::vector<std::pair<double, double>> kKoMps{{0.416, 1.091}, {0.958, 1.512}, {1.536, 2.100},
                                                    {2.043, 2.707}, {2.451, 3.251}, {2.943, 3.997}};
const std::vector<std::pair<double, double>> kKoExperiment{{0.381, 1.111}, {0.769, 1.252}, {1.153, 1.505},
                                                           {1.537, 1.892}, {1.935, 2.241}, {2.323, 2.615},
                                                           {2.719, 3.003}, {3.096, 3.624}};
const std::vector<std::pair<double, double>> kMartinMoyce{{0.832, 1.217}, {1.219, 1.474}, {1.997, 2.292},
                                                          {2.547, 2.995}, {3.345, 4.134}};
}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> overrides(argv + 1, argv + argc);
  Scene scene;
  auto solver = test::load_solver("dambreak.toml", overrides, &scene);
  if (!solver) return 1;
  const double a = 0.25, g = 9.81, wall = scene.tank.width;
  std::vector<double> T{0.0}, Z{1.0};
  double surface = 0.0;
  while (solver->time() < scene.end_time) {
    const breakwave::Status st = solver->step();
    if (!st.ok()) {
      std::printf("failed: %s\n", st.message().c_str());
      return 2;
    }
    surface += solver->last_step().surface_particles;
    const double front = test::surge_front(*solver);
    T.push_back(solver->time() * std::sqrt(2.0 * g / a));
    Z.push_back(front / a);
    if (front >= wall - 1e-9) break;  // reached the far wall
  }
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
  const double d_exp = test::mean_abs_difference(T, Z, kKoExperiment, &n_exp);
  const double d_mm = test::mean_abs_difference(T, Z, kMartinMoyce, &n_mm);
  std::printf("\nmean |dZ|: K&O MPS %.3f (%d points), K&O experiment %.3f (%d), Martin & Moyce %.3f (%d); "
              "wall reached at T = %.3f, %lld steps, max Courant %.3f, %.0f free-surface particles per step\n",
              d_mps, n_mps, d_exp, n_exp, d_mm, n_mm, T.back(), static_cast<long long>(solver->step_count()),
              solver->max_courant(), surface / double(solver->step_count()));
  return 0;
}
