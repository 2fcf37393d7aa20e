// One semi-implicit MPS step, phase by phase (Koshizuka & Oka 1996). Every loop writes
// only particle i's own values from the previous phase's state, so the result does not
// depend on the number of OpenMP threads.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <new>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "breakwave/bake/mps/pressure_solver.hpp"
#include "breakwave/bake/mps/solver.hpp"

namespace breakwave::bake::mps {
namespace {
constexpr double kDim = 2.0;  // d in the gradient/Laplacian models
using Index = std::int64_t;
inline std::size_t u(Index i) { return static_cast<std::size_t>(i); }
}  // namespace

Status Solver::step() {
  if (settings_.reorder_interval > 0 && step_count_ > 0 &&
      step_count_ % settings_.reorder_interval == 0)
    reorder();
  double dt = choose_dt();
  // choose_dt() bounds the step by the velocity at its start; the pressure gradient and
  // the collisions can then make it faster (a splash thrown at 60 m/s in one step of the
  // dam break at time.courant 1). So the Courant number is measured where the step ends,
  // and a try over time.courant is redone from its start at the dt that would have held it,
  // with a margin: the velocity change of the projection and of the collisions hardly
  // depends on dt, so the largest displacement scales with it.
  const bool cfl = courant_limit() > 0.0;
  if (cfl) keep_start_of_step();
  constexpr double kRetryMargin = 0.9;
  int retries = 0;
  for (;;) {
    if (Status s = advance(dt); !s.ok()) return s;
    // A non-finite Courant number goes on to check_state(), which names the particle.
    if (!cfl || !(last_.courant > settings_.courant)) break;
    if (retries == kMaxRetries) {
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "MPS solver: Courant number %.3g over time.courant = %g after %d smaller "
                    "tries of step %lld (t = %.6f s, dt down to %.3g s)",
                    last_.courant, settings_.courant, retries,
                    static_cast<long long>(step_count_ + 1), time_, dt);
      return {StatusCode::internal, buf};
    }
    restore_start_of_step();
    dt *= kRetryMargin * settings_.courant / last_.courant;
    ++retries;
  }
  last_.retries = retries;
  retried_steps_ += retries > 0 ? 1 : 0;
  max_courant_ = std::max(max_courant_, last_.courant);
  if (Status s = check_state(); !s.ok()) return s;
  time_ += dt;
  ++step_count_;
  return Status::Ok();
}

Status Solver::advance(double dt) {
  last_ = StepStats{};
  last_.dt = dt;
  int collisions = 0, surface_count = 0;
  // Everything up to the Poisson solve runs in one team of threads: each phase is a shared
  // loop whose end is the barrier before the next, not a fork and a join of its own.
  // The list from the last step's post-collision positions serves the start of this step
  // (n^k and viscosity) and the collision; then one list at the post-collision positions
  // serves number density, Poisson equation and gradient. Each use checks that the
  // particles have not moved far enough since the build to bring a new pair into its range
  // (every thread checks the same positions, so all of them take part in a rebuild).
#pragma omp parallel
  {
    if (list_is_stale(settings_.re_density * settings_.l0)) build_list();
    start_of_step_pairs();
    explicit_forces(dt, time_ + dt);
    if (list_is_stale(settings_.collision_distance * settings_.l0)) build_list();
    collide(dt, collisions);
    build_list();
    number_density();
    pressure_source(dt, surface_count);
  }
  if (out_of_memory())  // caught inside the region (number_density(), neighbour_grid.cpp)
    return Status(StatusCode::out_of_memory, "out of memory building the neighbour list of " +
                                                 std::to_string(particles_.size()) + " particles");
  last_.collisions = collisions;
  last_.surface_particles = surface_count;
  if (Status s = solve_pressure(); !s.ok()) return s;
  correct_velocity(dt);
  double vmax2 = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (particles_.type[i] == ParticleType::fluid)
      vmax2 = std::max(vmax2,
                       particles_.vx[i] * particles_.vx[i] + particles_.vy[i] * particles_.vy[i]);
  last_.courant = std::sqrt(vmax2) * dt / settings_.l0;
  return Status::Ok();
}

