// Pressure Poisson equation: A p = b with A = -<laplacian> (Koshizuka & Oka 1996 eq. (3)),
// symmetric positive definite once the free-surface particles are Dirichlet p = 0.
// Only the unknowns (fluid and wall particles off the free surface) get a row: dummy and
// free-surface particles have p = 0 and would be decoupled identity rows. The matrix
// storage is reused between steps; only the number of non-zeros can grow.
#include "breakwave/bake/mps/pressure_solver.hpp"

#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace breakwave::bake::mps {

using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

namespace {

// The rows are split into two parts, [0, mid) and [mid, n), always two whatever the thread
// count: part t is thread t's share of every vector loop when two threads run, and both run
// one after the other on one thread. Every sum is taken per part and the parts added in
// order, so the result does not depend on the thread count.
constexpr int kParts = 2;

int thread_id() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

int max_threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

int thread_count() {
#ifdef _OPENMP
  return omp_get_num_threads();
#else
  return 1;
#endif
}

}  // namespace

struct PressureSolver::Impl {
  RowMatrix a;                  // N x N, unknowns leading; columns ascending in each row
                                // (until reorder_rows)
  Eigen::VectorXd b, x, r, z, d, q;
  std::vector<int> row_of;      // particle -> row of a, or -1 (p = 0)
  std::vector<int> particle_of; // row -> particle
  std::vector<int> row_nnz;
  std::vector<int> slot;        // where each row is first written in a's arrays
  std::vector<int> diag_at;     // position of the diagonal in each row of a
  // Preconditioner: IC(0) in the elimination order "part 0, the rest of part 1, then the
  // separator S" (S: the rows of part 1 coupled to part 0). Parts 0 and 1 are then
  // decoupled, so their factor and sweeps run in parallel; only S (about one grid row of
  // cells) is serial. The factor first puts each row of A in that elimination order
  // (reorder_rows); f holds L before the diagonal of each row and L^T
  // (L_ji of the mirrored entry) after it, inv_diag 1 / L_ii; Jacobi: inv_diag 1 / A_ii.
  // L is stored in float: half the bytes per sweep, and a preconditioner only has to be
  // fixed and SPD (the iteration counts of the dam break did not change).
  std::vector<float> f;
  std::vector<double> inv_diag, dense;
  std::vector<int> cursor;
  std::vector<int> scratch_col[kParts];       // reorder_rows: a row's S columns, per part
  std::vector<double> scratch_value[kParts];
  std::vector<std::uint8_t> in_s;  // row is in the separator
  std::vector<int> group1, sep;    // rows of part 1 outside S; rows of S (ascending)
  // Per-part sums of a reduction, two buffers used in turn: a thread may start the next
  // reduction while the other still reads the last one (one barrier apart, not two).
  double partial[2][kParts] = {};
  bool factored[kParts] = {};      // per-part: the factor found every mirror
  int rows = 0;                 // unknowns: the leading rows and columns of a
  int mid = 0;                  // first row of part 1
  bool ic = true;

  void split();
  void reorder_rows(int part);
  bool factor_row(int i);
  bool factor_complete() const;
  void forward(int part, const double* in, double* out) const;
  void separator_sweeps(double* out) const;
  void backward(int part, double* out) const;
  int part_begin(int part) const { return part == 0 ? 0 : mid; }
  int part_end(int part) const { return part == 0 ? mid : rows; }
  double sum(int buffer) const { return partial[buffer][0] + partial[buffer][1]; }
  PoissonResult pcg(const SolverSettings& settings);
};

PressureSolver::PressureSolver() : impl_(new Impl) {}
PressureSolver::~PressureSolver() { delete impl_; }

// Chooses mid so that part 0 and the rest of part 1 hold about the same number of
// non-zeros (A is banded in cell order, so S lies just above mid), then finds S: the rows
// at or above mid whose first (smallest) column lies below it.
void PressureSolver::Impl::split() {
  const int n = rows;
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  auto row_at = [&](long nnz) {
    return static_cast<int>(std::lower_bound(outer, outer + n, static_cast<int>(nnz)) - outer);
  };
  auto find_s = [&] {
    in_s.assign(static_cast<std::size_t>(n), 0);
    long s_nnz = 0;
    for (int i = mid; i < n; ++i)
      if (outer[i] < outer[i + 1] && inner[outer[i]] < mid) {
        in_s[static_cast<std::size_t>(i)] = 1;
        s_nnz += outer[i + 1] - outer[i];
      }
    return s_nnz;
  };
  mid = row_at(outer[n] / 2);
  const long s_nnz = find_s();
  mid = row_at((outer[n] - s_nnz) / 2);
  find_s();
  group1.clear();
  sep.clear();
  for (int i = mid; i < n; ++i) (in_s[static_cast<std::size_t>(i)] ? sep : group1).push_back(i);
}

