// Physical and numerical settings of the MPS solver, with documented defaults.
#pragma once

#include <cstdint>

namespace breakwave::bake::mps {

enum class SourceTerm : std::uint8_t {
  standard,  // (gamma rho / dt^2) (n* - n0) / n0, Koshizuka & Oka 1996 with relaxation
  mixed,  // (rho / dt) div u* + gamma (rho / (dt dt_max)) (n^k - n0) / n0, Tanaka & Masunaga 2010
};

// Pressure gradient model. Both subtract the local minimum pressure (Koshizuka et al. 1998),
// which keeps the pair forces repulsive.
enum class GradientModel : std::uint8_t {
  pmin,       // (d/n0) sum (p_j - pmin) r w / r^2: exact only inside a full lattice
  corrected,  // C_i^-1 (1/n0) sum (p_j - pmin) r w / r^2, C_i = (1/n0) sum w r r^T / r^2
              // (Khayyer & Gotoh 2011): exact for linear p also on truncated stencils
};

// Velocity divergence in the mixed source term.
enum class DivergenceModel : std::uint8_t {
  plain,      // (d/n0) sum (u_j - u_i).(r_j - r_i) w / r^2
  corrected,  // on fluid rows the corrected gradient's form, dummies masked: C_i^-1 where
              // det C_i is at least 0.4 of a full lattice's, d I elsewhere (with the pmin
              // gradient: plain everywhere). It matches the corrected gradient, so the projection
              // does not overshoot on truncated stencils. Dam-break front 0.019 from the K&O MPS
              // curve (plain, with the wave scenes' collision_distance 0.65: 0.046), hydrostatic
              // RMS 1.11 % (1.05 %; worst step 7.8 %, 3.7 %); but the beach overturns over the
              // flat bed (2 frames) with 27 splash candidates a frame, and at the gradient's 0.2
              // trust level a particle leaves it: not the default (issue 3).
};

enum class Preconditioner : std::uint8_t {
  incomplete_cholesky,
  jacobi,
  modified_incomplete_cholesky
};

struct SolverSettings {
  double l0 = 0.01;             // initial particle spacing [m]
  double rho = 1000.0;          // density [kg/m^3]
  double nu = 1.0e-6;           // kinematic viscosity [m^2/s]
  double gx = 0.0, gy = -9.81;  // gravity [m/s^2]

  double dt = 0.0;         // fixed time step [s]; 0 = CFL-limited up to dt_max
  double dt_max = 1.0e-3;  // [s] largest step when CFL-limited
  // When CFL-limited, every step keeps C = max fluid |u| dt / l0 (u at the step's end) <= courant:
  // Solver::step() redoes a step that ends over it at a smaller dt.
  double courant = 0.2;

  double re_density = 2.1;     // influence radius for number density and gradient [l0]
  double re_laplacian = 3.1;   // influence radius for the Laplacian [l0]
  double surface_beta = 0.97;  // free surface where n* < beta n0
  double surface_neighbours =
      0.0;  // also free surface where the neighbour count < this x lattice count
  // Also free surface where at least this fraction of the neighbours inside re_density
  // (dummies aside) are free surface: a jet, sheet or droplet one or two particles thick
  // (0 = off). Without it such a particle, once a close approach lifts its n* over beta n0,
  // gets a one-step pressure spike from the PPE (20-70 kPa at the beach's plunge point) that
  // throws its free neighbours out at up to 6 m/s. 0.75: the beach without a lid bakes
  // through (largest kick 2.9 m/s); 0.6 takes so much of the surface layer off the pressure
  // equation that it sinks and compresses, and the kicks grow. Not caught: the two or three
  // particles at the core of a droplet (3 of 5 neighbours free), which still push each other
  // apart through pmin (the wharf without a lid: kicks up to 4.6 m/s, it bakes through).
  double surface_sheet = 0.75;
  SourceTerm source = SourceTerm::mixed;
  GradientModel gradient = GradientModel::corrected;
  DivergenceModel divergence = DivergenceModel::plain;
  // gamma of the number-density part (mixed: over dt_max; standard: 0.2 typical). Mixed 0.05:
  // in the 5 s hydrostatic tank 0.01 lets density errors pile up into pressure bursts (RMS
  // 4.5 % of rho g H over [2, 5] s, 449 of 3001 steps above 3 %); 0.05 gives 1.07 % (1 step).
  double relaxation = 0.05;
  double tolerance = 1.0e-6;  // relative residual of the Poisson solve
  int max_iterations = 2000;
  Preconditioner preconditioner = Preconditioner::modified_incomplete_cholesky;
  double collision_distance = 0.5;  // [l0] pairs closer than this are pushed apart
  double restitution = 0.2;         // coefficient of restitution of the collision model
  int reorder_interval = 100;       // steps between memory reorderings by cell

  // A fluid particle outside this box has left the tank (spray thrown over a wall or the
  // paddle: it cannot come back) and is removed from the simulation; a wall particle outside
  // it is a failure. So is the loss of more than max_escaped_fraction of the fluid, which
  // only a simulation that blows up throws out. Why removal and not a failure: a bake must
  // not depend on one droplet. Of four beach bakes with dt_max or the tolerance changed by
  // 1-50 %, two (IC(0) and MIC alike) threw one particle over a wall and stopped.
  double domain_min_x = -1e9, domain_min_y = -1e9, domain_max_x = 1e9, domain_max_y = 1e9;
  double max_escaped_fraction = 0.01;
};

}  // namespace breakwave::bake::mps