// One pass over the pairs at the start-of-step positions: the number density n^k for the
// density term of the mixed source (rows with a pressure equation), and the viscosity term
// (Laplacian model, eq. (3)) of the fluid, kept in ax_, ay_. One sqrt and one division per pair
// (with SSE2 two pairs at a time), and branch-free weights: about half of the listed pairs lie
// outside re_density, a branch there mispredicts.
void Solver::start_of_step_pairs() {
  const Particles& p = particles_;
  const Index n = static_cast<Index>(p.size());
  const double rn = settings_.re_density * settings_.l0, rl = settings_.re_laplacian * settings_.l0;
  const double c = settings_.nu * 2.0 * kDim / (lattice_.lambda * lattice_.n0_laplacian);
  const bool mixed = settings_.source == SourceTerm::mixed;
#pragma omp for schedule(static)
  for (Index ii = 0; ii < n; ++ii) {
    const std::size_t i = u(ii);
    const bool viscous = c > 0.0 && p.type[i] == ParticleType::fluid;
    n_start_[i] = ax_[i] = ay_[i] = 0.0;
    // Dummy particles have no pressure equation, so nothing reads their n^k.
    if (!viscous && !(mixed && p.type[i] != ParticleType::dummy)) continue;
    double sum = 0.0, lx = 0.0, ly = 0.0;
    const double xi = p.x[i], yi = p.y[i], vxi = p.vx[i], vyi = p.vy[i];
    auto k = u(neighbours_.offset[i]);
    const auto end = u(neighbours_.offset[i + 1]);
#if defined(__SSE2__)
    // Two pairs at a time; the sums still run in list order.
    for (; k + 2 <= end; k += 2) {
      const auto j0 = static_cast<std::size_t>(neighbours_.index[k]),
                 j1 = static_cast<std::size_t>(neighbours_.index[k + 1]);
      const __m128d inv_r = inverse_distance(_mm_set_pd(p.x[j1] - xi, p.x[j0] - xi),
                                             _mm_set_pd(p.y[j1] - yi, p.y[j0] - yi));
      alignas(16) double wn[2], wl[2];
      _mm_store_pd(wn, weight_inverse(inv_r, rn));
      _mm_store_pd(wl, weight_inverse(inv_r, rl));
      const std::size_t j[2] = {j0, j1};
      for (int l = 0; l < 2; ++l) {
        sum += wn[l];
        // Dummy particles carry no velocity of their own into the viscosity.
        const double w = p.type[j[l]] == ParticleType::dummy ? 0.0 : wl[l];
        lx += (p.vx[j[l]] - vxi) * w;
        ly += (p.vy[j[l]] - vyi) * w;
      }
    }
#endif
    for (; k < end; ++k) {
      const auto j = static_cast<std::size_t>(neighbours_.index[k]);
      const double inv_r = inverse_distance(p.x[j] - xi, p.y[j] - yi);
      sum += weight_inverse(inv_r, rn);
      const double w = p.type[j] == ParticleType::dummy ? 0.0 : weight_inverse(inv_r, rl);
      lx += (p.vx[j] - vxi) * w;
      ly += (p.vy[j] - vyi) * w;
    }
    // Only the fluid is viscous; the sums above are branch-free for every particle.
    if (!viscous) lx = ly = 0.0;
    n_start_[i] = sum;
    ax_[i] = c * lx;
    ay_[i] = c * ly;
  }
}

// Gravity and the viscosity from start_of_step_pairs() give the temporary velocity u*;
// the fluid then moves to x* = x + dt u*, and the moving walls to their place at t_next.
void Solver::explicit_forces(double dt, double t_next) {
  Particles& p = particles_;
  const Index n = static_cast<Index>(p.size());
#pragma omp for schedule(static)
  for (Index ii = 0; ii < n; ++ii) {
    const std::size_t i = u(ii);
    if (p.type[i] == ParticleType::fluid) {
      p.vx[i] += dt * (ax_[i] + settings_.gx);
      p.vy[i] += dt * (ay_[i] + settings_.gy);
      p.x[i] += dt * p.vx[i];
      p.y[i] += dt * p.vy[i];
    }
    if (p.motion[i] == kStaticWall) continue;
    const PistonMotion& m = motions_[static_cast<std::size_t>(p.motion[i])];
    p.x[i] = p.x0[i] + m.displacement(t_next);
    p.vx[i] = m.velocity(t_next);
    p.vy[i] = 0.0;
  }
}

