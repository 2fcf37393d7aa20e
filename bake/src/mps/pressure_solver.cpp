// Pressure Poisson equation: A p = b with A = -<laplacian> (Koshizuka & Oka 1996 eq. (3)),
// symmetric positive definite once the free-surface particles are Dirichlet p = 0.
// Only the unknowns (fluid and wall particles off the free surface) get a row: dummy and
// free-surface particles have p = 0 and would be decoupled identity rows. The matrix
// storage is reused between steps; only the number of non-zeros can grow.
#include "breakwave/bake/mps/pressure_solver.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>

namespace breakwave::bake::mps {

struct PressureSolver::Impl {
  // A, row by row: row i (unknown i) holds columns col[slot[i] .. row_end[i]) ascending,
  // values in val, its diagonal at diag_at[i]. Each row stays in the slot it was assembled in.
  std::vector<int> col;
  std::vector<double> val;
  Eigen::VectorXd b, x, r, z, d, q;
  std::vector<int> row_of;      // particle -> row of A, or -1 (p = 0)
  std::vector<int> particle_of; // row -> particle
  std::vector<int> slot, row_end;
  std::vector<int> diag_at;
  // Preconditioner. IC(0): f holds L below the diagonal of each row and L^T (L_ji of the
  // mirrored entry) above it, inv_diag 1 / L_ii; Jacobi: inv_diag 1 / A_ii. L is stored in
  // float: half the bytes per sweep, and a preconditioner only has to be fixed and SPD
  // (the iteration counts of the dam break did not change).
  std::vector<float> f;
  std::vector<double> inv_diag, dense;
  std::vector<int> cursor;
  // Modified IC, Eisenstat form (see pcg_eisenstat()): the scaled off-diagonals
  // L^_ij = s_i A_ij s_j in a's layout, s_i = 1 / sqrt(d_i), and E^_i = 2 - s_i^2 A_ii.
  std::vector<double> lhat, scale, e_hat, upper_sum;
  Eigen::VectorXd t, u;
  int rows = 0;                 // unknowns, the rows of A
  bool ic = true;

  bool factor_ic0();  // false if the pattern of A is not symmetric
  bool factor_mic();  // false if the pattern of A is not symmetric
  void apply(const double* in, double* out) const;
  double multiply(const double* in, double* out) const;
  double residual(double* out) const;
  void upper_sweep(const double* in, double* out) const;
  double eisenstat_multiply(const double* in, double* out);
  PoissonResult run(const SolverSettings& settings);
  PoissonResult pcg(const SolverSettings& settings, double b_norm);
  PoissonResult pcg_eisenstat(const SolverSettings& settings, double b_norm);
};

PressureSolver::PressureSolver() : impl_(new Impl) {}
PressureSolver::~PressureSolver() { delete impl_; }

namespace {

// sum_k v[k] x[col[k]] over [lo, hi) in four partial sums, added in a fixed order. One
// running sum makes the sweeps (each row waits on the rows before it) and the factor wait
// on the latency of a chain of ~15 additions per row; four chains overlap (dam break, one
// thread: 0.94x the CPU time of one chain, same iterations).
template <typename V>
inline double row_dot(const V* v, const int* col, const double* x, int lo, int hi) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int k = lo;
  for (; k + 3 < hi; k += 4) {
    s0 += v[k] * x[col[k]];
    s1 += v[k + 1] * x[col[k + 1]];
    s2 += v[k + 2] * x[col[k + 2]];
    s3 += v[k + 3] * x[col[k + 3]];
  }
  for (; k < hi; ++k) s0 += v[k] * x[col[k]];
  return (s0 + s1) + (s2 + s3);
}

}  // namespace