// Puts row i of A in elimination order, in place: the columns outside S, then those in S
// (both keep their ascending order, the elimination order within each group). Only rows
// of part 1 can be out of that order (part 0's columns at or above mid are all in S); the
// order of a row does not matter to A d.
void PressureSolver::Impl::reorder_rows(int part) {
  const int* outer = a.outerIndexPtr();
  int* inner = a.innerIndexPtr();
  double* value = a.valuePtr();
  const std::uint8_t* s = in_s.data();
  std::vector<int>& col = scratch_col[part];
  std::vector<double>& val = scratch_value[part];
  const int last_s = sep.empty() ? -1 : sep.back();
  for (int i = part_begin(part); i < part_end(part); ++i) {
    int k = outer[i];
    if (part == 1 && outer[i] < outer[i + 1] && inner[outer[i]] <= last_s) {  // else no S column
      while (k < outer[i + 1] && !s[inner[k]]) ++k;
      while (k < outer[i + 1] && s[inner[k]]) ++k;
    }
    if (k < outer[i + 1]) {  // an S column before one outside S: partition the row
      col.clear();
      val.clear();
      int at = outer[i];
      for (k = outer[i]; k < outer[i + 1]; ++k) {
        if (s[inner[k]]) {
          col.push_back(inner[k]);
          val.push_back(value[k]);
        } else {
          inner[at] = inner[k];
          value[at++] = value[k];
        }
      }
      for (std::size_t c = 0; c < col.size(); ++c, ++at) {
        inner[at] = col[c];
        value[at] = val[c];
      }
      int di = outer[i];
      while (inner[di] != i) ++di;
      diag_at[static_cast<std::size_t>(i)] = di;
    }
    cursor[static_cast<std::size_t>(i)] = diag_at[static_cast<std::size_t>(i)] + 1;
  }
}

// Incomplete Cholesky IC(0), row i (rows in elimination order), L with the pattern of A:
// L_ij = (A_ij - sum_m L_im L_jm) / L_jj over the m eliminated before j. Row i's finished
// entries sit in a dense scratch row, so the inner sum runs over row j alone with no search
// or branch; parts 0 and 1 touch disjoint columns of it. A is an M-matrix here (positive
// diagonal, non-positive off-diagonals, weakly diagonally dominant), for which IC(0)
// exists. False if an entry has no mirror in the pattern (A not symmetric).
bool PressureSolver::Impl::factor_row(int i) {
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const int* dpos = diag_at.data();
  const double* value = a.valuePtr();
  float* fv = f.data();
  double* row = dense.data();
  double* id = inv_diag.data();
  int* cur = cursor.data();
  const int lo = outer[i], di = dpos[i];
  double dsum = value[di];
  bool ok = true;
  for (int k = lo; k < di; ++k) {
    const int j = inner[k];
    double s = value[k];
    for (int m = outer[j]; m < dpos[j]; ++m) s -= fv[m] * row[inner[m]];
    const auto l = static_cast<float>(s * id[j]);
    fv[k] = l;
    row[j] = l;
    const int mirror = cur[j]++;  // entry (j, i) of L^T: rows i come in elimination order
    ok = ok && mirror < outer[j + 1] && inner[mirror] == i;
    if (ok) fv[mirror] = l;
    dsum -= double(l) * double(l);
  }
  for (int k = lo; k < di; ++k) row[inner[k]] = 0.0;
  id[i] = 1.0 / std::sqrt(dsum > 1e-300 ? dsum : 1e-300);
  return ok;
}

// Every row's entries after its diagonal got their mirror: none left over.
bool PressureSolver::Impl::factor_complete() const {
  const int* outer = a.outerIndexPtr();
  for (int i = 0; i < rows; ++i)
    if (cursor[static_cast<std::size_t>(i)] != outer[i + 1]) return false;
  return true;
}

// out = M^-1 in, M = L L^T: L y = in over a part's own group (part 0, or part 1 outside
// S), then S forward and backward (separator_sweeps), then L^T out = y over the groups
// again, backward (backward). Each sweep gathers along a row of f.
void PressureSolver::Impl::forward(int part, const double* in, double* out) const {
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const int* dpos = diag_at.data();
  const float* fv = f.data();
  const double* id = inv_diag.data();
  auto row = [&](int i) {
    double s = in[i];
    for (int k = outer[i]; k < dpos[i]; ++k) s -= fv[k] * out[inner[k]];
    out[i] = s * id[i];
  };
  if (part == 0) {
    for (int i = 0; i < mid; ++i) row(i);
  } else {
    for (const int i : group1) row(i);
    for (const int i : sep) out[i] = in[i];  // S: the right-hand side, swept later
  }
}