// Collision model: fluid pairs closer than collision_distance l0 that approach each other
// exchange the approaching part of their relative velocity, (1 + e)/2 of it for two fluid
// particles of equal mass and (1 + e) of it against a wall (infinite mass).
void Solver::collide(double dt, int& collisions) {
  Particles& p = particles_;
  const Index n = static_cast<Index>(p.size());
  const double rc = settings_.collision_distance * settings_.l0;
  const double e = settings_.restitution;
  int hits = 0;
#pragma omp for schedule(static)
  for (Index ii = 0; ii < n; ++ii) {
    const std::size_t i = u(ii);
    dvx_[i] = dvy_[i] = 0.0;
    if (p.type[i] != ParticleType::fluid) continue;
    for (std::int32_t k = neighbours_.offset[i]; k < neighbours_.offset[i + 1]; ++k) {
      const auto j = static_cast<std::size_t>(neighbours_.index[u(k)]);
      const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
      const double r2 = dx * dx + dy * dy;
      if (r2 >= rc * rc || r2 == 0.0) continue;
      const double r = std::sqrt(r2);
      const double nx = dx / r, ny = dy / r;
      const double approach = (p.vx[i] - p.vx[j]) * nx + (p.vy[i] - p.vy[j]) * ny;
      if (approach <= 0.0) continue;
      const double share = p.type[j] == ParticleType::fluid ? 0.5 * (1.0 + e) : (1.0 + e);
      dvx_[i] -= share * approach * nx;
      dvy_[i] -= share * approach * ny;
      ++hits;
    }
  }
#pragma omp atomic
  collisions += hits;  // an integer sum: the same in any order
#pragma omp for schedule(static)
  for (Index ii = 0; ii < n; ++ii) {
    const std::size_t i = u(ii);
    if (dvx_[i] == 0.0 && dvy_[i] == 0.0) continue;
    p.vx[i] += dvx_[i];
    p.vy[i] += dvy_[i];
    p.x[i] += dt * dvx_[i];
    p.y[i] += dt * dvy_[i];
  }
}