// Incomplete Cholesky IC(0), L with the pattern of the lower triangle of A: row i is
// L_ij = (A_ij - sum_{m<j} L_im L_jm) / L_jj. Row i's finished entries sit in a dense
// scratch row, so the inner sum runs over row j alone with no search or branch. A is an
// M-matrix here (positive diagonal, non-positive off-diagonals, weakly diagonally dominant),
// for which IC(0) exists.
bool PressureSolver::Impl::factor_ic0() {
  const int n = rows;
  const int* rb = slot.data();
  const int* re = row_end.data();
  const int* inner = col.data();
  const double* value = val.data();
  f.resize(col.size());
  inv_diag.resize(static_cast<std::size_t>(n));
  dense.assign(static_cast<std::size_t>(n), 0.0);
  cursor.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) cursor[static_cast<std::size_t>(i)] = diag_at[static_cast<std::size_t>(i)] + 1;
  float* fv = f.data();
  double* row = dense.data();
  for (int i = 0; i < n; ++i) {
    const int lo = rb[i], di = diag_at[static_cast<std::size_t>(i)];
    double dsum = value[di];
    for (int k = lo; k < di; ++k) {
      const int j = inner[k];
      const double s = value[k] - row_dot(fv, inner, row, rb[j], diag_at[static_cast<std::size_t>(j)]);
      const auto l = static_cast<float>(s * inv_diag[static_cast<std::size_t>(j)]);
      fv[k] = l;
      row[j] = l;
      const int mirror = cursor[static_cast<std::size_t>(j)]++;  // entry (j, i): A is symmetric
      if (mirror >= re[j] || inner[mirror] != i) return false;
      fv[mirror] = l;
      dsum -= double(l) * double(l);
    }
    for (int k = lo; k < di; ++k) row[inner[k]] = 0.0;
    inv_diag[static_cast<std::size_t>(i)] = 1.0 / std::sqrt(dsum > 1e-300 ? dsum : 1e-300);
  }
  return true;
}

// Modified incomplete Cholesky whose off-diagonals are A's own, so that only the diagonal
// is computed (MIC(0) as Bridson, "Fluid Simulation for Computer Graphics", 2nd ed., ch. 5,
// gives it for the grid Poisson matrix, here for any sparse A, with his tau = 0.97 and safety
// factor 0.25): M = (D + L) D^-1 (D + L^T) with L the strict lower triangle of A
// and d_i = A_ii - sum_{j<i} (A_ij / d_j) (A_ij + tau (U_j - A_ij)), U_j the sum of row j's
// entries right of its diagonal. tau = 1 would keep M's row sums equal to A's, the fill that
// eliminating j drops from row i moving onto its diagonal; tau = 0 is the plain diagonal IC.
// Beach to t = 2.5 s, Poisson iterations per step: IC(0) 15.9, tau 0 28.2, 0.9 19.0,
// 0.95 17.3, 0.97 16.9, 0.99 19.0, 1.0 24.4. A d_i below a quarter of A_ii (a row that the
// compensation would nearly cancel) falls back to A_ii, as Bridson does.
bool PressureSolver::Impl::factor_mic() {
  constexpr double tau = 0.97, floor = 0.25;
  const int n = rows;
  const int* rb = slot.data();
  const int* re = row_end.data();
  const int* inner = col.data();
  const double* value = val.data();
  const auto un = static_cast<std::size_t>(n);
  upper_sum.resize(un);
  scale.resize(un);
  e_hat.resize(un);
  lhat.resize(col.size());
  cursor.resize(un);
  for (int i = 0; i < n; ++i) cursor[static_cast<std::size_t>(i)] = diag_at[static_cast<std::size_t>(i)] + 1;
  double* sc = scale.data();
  double* us = upper_sum.data();
  double* lv = lhat.data();
  for (int i = 0; i < n; ++i) {
    const int lo = rb[i], di = diag_at[static_cast<std::size_t>(i)], hi = re[i];
    double upper = 0.0;
    for (int k = di + 1; k < hi; ++k) upper += value[k];
    us[i] = upper;
    const double aii = value[di];
    double dii = aii;
    for (int k = lo; k < di; ++k) {
      const int j = inner[k];
      dii -= value[k] * sc[j] * sc[j] * (value[k] + tau * (us[j] - value[k]));
    }
    if (!(dii >= floor * aii)) dii = aii;
    if (!(dii > 1e-300)) dii = 1e-300;  // as IC(0): a zero row (not met: it would be free surface)
    const double si = 1.0 / std::sqrt(dii);
    sc[i] = si;
    e_hat[static_cast<std::size_t>(i)] = 2.0 - aii / dii;
    lv[di] = 0.0;
    for (int k = lo; k < di; ++k) {
      const int j = inner[k];
      const double l = si * value[k] * sc[j];
      lv[k] = l;
      const int mirror = cursor[static_cast<std::size_t>(j)]++;  // entry (j, i): A is symmetric
      if (mirror >= re[j] || inner[mirror] != i) return false;
      lv[mirror] = l;
    }
  }
  return true;
}

