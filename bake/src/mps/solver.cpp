// Solver construction, validation, time-step choice, failure checks and reordering.
#include "breakwave/bake/mps/solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <new>
#include <string>

#include "breakwave/bake/mps/pressure_solver.hpp"

namespace breakwave::bake::mps {
namespace {

bool outside(const SolverSettings& s, double x, double y) {
  return x < s.domain_min_x || x > s.domain_max_x || y < s.domain_min_y || y > s.domain_max_y;
}

Status bad(const std::string& what) {
  return {StatusCode::invalid_argument, "MPS solver: " + what};
}

Status validate(const SolverSettings& s, const Particles& p, std::size_t motions) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(s.l0)) return bad("l0 must be > 0");
  if (!positive(s.rho)) return bad("rho must be > 0");
  if (!(s.nu >= 0.0 && std::isfinite(s.nu))) return bad("nu must be >= 0");
  if (!std::isfinite(s.gx) || !std::isfinite(s.gy)) return bad("gravity must be finite");
  if (!(s.dt >= 0.0 && std::isfinite(s.dt))) return bad("dt must be >= 0");
  if (s.dt == 0.0 && !(positive(s.courant) && positive(s.dt_max)))
    return bad("CFL stepping needs courant > 0 and dt_max > 0");
  if (!(s.re_density > 1.0 && s.re_density <= 5.0)) return bad("re_density must be in (1, 5] l0");
  if (!(s.re_laplacian > 1.0 && s.re_laplacian <= 5.0))
    return bad("re_laplacian must be in (1, 5] l0");
  if (!(s.surface_beta > 0.0 && s.surface_beta < 1.0)) return bad("surface_beta must be in (0, 1)");
  if (!(s.surface_neighbours >= 0.0 && s.surface_neighbours < 1.0))
    return bad("surface_neighbours must be in [0, 1)");
  if (!(s.surface_sheet >= 0.0 && s.surface_sheet <= 1.0))
    return bad("surface_sheet must be in [0, 1]");
  if (!(s.relaxation >= 0.0 && s.relaxation <= 1.0)) return bad("relaxation must be in [0, 1]");
  if (!(s.tolerance > 0.0 && s.tolerance < 1.0)) return bad("tolerance must be in (0, 1)");
  if (s.max_iterations < 1) return bad("max_iterations must be >= 1");
  if (!(s.collision_distance >= 0.0 && s.collision_distance < 1.0))
    return bad("collision_distance must be in [0, 1) l0");
  if (!(s.restitution >= 0.0 && s.restitution <= 1.0)) return bad("restitution must be in [0, 1]");
  if (s.reorder_interval < 0) return bad("reorder_interval must be >= 0");
  if (!(s.max_escaped_fraction >= 0.0 && s.max_escaped_fraction <= 1.0))
    return bad("max_escaped_fraction must be in [0, 1]");
  const std::size_t n = p.size();
  if (p.type.size() != n || p.motion.size() != n || p.x.size() != n || p.y.size() != n ||
      p.x0.size() != n || p.y0.size() != n || p.vx.size() != n || p.vy.size() != n ||
      p.p.size() != n || p.n.size() != n)
    return bad("particle arrays differ in length");
  if (p.count(ParticleType::fluid) == 0) return bad("the scene has no fluid particles");
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(p.x[i]) || !std::isfinite(p.y[i]))
      return bad("particle " + std::to_string(p.id[i]) + " has a non-finite position");
    if (outside(s, p.x[i], p.y[i]))
      return bad("particle " + std::to_string(p.id[i]) + " starts outside the domain");
    if (p.motion[i] != kStaticWall && (p.motion[i] < 0 || std::size_t(p.motion[i]) >= motions))
      return bad("particle " + std::to_string(p.id[i]) + " refers to a missing wall motion");
  }
  return Status::Ok();
}

}  // namespace

Result<std::unique_ptr<Solver>> Solver::create(const SolverSettings& settings, Particles particles,
                                               std::vector<PistonMotion> motions) {
  if (Status s = validate(settings, particles, motions.size()); !s.ok()) return s;
  return std::unique_ptr<Solver>(new Solver(settings, std::move(particles), std::move(motions)));
}