// One pass over the pairs at the post-collision positions (the list's, so its dx, dy):
// w(re_laplacian) of every entry for the Poisson equation, the number density
// n_i = sum_j w(r_ij) over every particle type (eq. (2)), the count of neighbours inside
// re_density for the free-surface check, and the inner pairs (w(re_density) > 0) with their
// gradient vectors (r_j - r_i) w / r^2, compacted at the start of i's range. Every entry is
// written and only the inner ones are kept: no branch on w > 0. With SSE2 two entries at a
// time, the sum still in list order, so the values are the scalar loop's. Then the
// free-surface criteria of n and of the neighbour count, and C_i^-1 (corrective_matrix()).
void Solver::number_density() {
  Particles& p = particles_;
  const Index n = static_cast<Index>(p.size());
  const std::size_t pairs = neighbours_.index.size();
#pragma omp single
  {
    try {
      pair_wl_.resize(pairs);
      inner_j_.resize(pairs);
      inner_gx_.resize(pairs);
      inner_gy_.resize(pairs);
    } catch (const std::bad_alloc&) {
      // No exception may leave an OpenMP construct: drop the list, so the loops below read
      // no pair, and let step() (or the constructor) report it after the region.
      out_of_memory_ = true;
      neighbours_.clear_pairs();
    }
  }
  const double rn = settings_.re_density * settings_.l0, rl = settings_.re_laplacian * settings_.l0;
  const double* dx = neighbours_.dx.data();
  const double* dy = neighbours_.dy.data();
  const std::int32_t* index = neighbours_.index.data();
  double* wl_out = pair_wl_.data();
  std::int32_t* j_out = inner_j_.data();
  double* gx_out = inner_gx_.data();
  double* gy_out = inner_gy_.data();
  const double limit = settings_.surface_beta * lattice_.n0_density;
  const double min_count = settings_.surface_neighbours * lattice_.neighbours_density;
#pragma omp for schedule(static)
  for (Index ii = 0; ii < n; ++ii) {
    const std::size_t i = u(ii);
    const auto begin = u(neighbours_.offset[i]), end = u(neighbours_.offset[i + 1]);
    double sum = 0.0;
    std::size_t k = begin, m = begin;
#if defined(__SSE2__)
    for (; k + 2 <= end; k += 2) {
      const __m128d ex = _mm_loadu_pd(dx + k), ey = _mm_loadu_pd(dy + k);
      const __m128d inv_r = inverse_distance(ex, ey);
      const __m128d wn = weight_inverse(inv_r, rn);
      _mm_storeu_pd(wl_out + k, weight_inverse(inv_r, rl));
      const __m128d g = _mm_mul_pd(_mm_mul_pd(wn, inv_r), inv_r);  // w / r^2
      alignas(16) double w2[2], gx2[2], gy2[2];
      _mm_store_pd(w2, wn);
      _mm_store_pd(gx2, _mm_mul_pd(ex, g));
      _mm_store_pd(gy2, _mm_mul_pd(ey, g));
      for (int l = 0; l < 2; ++l) {
        sum += w2[l];
        j_out[m] = index[k + u(l)];
        gx_out[m] = gx2[l];
        gy_out[m] = gy2[l];
        m += w2[l] > 0.0 ? 1 : 0;
      }
    }
#endif
    for (; k < end; ++k) {
      const double inv_r = inverse_distance(dx[k], dy[k]);
      const double wn = weight_inverse(inv_r, rn);
      const double g = wn * inv_r * inv_r;  // w / r^2
      wl_out[k] = weight_inverse(inv_r, rl);
      sum += wn;
      j_out[m] = index[k];
      gx_out[m] = dx[k] * g;
      gy_out[m] = dy[k] * g;
      m += wn > 0.0 ? 1 : 0;
    }
    p.n[i] = sum;
    near_[i] = static_cast<std::int32_t>(m - begin);
    by_density_[i] =
        p.type[i] == ParticleType::dummy || sum < limit || double(near_[i]) < min_count ? 1 : 0;
    corrective_matrix(i);  // over the inner pairs just written, while they are in cache
  }
}

// Free surface: n* < beta n0, or fewer neighbours (inside re_density) than the given
// fraction of a full lattice's (by_density_, from number_density()); then the sheet rule.
// Dummy particles are never part of the equation.
// Sheet rule: a particle whose neighbours are mostly free surface sits in a jet, sheet or
// droplet one or two particles thick. Its n* reaches beta n0 only when a neighbour comes
// close, and the PPE, pinned to p = 0 a spacing away, then stops that approach in one step
// with a pressure spike whose gradient throws the free neighbours out at several m/s
// (issues 3 and 4). On the free surface its close approaches meet the collision model.
std::uint8_t Solver::surface_flag(std::size_t i) const {
  if (by_density_[i] != 0) return 1;
  if (settings_.surface_sheet <= 0.0) return 0;
  int near = 0, on_surface = 0;
  const auto begin = u(neighbours_.offset[i]), end = begin + u(near_[i]);
  for (std::size_t k = begin; k < end; ++k) {  // the pairs inside re_density
    const auto j = static_cast<std::size_t>(inner_j_[k]);
    if (particles_.type[j] == ParticleType::dummy) continue;
    ++near;
    on_surface += by_density_[j];
  }
  return on_surface >= settings_.surface_sheet * near ? 1 : 0;
}

// The free surface alone (the step marks it in its source loop).
void Solver::mark_free_surface() {
  const Index n = static_cast<Index>(particles_.size());
  int count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (Index ii = 0; ii < n; ++ii) {
    const std::size_t i = u(ii);
    surface_[i] = surface_flag(i);
    count += surface_[i] != 0 && particles_.type[i] == ParticleType::fluid ? 1 : 0;
  }
  last_.surface_particles = count;
}