// out = (I + L^T)^-1 in, the back sweep of the scaled factor (unit diagonal).
void PressureSolver::Impl::upper_sweep(const double* in, double* out) const {
  const int* re = row_end.data();
  const int* inner = col.data();
  const int* dpos = diag_at.data();
  const double* lv = lhat.data();
  for (int i = rows - 1; i >= 0; --i) out[i] = in[i] - row_dot(lv, inner, out, dpos[i] + 1, re[i]);
}

// out = A^ in with A^ = K^-1 S K^-T, K = I + L^ and S = D^-1/2 A D^-1/2 = K + K^T - E^
// (Eisenstat, SIAM J. Sci. Stat. Comput. 2 (1981) 1-4): A^ v = t + K^-1 (v - E^ t) with
// t = K^-T v, one back and one forward
// sweep over half a row each, where the plain preconditioned step also multiplies by A.
// Returns in . out.
double PressureSolver::Impl::eisenstat_multiply(const double* in, double* out) {
  const int* rb = slot.data();
  const int* inner = col.data();
  const int* dpos = diag_at.data();
  const double* lv = lhat.data();
  const double* eh = e_hat.data();
  double* tp = t.data();
  double* fw = u.data();
  upper_sweep(in, tp);
  double dot = 0.0;
  for (int i = 0; i < rows; ++i) {
    fw[i] = in[i] - eh[i] * tp[i] - row_dot(lv, inner, fw, rb[i], dpos[i]);
    out[i] = tp[i] + fw[i];
    dot += in[i] * out[i];
  }
  return dot;
}

// out = M^-1 in: for IC(0) L y = in, then L^T out = y, both sweeps gathering along a row
// of f.
void PressureSolver::Impl::apply(const double* in, double* out) const {
  const int n = rows;
  const double* id = inv_diag.data();
  if (!ic) {
    for (int i = 0; i < n; ++i) out[i] = in[i] * id[i];
    return;
  }
  const int* rb = slot.data();
  const int* re = row_end.data();
  const int* inner = col.data();
  const int* dpos = diag_at.data();
  const float* fv = f.data();
  for (int i = 0; i < n; ++i) out[i] = (in[i] - row_dot(fv, inner, out, rb[i], dpos[i])) * id[i];
  for (int i = n - 1; i >= 0; --i) out[i] = (out[i] - row_dot(fv, inner, out, dpos[i] + 1, re[i])) * id[i];
}

// out = A in over the unknowns, returns in . out.
double PressureSolver::Impl::multiply(const double* in, double* out) const {
  const int* rb = slot.data();
  const int* re = row_end.data();
  const int* inner = col.data();
  const double* v = val.data();
  double dq = 0.0;
  for (int i = 0; i < rows; ++i) {
    const double s = row_dot(v, inner, in, rb[i], re[i]);
    out[i] = s;
    dq += in[i] * s;
  }
  return dq;
}

// out = b - A x, returns |out|.
double PressureSolver::Impl::residual(double* out) const {
  multiply(x.data(), out);
  double rr = 0.0;
  for (int i = 0; i < rows; ++i) {
    out[i] = b[i] - out[i];
    rr += out[i] * out[i];
  }
  return std::sqrt(rr);
}

// p = 0 for b = 0, else the solve of the chosen preconditioner (vectors sized once).
PoissonResult PressureSolver::Impl::run(const SolverSettings& settings) {
  const double b_norm = b.head(rows).norm();
  if (b_norm == 0.0) {
    x.head(rows).setZero();
    PoissonResult res;
    res.converged = true;
    return res;
  }
  if (r.size() != x.size()) {
    for (Eigen::VectorXd* v : {&r, &z, &d, &q, &t, &u}) v->resize(x.size());
  }
  return settings.preconditioner == Preconditioner::modified_incomplete_cholesky ? pcg_eisenstat(settings, b_norm)
                                                                                 : pcg(settings, b_norm);
}