Solver::Solver(const SolverSettings& settings, Particles particles,
               std::vector<PistonMotion> motions)
    : settings_(settings),
      particles_(std::move(particles)),
      motions_(std::move(motions)),
      lattice_(lattice_constants(settings.l0, settings.re_density, settings.re_laplacian)),
      pressure_(std::make_unique<PressureSolver>()) {
  const std::size_t n = particles_.size();
  ax_.assign(n, 0.0);
  ay_.assign(n, 0.0);
  dvx_.assign(n, 0.0);
  dvy_.assign(n, 0.0);
  n_start_.assign(n, 0.0);
  near_.assign(n, 0);
  cinv_xx_.resize(n);  // written by corrective_matrix() before any use
  cinv_xy_.resize(n);
  cinv_yy_.resize(n);
  cdet_.resize(n);
  surface_.assign(n, 0);
  by_density_.assign(n, 0);
  fluid_count_ = particles_.count(ParticleType::fluid);
  reorder();
  number_density();
  if (out_of_memory()) throw std::bad_alloc();  // outside any parallel region here
  mark_free_surface();
}

Solver::~Solver() = default;

// The step for kStepMargin of time.courant from the velocity at its start, gravity added
// for one step (so a fluid at rest does not get a step too large once it moves), and at
// most kMaxGrowth times the last step. The velocity the step ends with can still exceed the
// prediction (the pressure gradient, the collisions): step() measures it and redoes such a
// step. The margin and the growth limit keep those redone steps rare. Beach to t = 6 s at
// time.courant 0.5 and 1.0 with dt_max 10 ms: aiming at the limit itself with no growth
// limit redid 41 % and 68 % of the steps, (0.8, 1.2) 7 % and 6 %; dam break at 0.1 - 1.0
// (dt_max 1 ms): 3 - 205 of 620 - 2850 steps redone, with (0.8, 1.2) 0 - 2.
double Solver::choose_dt() const {
  if (settings_.dt > 0.0) return settings_.dt;
  constexpr double kStepMargin = 0.8, kMaxGrowth = 1.2;
  double vmax2 = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i)
    vmax2 =
        std::max(vmax2, particles_.vx[i] * particles_.vx[i] + particles_.vy[i] * particles_.vy[i]);
  const double vmax = std::sqrt(vmax2);
  const double g = std::hypot(settings_.gx, settings_.gy);
  double dt = settings_.dt_max;
  if (vmax + g * dt > 0.0)
    dt = std::min(dt, kStepMargin * settings_.courant * settings_.l0 / (vmax + g * dt));
  if (step_count_ > 0) dt = std::min(dt, kMaxGrowth * last_.dt);
  return dt;
}

void Solver::keep_start_of_step() {
  start_x_ = particles_.x;  // no allocation once the vectors have their size
  start_y_ = particles_.y;
  start_vx_ = particles_.vx;
  start_vy_ = particles_.vy;
  start_p_ = particles_.p;
}

void Solver::restore_start_of_step() {
  particles_.x = start_x_;
  particles_.y = start_y_;
  particles_.vx = start_vx_;
  particles_.vy = start_vy_;
  particles_.p = start_p_;
}

std::string courant_summary(double requested, double measured, std::int64_t retried_steps) {
  char buf[160];
  if (requested > 0.0)
    std::snprintf(buf, sizeof buf,
                  "max Courant %.3f (time.courant %g; %lld steps redone at a smaller dt)", measured,
                  requested, static_cast<long long>(retried_steps));
  else
    std::snprintf(buf, sizeof buf, "max Courant %.3f (fixed dt)", measured);
  return buf;
}

std::string Solver::where(std::size_t i) const {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "step %lld, t = %.6f s, particle %d (%s) at (%.6g, %.6g) v = (%.6g, %.6g)",
                static_cast<long long>(step_count_ + 1), time_, particles_.id[i],
                particles_.type[i] == ParticleType::fluid  ? "fluid"
                : particles_.type[i] == ParticleType::wall ? "wall"
                                                           : "dummy",
                particles_.x[i], particles_.y[i], particles_.vx[i], particles_.vy[i]);
  return buf;
}

bool Solver::outside_domain(std::size_t i) const {
  return outside(settings_, particles_.x[i], particles_.y[i]);
}