// C_i^-1 of the corrected gradient (Khayyer & Gotoh 2011) for a fluid particle, with
// C_i = (1/n0) sum w r r^T / r^2 over the non-dummy pairs inside re_density; d I (the plain
// model's d/n0) for the pmin gradient, for walls, and where C_i is nearly singular (a droplet
// with one or two neighbours). Shared by the divergence of the mixed source and the gradient,
// so that the projection's divergence and gradient models match (see solve_pressure()).
// cdet_ keeps det C_i where C_i^-1 is used, 0 elsewhere.
void Solver::corrective_matrix(std::size_t i) {
  const Particles& p = particles_;
  const double n0 = lattice_.n0_density;
  // det C of a full lattice is 1/d^2; trust C^-1 down to a fifth of that.
  constexpr double kMinDet = 0.2 / (kDim * kDim);
  cinv_xx_[i] = cinv_yy_[i] = kDim;
  cinv_xy_[i] = 0.0;
  cdet_[i] = 0.0;
  if (settings_.gradient != GradientModel::corrected || p.type[i] != ParticleType::fluid) return;
  double cxx = 0.0, cxy = 0.0, cyy = 0.0;
  const auto begin = u(neighbours_.offset[i]), end = begin + u(near_[i]);
  for (std::size_t k = begin; k < end; ++k) {
    const auto j = static_cast<std::size_t>(inner_j_[k]);
    const double mask = p.type[j] != ParticleType::dummy ? 1.0 : 0.0;
    const double ex = mask * inner_gx_[k], ey = mask * inner_gy_[k];
    // The list was built at these positions, so these are its dx, dy.
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
    cxx += ex * dx;  // w dx dx / r^2
    cxy += ex * dy;
    cyy += ey * dy;
  }
  const double det = (cxx * cyy - cxy * cxy) / (n0 * n0);
  if (det < kMinDet) return;
  cdet_[i] = det;
  cinv_xx_[i] = cyy / (n0 * det);
  cinv_xy_[i] = -cxy / (n0 * det);
  cinv_yy_[i] = cxx / (n0 * det);
}