// Preconditioned conjugate gradient, warm-started from x; stops when |r| <= tol |b|.
PoissonResult PressureSolver::Impl::pcg(const SolverSettings& settings, double b_norm) {
  ic = settings.preconditioner == Preconditioner::incomplete_cholesky;
  const int n = rows;
  PoissonResult res;
  if (ic) {
    if (!factor_ic0()) {
      res.error = HUGE_VAL;  // reported as not converged
      return res;
    }
  } else {
    inv_diag.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) inv_diag[static_cast<std::size_t>(i)] = 1.0 / val[static_cast<std::size_t>(diag_at[static_cast<std::size_t>(i)])];
  }
  double* xp = x.data();
  double* rp = r.data();
  double* zp = z.data();
  double* dp = d.data();
  double* qp = q.data();
  double r_norm = residual(rp);
  const double target = settings.tolerance * b_norm;
  apply(rp, zp);
  double rz = 0.0;
  for (int i = 0; i < n; ++i) {
    dp[i] = zp[i];
    rz += rp[i] * zp[i];
  }
  int it = 0;
  while (r_norm > target && it < settings.max_iterations) {
    const double alpha = rz / multiply(dp, qp);
    double rr = 0.0;
    for (int i = 0; i < n; ++i) {
      xp[i] += alpha * dp[i];
      rp[i] -= alpha * qp[i];
      rr += rp[i] * rp[i];
    }
    r_norm = std::sqrt(rr);
    ++it;
    if (r_norm <= target) break;
    apply(rp, zp);
    double rz_new = 0.0;
    for (int i = 0; i < n; ++i) rz_new += rp[i] * zp[i];
    const double beta = rz_new / rz;
    for (int i = 0; i < n; ++i) dp[i] = zp[i] + beta * dp[i];
    rz = rz_new;
  }
  res.iterations = it;
  res.error = r_norm / b_norm;
  res.converged = r_norm <= target && std::isfinite(r_norm);
  return res;
}

// Conjugate gradient on A^ y^ = K^-1 D^-1/2 b (see eisenstat_multiply()), p = D^-1/2 K^-T y^,
// warm-started from x. CG's residual r^ = K^-1 D^-1/2 r is not the true one; it stops at
// |r^| <= |r^_0| tol |b| / |r_0|, then the true |b - A p| is checked and, if still above
// tol |b|, CG goes on towards a target scaled by the miss.
PoissonResult PressureSolver::Impl::pcg_eisenstat(const SolverSettings& settings, double b_norm) {
  const int n = rows;
  PoissonResult res;
  double* xp = x.data();
  double* rp = r.data();  // the true residual, then r^
  double* yp = z.data();  // y^
  double* dp = d.data();
  double* qp = q.data();
  const double target = settings.tolerance * b_norm;
  double r_norm = residual(rp);
  int it = 0;
  if (r_norm > target) {
    if (!factor_mic()) {
      res.error = HUGE_VAL;  // reported as not converged
      return res;
    }
    const int* rb = slot.data();
    const int* re = row_end.data();
    const int* inner = col.data();
    const int* dpos = diag_at.data();
    const double* lv = lhat.data();
    const double* sc = scale.data();
    // r^ = K^-1 D^-1/2 r (forward sweep) and y^ = K^T D^1/2 x.
    double rr = 0.0;
    for (int i = 0; i < n; ++i) {
      rp[i] = sc[i] * rp[i] - row_dot(lv, inner, rp, rb[i], dpos[i]);
      rr += rp[i] * rp[i];
      qp[i] = xp[i] / sc[i];
    }
    for (int i = 0; i < n; ++i) {
      yp[i] = qp[i] + row_dot(lv, inner, qp, dpos[i] + 1, re[i]);
      dp[i] = rp[i];
    }
    double goal = std::sqrt(rr) * target / r_norm;
    for (;;) {
      while (std::sqrt(rr) > goal && it < settings.max_iterations) {
        const double alpha = rr / eisenstat_multiply(dp, qp);
        double rr_new = 0.0;
        for (int i = 0; i < n; ++i) {
          yp[i] += alpha * dp[i];
          rp[i] -= alpha * qp[i];
          rr_new += rp[i] * rp[i];
        }
        const double beta = rr_new / rr;
        for (int i = 0; i < n; ++i) dp[i] = rp[i] + beta * dp[i];
        rr = rr_new;
        ++it;
      }
      upper_sweep(yp, xp);
      for (int i = 0; i < n; ++i) xp[i] *= sc[i];
      r_norm = residual(qp);  // q is free until the next A^ d
      if (r_norm <= target || it >= settings.max_iterations || !std::isfinite(r_norm) || rr == 0.0) break;
      goal = std::sqrt(rr) * 0.9 * target / r_norm;
    }
  }
  res.iterations = it;
  res.error = r_norm / b_norm;
  res.converged = r_norm <= target && std::isfinite(r_norm);
  return res;
}