void PressureSolver::Impl::separator_sweeps(double* out) const {
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const int* dpos = diag_at.data();
  const float* fv = f.data();
  const double* id = inv_diag.data();
  for (const int i : sep) {
    double s = out[i];
    for (int k = outer[i]; k < dpos[i]; ++k) s -= fv[k] * out[inner[k]];
    out[i] = s * id[i];
  }
  for (auto it = sep.rbegin(); it != sep.rend(); ++it) {
    const int i = *it;
    double s = out[i];
    for (int k = dpos[i] + 1; k < outer[i + 1]; ++k) s -= fv[k] * out[inner[k]];
    out[i] = s * id[i];
  }
}

void PressureSolver::Impl::backward(int part, double* out) const {
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const int* dpos = diag_at.data();
  const float* fv = f.data();
  const double* id = inv_diag.data();
  auto row = [&](int i) {
    double s = out[i];
    for (int k = dpos[i] + 1; k < outer[i + 1]; ++k) s -= fv[k] * out[inner[k]];
    out[i] = s * id[i];
  };
  if (part == 0) {
    for (int i = mid - 1; i >= 0; --i) row(i);
  } else {
    for (auto it = group1.rbegin(); it != group1.rend(); ++it) row(*it);
  }
}

namespace {

// q = A x over rows [lo, hi).
void multiply(const RowMatrix& a, int lo, int hi, const double* x, double* q) {
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* v = a.valuePtr();
  for (int i = lo; i < hi; ++i) {
    double s = 0.0;
    for (int k = outer[i]; k < outer[i + 1]; ++k) s += v[k] * x[inner[k]];
    q[i] = s;
  }
}

// The new search direction d = z + beta d and q = A d as A z + beta q over rows [lo, hi)
// (A d from the recurrence, so that d needs no barrier of its own before the product);
// returns d . q over them. beta = 0 starts with d = z.
double direction(const RowMatrix& a, int lo, int hi, double beta, const double* z, double* d, double* q) {
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* v = a.valuePtr();
  double dq = 0.0;
  for (int i = lo; i < hi; ++i) {
    double s = 0.0;
    for (int k = outer[i]; k < outer[i + 1]; ++k) s += v[k] * z[inner[k]];
    const double di = beta == 0.0 ? z[i] : z[i] + beta * d[i];
    const double qi = beta == 0.0 ? s : s + beta * q[i];
    d[i] = di;
    q[i] = qi;
    dq += di * qi;
  }
  return dq;
}

}  // namespace

