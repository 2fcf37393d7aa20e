// The 2D semi-implicit MPS solver (Koshizuka & Oka 1996). One step reads like the method:
// explicit viscosity + gravity, collision, number density, free surface, pressure Poisson
// equation, pressure gradient with the local minimum pressure, velocity/position correction.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "breakwave/bake/mps/kernel.hpp"
#include "breakwave/bake/mps/neighbour_grid.hpp"
#include "breakwave/bake/mps/particles.hpp"
#include "breakwave/bake/mps/solver_settings.hpp"
#include "breakwave/bake/mps/wall_motion.hpp"
#include "breakwave/status.hpp"

namespace breakwave::bake::mps {

class PressureSolver;

// The summaries' words on the step control: "max Courant 0.498 (time.courant 0.5; 12 steps
// redone at a smaller dt)", or "... (fixed dt)" where requested is 0 (time.dt set).
std::string courant_summary(double requested, double measured, std::int64_t retried_steps);

struct StepStats {
  double dt = 0.0;
  // max |u_i| dt / l0 over the fluid at the end of the step: the largest fluid displacement
  // of the step (x += dt u at the end velocity) in spacings.
  double courant = 0.0;
  int retries = 0;  // tries of this step redone at a smaller dt (Courant over time.courant)
  int poisson_iterations = 0;
  double poisson_error = 0.0;  // relative residual reached
  int collisions = 0;
  int surface_particles = 0;
  int escaped = 0;  // fluid particles that left the domain in this step (removed)
};

class Solver {
 public:
  static constexpr int kMaxRetries = 8;  // tries of one step redone before it fails
  // Validates the settings and the particles; fails on an empty fluid or bad settings.
  static Result<std::unique_ptr<Solver>> create(const SolverSettings& settings, Particles particles,
                                                std::vector<PistonMotion> motions = {});
  ~Solver();
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  // Advances one time step. CFL-limited (settings dt = 0), a step whose measured Courant
  // number (StepStats::courant) exceeds settings courant is redone from its start at a
  // smaller dt, so every step taken keeps it. On failure (NaN/Inf, Poisson not converged,
  // a wall particle out of the domain, more fluid out of it than max_escaped_fraction, the
  // Courant number not held after kMaxRetries) returns a status naming the step, the time
  // and the particle; the state is then unusable. A fluid particle out of the domain is
  // removed (see SolverSettings::domain_min_x).
  Status step();

  const Particles& particles() const { return particles_; }
  // Number density of particle i divided by n0 (after the last step).
  double density_ratio(std::size_t i) const { return particles_.n[i] / lattice_.n0_density; }
  bool is_free_surface(std::size_t i) const { return surface_[i] != 0; }
  double time() const { return time_; }
  std::int64_t step_count() const { return step_count_; }
  const StepStats& last_step() const { return last_; }
  double max_courant() const { return max_courant_; }            // over the steps taken
  std::int64_t retried_steps() const { return retried_steps_; }  // steps redone at a smaller dt
  // The Courant number step() holds: settings courant, 0 with a fixed dt (settings dt > 0).
  double courant_limit() const { return settings_.dt > 0.0 ? 0.0 : settings_.courant; }
  const SolverSettings& settings() const { return settings_; }
  const LatticeConstants& lattice() const { return lattice_; }
  std::size_t fluid_count() const { return fluid_count_; }  // fluid particles still simulated
  std::size_t escaped_count() const { return escaped_; }    // fluid removed so far

 private:
  Solver(const SolverSettings& settings, Particles particles, std::vector<PistonMotion> motions);

  double choose_dt() const;
  // The phases of one step at dt, the Courant number measured at its end (last_).
  Status advance(double dt);
  void keep_start_of_step();
  void restore_start_of_step();
  // The phases up to the Poisson solve share out their loops (omp for) over the team of
  // the parallel region they are called in, and every thread of it must call them; called
  // outside a region, one thread does it all. The counts are added to the given totals.
  void start_of_step_pairs();
  void explicit_forces(double dt, double t_next);
  double list_radius() const;
  bool list_is_stale(double range) const;
  void build_list();
  void collide(double dt, int& collisions);
  void number_density();
  void pressure_source(double dt, int& surface_particles);
  std::uint8_t surface_flag(std::size_t i) const;
  void mark_free_surface();
  void corrective_matrix(std::size_t i);
  Status solve_pressure();
  void correct_velocity(double dt);
  Status check_state();
  bool outside_domain(std::size_t i) const;
  void reorder();
  std::string where(std::size_t i) const;
  // An allocation inside the step's parallel region failed (caught there; step() reports it).
  bool out_of_memory() const { return out_of_memory_ || grid_.out_of_memory(); }

  SolverSettings settings_;
  Particles particles_;
  std::vector<PistonMotion> motions_;
  LatticeConstants lattice_;
  NeighbourGrid grid_;
  NeighbourList neighbours_;
  bool out_of_memory_ = false;  // set by one thread, in a single construct
  std::unique_ptr<PressureSolver> pressure_;
  std::vector<double> ax_, ay_, dvx_, dvy_;  // scratch, sized once
  // Per neighbour-list entry at the post-collision positions: w(re_laplacian).
  std::vector<double> pair_wl_;
  std::vector<double> n_start_;     // number density at the start of the step (mixed source)
  std::vector<std::int32_t> near_;  // neighbours inside re_density (free-surface check)
  // The pairs inside re_density (w > 0), compacted at the start of each particle's range
  // of the list: entries offset[i] .. offset[i] + near_[i]. The divergence and gradient
  // models only sum over these (about 13 of some 30 listed pairs), in list order, with their
  // (r_j - r_i) w(re_density) / r^2.
  std::vector<std::int32_t> inner_j_;
  std::vector<double> inner_gx_, inner_gy_;
  std::vector<double> list_x_, list_y_;  // positions the neighbour list was built at
  // What a step changes and a redone try reads: x, y, u of every particle, p (the warm start
  // of the Poisson solve). The rest is recomputed from these (the neighbour list checks
  // itself against list_x_, list_y_).
  std::vector<double> start_x_, start_y_, start_vx_, start_vy_, start_p_;
  // C_i^-1 (symmetric: xx, xy, yy) of the corrected gradient and divergence; d I elsewhere.
  std::vector<double> cinv_xx_, cinv_xy_, cinv_yy_;
  std::vector<double> cdet_;          // det C_i where C_i^-1 is used, else 0
  std::vector<std::uint8_t> listed_;  // which particles get a row: see build_list()
  std::vector<std::uint8_t> surface_;
  std::vector<std::uint8_t> by_density_;  // free surface by n* or the neighbour count
  std::vector<std::int32_t> order_;
  std::size_t fluid_count_ = 0;
  std::size_t escaped_ = 0;
  double time_ = 0.0;
  std::int64_t step_count_ = 0;
  double max_courant_ = 0.0;
  std::int64_t retried_steps_ = 0;
  StepStats last_;
};

}  // namespace breakwave::bake::mps