// Source of the PPE (A = -laplacian): standard (gamma rho/dt^2)(n* - n0)/n0, or the mixed
// source of Tanaka & Masunaga 2010, -(rho/dt) div u* + gamma (rho/(dt dt_max))(n^k - n0)/n0,
// with the divergence model (d/n0) sum (u_j - u_i).(r_j - r_i)/r^2 w. The mixed density term
// takes n^k, the density at the start of the step: it corrects the error the particles have
// accumulated, while the divergence term already answers the compression u* would bring
// (with n* the two count that compression twice: 3.5 % pressure RMS in the first step of
// the hydrostatic tank at gamma = 0.05, against 0.64 % with n^k).
// The same loop marks the free surface first: i's source needs only i's own flag, so the
// two phases share one pass.
void Solver::pressure_source(double dt, int& surface_particles) {
  Particles& p = particles_;
  const Index n = static_cast<Index>(p.size());
  const double n0 = lattice_.n0_density;
  const double rho = settings_.rho;
  const double gamma = settings_.relaxation;
  const bool mixed = settings_.source == SourceTerm::mixed;
  // The corrected divergence follows the gradient model; with the pmin gradient it is plain.
  const bool corrected_div = settings_.divergence == DivergenceModel::corrected &&
                             settings_.gradient == GradientModel::corrected;
  // At 0.2 (the gradient's trust level) a particle leaves the beach at t = 5.5 s.
  constexpr double kDivergenceTrust = 0.4;
  const double density_gamma = mixed ? gamma : (gamma > 0.0 ? gamma : 1.0);
  // In the mixed source the number-density term only steers the density back to n0; it
  // relaxes over dt_max rather than dt, so a tiny time step does not make it stiff (with
  // gamma rho / dt^2 a step of 1e-5 s turns density noise into 10^4 times the pressure).
  const double density_time = mixed ? std::max(dt, settings_.dt_max) : dt;
  std::vector<double>& b = ax_;  // scratch reuse: the explicit accelerations are spent
  // Velocity seen by the divergence model. Wall particles carry a pressure equation but
  // never move, so the pressure they get must also hold up their own weight, as if
  // gravity had acted on them in the explicit step like on the fluid: u*_wall = u_wall +
  // g dt. The outer dummy layers are the fixed support (u = wall velocity) and enter the
  // divergence, so the source of a resting tank sits at the wall/dummy interface, one
  // unit rho g / l0 per lattice column. Without it the wall columns, which conduct pressure
  // in the Laplacian like fluid but carry no source, dilute the hydrostatic gradient
  // (0.91 rho g in the 0.3 m tank: the fluid sinks and the tank goes unstable).
  const double wall_gx = dt * settings_.gx, wall_gy = dt * settings_.gy;
  auto star_vx = [&](std::size_t j) {
    return p.vx[j] + (p.type[j] == ParticleType::wall ? wall_gx : 0.0);
  };
  auto star_vy = [&](std::size_t j) {
    return p.vy[j] + (p.type[j] == ParticleType::wall ? wall_gy : 0.0);
  };
  int surface_count = 0;
#pragma omp for schedule(static) nowait
  for (Index ii = 0; ii < n; ++ii) {
    const std::size_t i = u(ii);
    b[i] = 0.0;
    surface_[i] = surface_flag(i);
    if (surface_[i] != 0) {
      surface_count += p.type[i] == ParticleType::fluid ? 1 : 0;
      continue;
    }
    const double density = mixed ? n_start_[i] : p.n[i];
    double src = density_gamma * rho / (dt * density_time) * (density - n0) / n0;
    if (mixed) {
      // Only pairs inside re_density have a gradient vector (r w / r^2 = 0 beyond).
      const auto begin = u(neighbours_.offset[i]), end = begin + u(near_[i]);
      if (corrected_div && p.type[i] == ParticleType::fluid) {
        // The velocity gradient with the gradient model's C_i^-1, dummies masked as there:
        // div u = (1/n0) sum_ab M_ab Cinv_ba, M = sum (u_j - u_i) e_j^T. With the plain
        // divergence (d/n0) against the corrected gradient, the correction on a truncated
        // stencil (the surge tip, the free surface) overshoots the compression the PPE
        // answers, by up to C^-1 / d = 2 (dam-break front 0.045 ahead of the K&O MPS curve
        // over five runs, 0.020 with this; issue 3). A stretched stencil (a jet or sheet not
        // flagged as surface) would amplify its divergence into a pressure spike: only
        // stencils with det C at least kDivergenceTrust of a full lattice's (1/d^2) use
        // C_i^-1, the others d I, the plain model's factor, with the dummies masked alike.
        const bool trusted = cdet_[i] >= kDivergenceTrust / (kDim * kDim);
        const double cxx = trusted ? cinv_xx_[i] : kDim, cxy = trusted ? cinv_xy_[i] : 0.0;
        const double cyy = trusted ? cinv_yy_[i] : kDim;
        double mxx = 0.0, mxy = 0.0, myx = 0.0, myy = 0.0;
        for (std::size_t k = begin; k < end; ++k) {
          const auto j = static_cast<std::size_t>(inner_j_[k]);
          const double mask = p.type[j] != ParticleType::dummy ? 1.0 : 0.0;
          const double ex = mask * inner_gx_[k], ey = mask * inner_gy_[k];
          const double ux = star_vx(j) - star_vx(i), uy = star_vy(j) - star_vy(i);
          mxx += ux * ex;
          mxy += ux * ey;
          myx += uy * ex;
          myy += uy * ey;
        }
        src -= rho / dt / n0 * (mxx * cxx + mxy * cxy + myx * cxy + myy * cyy);
      } else {
        double div = 0.0;
        for (std::size_t k = begin; k < end; ++k) {
          const auto j = static_cast<std::size_t>(inner_j_[k]);
          // A wall-dummy pair counts twice: the dummy row, which would hold the other half
          // of the pair's divergence, has no equation (Gauss: the sum of the sources over
          // all rows must stay the total flux rho g / l0 per column).
          const double twice = p.type[j] == ParticleType::dummy ? 2.0 : 1.0;
          div += twice * ((star_vx(j) - star_vx(i)) * inner_gx_[k] +
                          (star_vy(j) - star_vy(i)) * inner_gy_[k]);
        }
        src -= rho / dt * kDim / n0 * div;
      }
    }
    b[i] = src;
  }
#pragma omp atomic
  surface_particles += surface_count;  // an integer sum: the same in any order
}

