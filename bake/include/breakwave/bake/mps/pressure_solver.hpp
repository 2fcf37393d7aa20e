// The pressure Poisson equation of one MPS step: assembly into row storage reused between
// steps, and a preconditioned conjugate-gradient solve warm-started from the previous pressure.
#pragma once

#include <cstdint>
#include <vector>

#include "breakwave/bake/mps/neighbour_grid.hpp"
#include "breakwave/bake/mps/particles.hpp"
#include "breakwave/bake/mps/solver_settings.hpp"

namespace breakwave::bake::mps {

struct PoissonResult {
  bool converged = false;
  int iterations = 0;
  double error = 0.0;
};

class PressureSolver {
 public:
  PressureSolver();
  ~PressureSolver();
  PressureSolver(const PressureSolver&) = delete;
  PressureSolver& operator=(const PressureSolver&) = delete;

  // Solves for p of every fluid and wall particle that is not free surface (surface_ != 0);
  // the others get p = 0. `source` holds the right-hand side per particle (already
  // including the sign: A p = source with A = -laplacian, symmetric positive definite).
  // `pair_weight` holds w(re_laplacian) per neighbour-list entry.
  PoissonResult solve(const Particles& particles, const NeighbourList& neighbours,
                      const std::vector<double>& pair_weight, const std::vector<std::uint8_t>& surface,
                      const std::vector<double>& source, double laplacian_coefficient,
                      const SolverSettings& settings, std::vector<double>& p);

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace breakwave::bake::mps