PoissonResult PressureSolver::solve(const Particles& particles, const NeighbourList& neighbours,
                                    const std::vector<double>& pair_weight,
                                    const std::vector<std::uint8_t>& surface,
                                    const std::vector<double>& source, double laplacian_coefficient,
                                    const SolverSettings& settings, std::vector<double>& p) {
  Impl& m = *impl_;
  const std::size_t n = particles.size();
  const auto size = static_cast<Eigen::Index>(n);

  // Rows in the grid's cell order, the order in which every neighbour list runs: the
  // columns of a row then come out ascending, and A stays banded between reorderings.
  // Each row gets a slot that surely fits it (its neighbour count plus the diagonal).
  m.row_of.resize(n);
  m.particle_of.resize(n);
  m.slot.resize(n);
  const bool cell_order = neighbours.order.size() == n;
  int rows = 0, slots = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = cell_order ? static_cast<std::size_t>(neighbours.order[k]) : k;
    const bool unknown = particles.type[i] != ParticleType::dummy && surface[i] == 0;
    m.row_of[i] = unknown ? rows : -1;
    if (!unknown) continue;
    m.particle_of[static_cast<std::size_t>(rows)] = static_cast<int>(i);
    m.slot[static_cast<std::size_t>(rows++)] = slots;
    slots += neighbours.offset[i + 1] - neighbours.offset[i] + 1;
  }
  m.rows = rows;
  const int* row_of = m.row_of.data();
  const int* particle_of = m.particle_of.data();

  // Each row is written into its slot and stays there: the slots' gaps (dummy and zero-weight
  // neighbours) cost no sweep, and moving the rows together took 2.4 % of a beach profile's
  // samples (memmove).
  // resize() keeps the allocation unless the slots grow.
  m.col.resize(static_cast<std::size_t>(std::max(slots, 1)));
  m.val.resize(static_cast<std::size_t>(std::max(slots, 1)));
  int* inner = m.col.data();
  double* value = m.val.data();
  if (m.b.size() != size) {
    m.b.resize(size);
    m.x.resize(size);
  }
  m.row_end.resize(n);
  m.diag_at.resize(n);

  // Row i: sum_j c w_ij (p_i - p_j) = b_i. Dirichlet neighbours (free surface, p = 0) add
  // to the diagonal only; dummy particles are not in the Laplacian. Written without
  // branches: every neighbour is stored, and the cursor moves on only for an unknown one.
#pragma omp parallel for schedule(static)
  for (int row = 0; row < rows; ++row) {
    const auto i = static_cast<std::size_t>(particle_of[row]);
    const int k0 = m.slot[static_cast<std::size_t>(row)];
    double diag = 0.0;
    int k = k0 + 1, lower = 0;
    for (std::int32_t kk = neighbours.offset[i]; kk < neighbours.offset[i + 1]; ++kk) {
      const auto j = static_cast<std::size_t>(neighbours.index[static_cast<std::size_t>(kk)]);
      const double w = laplacian_coefficient * pair_weight[static_cast<std::size_t>(kk)];
      const int col = row_of[j];
      const int keep = static_cast<int>((col >= 0) & (w != 0.0));
      diag += particles.type[j] != ParticleType::dummy ? w : 0.0;
      inner[k] = col;
      value[k] = -w;
      k += keep;
      lower += keep & static_cast<int>(col < row);
    }
    // The diagonal goes after the lower entries (they move down by one slot). The
    // insertion sort then only checks the order, unless the list ran in another order.
    for (int s = k0; s < k0 + lower; ++s) {
      inner[s] = inner[s + 1];
      value[s] = value[s + 1];
    }
    inner[k0 + lower] = row;
    value[k0 + lower] = diag;
    for (int s = k0 + 1; s < k; ++s) {
      const int col = inner[s];
      const double val = value[s];
      int t = s - 1;
      while (t >= k0 && inner[t] > col) {
        inner[t + 1] = inner[t];
        value[t + 1] = value[t];
        --t;
      }
      inner[t + 1] = col;
      value[t + 1] = val;
    }
    int at = k0;
    while (inner[at] != row) ++at;
    m.diag_at[static_cast<std::size_t>(row)] = at;
    m.row_end[static_cast<std::size_t>(row)] = k;
    m.b[row] = source[i];
    m.x[row] = p[i];
  }

  const PoissonResult r = m.run(settings);
  for (std::size_t i = 0; i < n; ++i) p[i] = row_of[i] >= 0 ? m.x[row_of[i]] : 0.0;
  return r;
}

}  // namespace breakwave::bake::mps