// Fails on a non-finite value, a wall particle out of the domain or too much fluid lost;
// removes the fluid particles out of the domain (see SolverSettings::domain_min_x).
Status Solver::check_state() {
  const Particles& p = particles_;
  const double initial_fluid = static_cast<double>(fluid_count_ + escaped_);
  std::size_t escaped = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!std::isfinite(p.x[i]) || !std::isfinite(p.y[i]) || !std::isfinite(p.vx[i]) ||
        !std::isfinite(p.vy[i]) || !std::isfinite(p.p[i]))
      return {StatusCode::internal, "MPS solver: non-finite value at " + where(i)};
    if (!outside_domain(i)) continue;
    if (p.type[i] != ParticleType::fluid)
      return {StatusCode::internal,
              "MPS solver: a wall or dummy particle left the domain at " + where(i)};
    ++escaped;
    if (static_cast<double>(escaped_ + escaped) > settings_.max_escaped_fraction * initial_fluid) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "MPS solver: %zu fluid particle(s) left the domain, more than "
                    "solver.max_escaped_fraction = %g of the fluid; the last one at ",
                    escaped_ + escaped, settings_.max_escaped_fraction);
      return {StatusCode::internal, buf + where(i)};
    }
  }
  if (escaped == 0) return Status::Ok();
  last_.escaped = static_cast<int>(escaped);
  escaped_ += escaped;
  fluid_count_ -= escaped;
  reorder();  // drops them
  return Status::Ok();
}

// Memory in the grid's cell order, less the fluid particles out of the domain (removed).
void Solver::reorder() {
  grid_.cell_order(particles_.x, particles_.y, list_radius(), order_);
  order_.erase(std::remove_if(order_.begin(), order_.end(),
                              [&](std::int32_t i) {
                                const auto k = static_cast<std::size_t>(i);
                                return particles_.type[k] == ParticleType::fluid &&
                                       outside_domain(k);
                              }),
               order_.end());
  auto permute = [&](auto& v) {
    auto copy = v;
    v.resize(order_.size());
    for (std::size_t k = 0; k < order_.size(); ++k)
      v[k] = copy[static_cast<std::size_t>(order_[k])];
  };
  Particles& p = particles_;
  permute(p.id);
  permute(p.type);
  permute(p.motion);
  permute(p.x);
  permute(p.y);
  permute(p.x0);
  permute(p.y0);
  permute(p.vx);
  permute(p.vy);
  permute(p.p);
  permute(p.n);
  permute(surface_);
  // Rows only for particles a phase reads one of: a dummy has no equation of its own (in the
  // beach, 767 of 2819 rows). Types change only here.
  listed_.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) listed_[i] = p.type[i] != ParticleType::dummy ? 1 : 0;
  build_list();
}

// The neighbour list holds every pair closer than the larger influence radius.
double Solver::list_radius() const {
  return std::max(settings_.re_density, settings_.re_laplacian) * settings_.l0;
}

// The list at the present positions, which are kept so that list_is_stale() can bound how
// far the particles have moved since. Dummy particles get no row (listed_, set in
// reorder()); they are still the neighbours of others. Inside a parallel region every
// thread calls it (see NeighbourGrid::build()). The positions are kept after the build's
// last barrier, which every thread passes only once it has done its list_is_stale(); the
// step moves no particle before the next barrier, which the copying thread reaches last.
void Solver::build_list() {
  grid_.build(particles_.x, particles_.y, list_radius(), listed_, neighbours_);
#pragma omp single nowait
  {
    list_x_ = particles_.x;  // never longer than the first: no allocation after it
    list_y_ = particles_.y;
  }
}

// Whether the list may miss a pair closer than range now. Such a pair was inside the list's
// radius when it was built unless the two have moved apart from their build positions by
// the margin radius - range together: 2 max|x - x_built| >= margin.
bool Solver::list_is_stale(double range) const {
  const double margin = list_radius() - range;
  double d2 = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const double dx = particles_.x[i] - list_x_[i], dy = particles_.y[i] - list_y_[i];
    d2 = std::max(d2, dx * dx + dy * dy);
  }
  return 4.0 * d2 >= margin * margin;
}

}  // namespace breakwave::bake::mps