// The pressure Poisson equation with the source from pressure_source() (in ax_), then p >= 0.
Status Solver::solve_pressure() {
  Particles& p = particles_;
  const double c = 2.0 * kDim / (lattice_.lambda * lattice_.n0_laplacian);
  const PoissonResult r =
      pressure_->solve(p, neighbours_, pair_wl_, surface_, ax_, c, settings_, p.p);
  last_.poisson_iterations = r.iterations;
  last_.poisson_error = r.error;
  if (!r.converged) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "MPS solver: pressure Poisson equation not converged (%d iterations, residual "
                  "%.3g > %.3g) at step %lld, t = %.6f s",
                  r.iterations, r.error, settings_.tolerance,
                  static_cast<long long>(step_count_ + 1), time_);
    return {StatusCode::internal, buf};
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    p.p[i] = std::max(p.p[i], 0.0);  // clamp negative pressure
  return Status::Ok();
}

// Pressure gradient with the local minimum pressure (eq. (2)-type gradient model),
// then u = u* - dt/rho grad p and x = x* + dt (u - u*).
// The plain model's factor d/n0 is the inverse of C_i = (1/n0) sum w r r^T / r^2 in a full
// lattice only (C = I/d there). A free-surface particle has no upper half of its stencil:
// its C_yy is about 1/4, so the plain model gives it half of the hydrostatic rho g and the
// surface row sinks onto the row below. The corrected model uses C_i^-1 (Khayyer & Gotoh
// 2011), which is exact for a linear pressure on any stencil that spans the plane; where C_i
// is nearly singular (a droplet with one or two neighbours) it falls back to d I (both from
// corrective_matrix()).
void Solver::correct_velocity(double dt) {
  Particles& p = particles_;
  const Index n = static_cast<Index>(p.size());
  const double n0 = lattice_.n0_density;
  const double scale = -dt / settings_.rho / n0;
  // The loop reads only pressures and list data, no position or velocity: each particle
  // moves as soon as its own gradient is known.
#pragma omp parallel for schedule(static)
  for (Index ii = 0; ii < n; ++ii) {
    const std::size_t i = u(ii);
    if (p.type[i] != ParticleType::fluid) continue;
    // pmin: the minimum over p_i and the non-dummy pairs inside re_density (Koshizuka et
    // al. 1998); p_i stands in for a dummy, so the minimum has no branch.
    const double pi = p.p[i];
    const auto begin = u(neighbours_.offset[i]), end = begin + u(near_[i]);
    double pmin = pi;
    for (std::size_t k = begin; k < end; ++k) {
      const auto j = static_cast<std::size_t>(inner_j_[k]);
      pmin = std::min(pmin, p.type[j] != ParticleType::dummy ? p.p[j] : pi);
    }
    // sum (p_j - pmin) e_j over the same pairs, dummies masked out (e = r w / r^2); not
    // sum p_j e_j - pmin sum e_j, which cancels two large sums.
    double gx = 0.0, gy = 0.0;
    for (std::size_t k = begin; k < end; ++k) {
      const auto j = static_cast<std::size_t>(inner_j_[k]);
      const double mask = p.type[j] != ParticleType::dummy ? 1.0 : 0.0;
      gx += (p.p[j] - pmin) * mask * inner_gx_[k];
      gy += (p.p[j] - pmin) * mask * inner_gy_[k];
    }
    const double mxx = cinv_xx_[i], mxy = cinv_xy_[i],
                 myy = cinv_yy_[i];  // C^-1, d I in a full lattice
    const double dvx = scale * (mxx * gx + mxy * gy), dvy = scale * (mxy * gx + myy * gy);
    p.vx[i] += dvx;
    p.vy[i] += dvy;
    p.x[i] += dt * dvx;
    p.y[i] += dt * dvy;
  }
}

}  // namespace breakwave::bake::mps