// Preconditioned conjugate gradient, warm-started from x; stops when |r| <= tol |b|.
// One parallel region of at most two threads runs the whole solve; thread t does part t
// (one thread does both), and a barrier ends each phase whose results the other part
// reads: the reductions, and the sweeps across S.
PoissonResult PressureSolver::Impl::pcg(const SolverSettings& settings) {
  ic = settings.preconditioner == Preconditioner::incomplete_cholesky;
  const int n = rows;
  PoissonResult res;
  const double b_norm = b.head(n).norm();
  if (b_norm == 0.0) {
    x.head(n).setZero();
    res.converged = true;
    return res;
  }
  const std::size_t nnz = static_cast<std::size_t>(a.outerIndexPtr()[n]);
  split();
  inv_diag.resize(static_cast<std::size_t>(n));
  if (ic) {
    f.resize(nnz);
    cursor.resize(static_cast<std::size_t>(n));
    dense.assign(static_cast<std::size_t>(n), 0.0);
  } else {
    for (int i = 0; i < n; ++i) inv_diag[static_cast<std::size_t>(i)] = 1.0 / a.valuePtr()[diag_at[static_cast<std::size_t>(i)]];
  }
  if (r.size() != x.size()) {
    r.resize(x.size());
    z.resize(x.size());
    d.resize(x.size());
    q.resize(x.size());
  }
  double* xp = x.data();
  double* rp = r.data();
  double* zp = z.data();
  double* dp = d.data();
  double* qp = q.data();
  const double* bp = b.data();
  const double* id = inv_diag.data();
  const double target = settings.tolerance * b_norm;
  bool symmetric = true;
  int iterations = 0;
  double r_norm = 0.0;

#pragma omp parallel num_threads(std::min(kParts, max_threads()))
  {
    const int tid = thread_id(), threads = thread_count();
    int buffer = 1;
    // Runs body(part) for this thread's parts, then waits for the other thread.
    auto phase = [&](auto&& body) {
      for (int part = tid; part < kParts; part += threads) body(part);
#pragma omp barrier
    };
    // phase() that returns the sum of body(part) over both parts, added in part order.
    auto reduce = [&](auto&& body) {
      buffer ^= 1;
      phase([&](int part) { partial[buffer][part] = body(part); });
      return sum(buffer);
    };
    auto precondition_forward = [&](int part) {
      if (ic) {
        forward(part, rp, zp);
      } else {
        for (int i = part_begin(part); i < part_end(part); ++i) zp[i] = rp[i] * id[i];
      }
    };
    auto precondition_rest = [&] {
      if (ic && tid == threads - 1) separator_sweeps(zp);
#pragma omp barrier
    };
    auto backward_rz = [&](int part) {
      if (ic) backward(part, zp);
      double rz = 0.0;
      for (int i = part_begin(part); i < part_end(part); ++i) rz += rp[i] * zp[i];
      return rz;
    };

    bool factor_ok = true;
    // Factor: parts 0 and 1 outside S in parallel (each reorders its own rows first), then
    // S on one thread.
    if (ic) {
      phase([&](int part) {
        reorder_rows(part);
        bool ok = true;
        if (part == 0) {
          for (int i = 0; i < mid; ++i) ok = factor_row(i) && ok;
        } else {
          for (const int i : group1) ok = factor_row(i) && ok;
        }
        factored[part] = ok;
      });
      if (tid == threads - 1) {
        bool ok = factored[1];
        for (const int i : sep) ok = factor_row(i) && ok;
        factored[1] = ok && factor_complete();
      }
#pragma omp barrier
      factor_ok = factored[0] && factored[1];
    }
    // r = b - A x, r.r
    double rnorm = std::sqrt(reduce([&](int part) {
      multiply(a, part_begin(part), part_end(part), xp, rp);
      double s = 0.0;
      for (int i = part_begin(part); i < part_end(part); ++i) {
        rp[i] = bp[i] - rp[i];
        s += rp[i] * rp[i];
      }
      precondition_forward(part);
      return s;
    }));
    precondition_rest();
    double rz = reduce(backward_rz), beta = 0.0;
    int it = 0;
    while (factor_ok && rnorm > target && it < settings.max_iterations) {
      const double alpha = rz / reduce([&](int part) {
        return direction(a, part_begin(part), part_end(part), beta, zp, dp, qp);
      });
      rnorm = std::sqrt(reduce([&](int part) {
        double s = 0.0;
        for (int i = part_begin(part); i < part_end(part); ++i) {
          xp[i] += alpha * dp[i];
          rp[i] -= alpha * qp[i];
          s += rp[i] * rp[i];
        }
        precondition_forward(part);
        return s;
      }));
      ++it;
      if (rnorm <= target) break;
      precondition_rest();
      const double rz_new = reduce(backward_rz);
      beta = rz_new / rz;
      rz = rz_new;
    }
    if (tid == 0) {
      symmetric = factor_ok;
      iterations = it;
      r_norm = rnorm;
    }
  }
  if (!symmetric) {
    res.error = HUGE_VAL;  // reported as not converged
    return res;
  }
  res.iterations = iterations;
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

  // A is stored N x N, N the particle count, so that no storage is reallocated when the
  // number of unknowns changes; the unknowns are its leading rows and columns, the other
  // rows are empty. Each row is first written into its slot, then moved down into place.
  if (m.a.rows() != size) m.a.resize(size, size);
  m.a.resizeNonZeros(std::max(slots, 1));  // keeps the allocation unless it grows
  int* outer = m.a.outerIndexPtr();
  int* inner = m.a.innerIndexPtr();
  double* value = m.a.valuePtr();
  if (m.b.size() != size) {
    m.b.resize(size);
    m.x.resize(size);
  }
  m.row_nnz.resize(n);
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
    m.diag_at[static_cast<std::size_t>(row)] = at - k0;
    m.row_nnz[static_cast<std::size_t>(row)] = k - k0;
    m.b[row] = source[i];
    m.x[row] = p[i];
  }
  outer[0] = 0;
  for (int row = 0; row < rows; ++row) {
    const auto r = static_cast<std::size_t>(row);
    const int from = m.slot[r];
    const int len = m.row_nnz[r];
    std::memmove(inner + outer[row], inner + from, sizeof(int) * static_cast<std::size_t>(len));
    std::memmove(value + outer[row], value + from, sizeof(double) * static_cast<std::size_t>(len));
    m.diag_at[r] += outer[row];
    outer[row + 1] = outer[row] + len;
  }
  for (std::size_t row = static_cast<std::size_t>(rows); row < n; ++row) outer[row + 1] = outer[rows];
  m.a.resizeNonZeros(outer[rows]);

  const PoissonResult r = m.pcg(settings);
  for (std::size_t i = 0; i < n; ++i) p[i] = row_of[i] >= 0 ? m.x[row_of[i]] : 0.0;
  return r;
}

}  // namespace breakwave::bake::mps
