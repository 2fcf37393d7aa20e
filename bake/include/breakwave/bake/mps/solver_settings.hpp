// Physical and numerical settings of the MPS solver, with documented defaults.
#pragma once

#include <cstdint>

namespace breakwave::bake::mps {

enum class SourceTerm : std::uint8_t {
  standard,  // (gamma rho / dt^2) (n* - n0) / n0, Koshizuka & Oka 1996 with relaxation
  mixed,     // (rho / dt) div u* + gamma (rho / dt^2) (n* - n0) / n0, Tanaka & Masunaga 2010
};

enum class Preconditioner : std::uint8_t { incomplete_cholesky, jacobi };

struct SolverSettings {
  double l0 = 0.01;            // initial particle spacing [m]
  double rho = 1000.0;         // density [kg/m^3]
  double nu = 1.0e-6;          // kinematic viscosity [m^2/s]
  double gx = 0.0, gy = -9.81; // gravity [m/s^2]

  double dt = 0.0;             // fixed time step [s]; 0 = CFL-limited up to dt_max
  double dt_max = 1.0e-3;      // [s] largest step when CFL-limited
  double courant = 0.2;        // target Courant number u_max dt / l0 when CFL-limited

  double re_density = 2.1;     // influence radius for number density and gradient [l0]
  double re_laplacian = 3.1;   // influence radius for the Laplacian [l0]
  double surface_beta = 0.97;  // free surface where n* < beta n0
  double surface_neighbours = 0.0;  // also free surface where the neighbour count < this x lattice count
  SourceTerm source = SourceTerm::mixed;
  double relaxation = 0.01;    // gamma of the number-density part (mixed: over dt_max; standard: 0.2 typical)
  double tolerance = 1.0e-6;   // relative residual of the Poisson solve
  int max_iterations = 2000;
  Preconditioner preconditioner = Preconditioner::incomplete_cholesky;
  double collision_distance = 0.5;  // [l0] pairs closer than this are pushed apart
  double restitution = 0.2;         // coefficient of restitution of the collision model
  int reorder_interval = 100;       // steps between memory reorderings by cell

  // Particles outside this box are a failure (stop with an error).
  double domain_min_x = -1e9, domain_min_y = -1e9, domain_max_x = 1e9, domain_max_y = 1e9;
};

}  // namespace breakwave::bake::mps
