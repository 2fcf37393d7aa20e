// Pressure Poisson equation: A p = b with A = -<laplacian> (Koshizuka & Oka 1996 eq. (3)),
// symmetric positive definite once the free-surface particles are Dirichlet p = 0.
// The matrix has one row per particle (rows of dummy and free-surface particles are the
// identity with b = 0), so its size never changes and its storage is reused; only the
// number of non-zeros can grow.
#include "breakwave/bake/mps/pressure_solver.hpp"

#include <Eigen/SparseCore>
#include <cmath>
#include <cstddef>


namespace breakwave::bake::mps {

using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

struct PressureSolver::Impl {
  RowMatrix a;
  Eigen::VectorXd b, x, r, z, d, q, jacobi;
  std::vector<int> row_nnz;
  std::vector<int> l_outer, l_inner;  // IC(0) factor, strictly lower part, rows sorted
  std::vector<double> l_value, l_diag;

  void apply_ic(const Eigen::VectorXd& in, Eigen::VectorXd& out) const;
  PoissonResult pcg(const SolverSettings& settings);
};

PressureSolver::PressureSolver() : impl_(new Impl) {}
PressureSolver::~PressureSolver() { delete impl_; }

namespace {

// Incomplete Cholesky IC(0) of a symmetric CSR matrix with sorted rows: L has the pattern
// of the lower triangle of A. A is an M-matrix here (weakly diagonally dominant, positive
// diagonal, non-positive off-diagonals), for which IC(0) exists.
void factor_ic0(const RowMatrix& a, std::vector<int>& l_outer, std::vector<int>& l_inner, std::vector<double>& l_value,
                std::vector<double>& diag) {
  const int n = static_cast<int>(a.rows());
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* value = a.valuePtr();
  l_outer.resize(static_cast<std::size_t>(n) + 1);
  l_inner.clear();
  l_value.clear();
  diag.resize(static_cast<std::size_t>(n));
  l_outer[0] = 0;
  for (int i = 0; i < n; ++i) {
    const int row_begin = static_cast<int>(l_inner.size());
    double d = 0.0;
    for (int k = outer[i]; k < outer[i + 1]; ++k) {
      const int j = inner[k];
      if (j < i) {
        // L_ij = (A_ij - sum_{m<j} L_im L_jm) / L_jj, a merge of the sorted rows i and j.
        double sum = value[k];
        int pi = row_begin, pj = l_outer[static_cast<std::size_t>(j)];
        const int end_i = static_cast<int>(l_inner.size()), end_j = l_outer[static_cast<std::size_t>(j) + 1];
        while (pi < end_i && pj < end_j) {
          const int ci = l_inner[static_cast<std::size_t>(pi)], cj = l_inner[static_cast<std::size_t>(pj)];
          if (ci == cj) sum -= l_value[static_cast<std::size_t>(pi++)] * l_value[static_cast<std::size_t>(pj++)];
          else if (ci < cj) ++pi;
          else ++pj;
        }
        l_inner.push_back(j);
        l_value.push_back(sum / diag[static_cast<std::size_t>(j)]);
      } else if (j == i) {
        d = value[k];
      }
    }
    for (int k = row_begin; k < static_cast<int>(l_inner.size()); ++k) d -= l_value[static_cast<std::size_t>(k)] * l_value[static_cast<std::size_t>(k)];
    diag[static_cast<std::size_t>(i)] = std::sqrt(d > 1e-300 ? d : 1e-300);
    l_outer[static_cast<std::size_t>(i) + 1] = static_cast<int>(l_inner.size());
  }
}

}  // namespace

// out = (L L^T)^-1 in: forward substitution with L (row storage), then backward with L^T
// (column-oriented sweep over the same rows).
void PressureSolver::Impl::apply_ic(const Eigen::VectorXd& in, Eigen::VectorXd& out) const {
  const int n = static_cast<int>(in.size());
  for (int i = 0; i < n; ++i) {
    double s = in[i];
    for (int k = l_outer[static_cast<std::size_t>(i)]; k < l_outer[static_cast<std::size_t>(i) + 1]; ++k)
      s -= l_value[static_cast<std::size_t>(k)] * out[l_inner[static_cast<std::size_t>(k)]];
    out[i] = s / l_diag[static_cast<std::size_t>(i)];
  }
  for (int i = n - 1; i >= 0; --i) {
    out[i] /= l_diag[static_cast<std::size_t>(i)];
    const double zi = out[i];
    for (int k = l_outer[static_cast<std::size_t>(i)]; k < l_outer[static_cast<std::size_t>(i) + 1]; ++k)
      out[l_inner[static_cast<std::size_t>(k)]] -= l_value[static_cast<std::size_t>(k)] * zi;
  }
}

// Preconditioned conjugate gradient, warm-started from x; stops when |r| <= tol |b|.
PoissonResult PressureSolver::Impl::pcg(const SolverSettings& settings) {
  const bool ic = settings.preconditioner == Preconditioner::incomplete_cholesky;
  if (ic) factor_ic0(a, l_outer, l_inner, l_value, l_diag);
  else jacobi = a.diagonal().cwiseInverse();
  PoissonResult res;
  const double b_norm = b.norm();
  if (b_norm == 0.0) {
    x.setZero();
    res.converged = true;
    return res;
  }
  r.noalias() = b - a * x;
  double r_norm = r.norm();
  const double target = settings.tolerance * b_norm;
  auto precondition = [&](const Eigen::VectorXd& in, Eigen::VectorXd& out) {
    if (ic) apply_ic(in, out);
    else out = jacobi.cwiseProduct(in);
  };
  z.resize(b.size());
  precondition(r, z);
  d = z;
  double rz = r.dot(z);
  int it = 0;
  while (r_norm > target && it < settings.max_iterations) {
    q.noalias() = a * d;
    const double alpha = rz / d.dot(q);
    x += alpha * d;
    r -= alpha * q;
    r_norm = r.norm();
    ++it;
    if (r_norm <= target) break;
    precondition(r, z);
    const double rz_new = r.dot(z);
    d = z + (rz_new / rz) * d;
    rz = rz_new;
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
  const auto n = static_cast<std::int64_t>(particles.size());
  auto unknown = [&](std::size_t i) {
    return particles.type[i] != ParticleType::dummy && surface[i] == 0;
  };

  // Pass 1: the number of non-zeros of each row.
  m.row_nnz.resize(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(static)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    int cnt = 1;
    if (unknown(i)) {
      for (std::int32_t k = neighbours.offset[i]; k < neighbours.offset[i + 1]; ++k) {
        const auto j = static_cast<std::size_t>(neighbours.index[static_cast<std::size_t>(k)]);
        if (unknown(j) && pair_weight[static_cast<std::size_t>(k)] > 0.0) ++cnt;
      }
    }
    m.row_nnz[i] = cnt;
  }
  if (m.a.rows() != n) m.a.resize(n, n);
  int* outer = m.a.outerIndexPtr();
  outer[0] = 0;
  for (std::int64_t i = 0; i < n; ++i) outer[i + 1] = outer[i] + m.row_nnz[static_cast<std::size_t>(i)];
  m.a.resizeNonZeros(outer[n]);  // keeps the allocation when the count does not grow
  int* inner = m.a.innerIndexPtr();
  double* value = m.a.valuePtr();

  // Pass 2: coefficients. Row i: sum_j c w_ij (p_i - p_j) = b_i; Dirichlet neighbours
  // (free surface, p = 0) add to the diagonal only. Column indices ascend within a row
  // because the neighbour list is in cell order, not index order, so sort them.
  m.b.resize(n);
  m.x.resize(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    int k0 = outer[ii];
    if (!unknown(i)) {
      inner[k0] = static_cast<int>(ii);
      value[k0] = 1.0;
      m.b[ii] = 0.0;
      m.x[ii] = 0.0;
      continue;
    }
    double diag = 0.0;
    int k = k0 + 1;
    for (std::int32_t kk = neighbours.offset[i]; kk < neighbours.offset[i + 1]; ++kk) {
      const auto j = static_cast<std::size_t>(neighbours.index[static_cast<std::size_t>(kk)]);
      if (particles.type[j] == ParticleType::dummy) continue;
      const double w = laplacian_coefficient * pair_weight[static_cast<std::size_t>(kk)];
      if (w == 0.0) continue;
      diag += w;
      if (surface[j] == 0) {
        inner[k] = static_cast<int>(j);
        value[k] = -w;
        ++k;
      }
    }
    inner[k0] = static_cast<int>(ii);
    value[k0] = diag;
    // Insertion sort of the row by column (rows are short, about 30 entries).
    for (int a = k0 + 1; a < k; ++a) {
      const int col = inner[a];
      const double val = value[a];
      int b = a - 1;
      while (b >= k0 && inner[b] > col) {
        inner[b + 1] = inner[b];
        value[b + 1] = value[b];
        --b;
      }
      inner[b + 1] = col;
      value[b + 1] = val;
    }
    m.b[ii] = source[i];
    m.x[ii] = p[i];
  }

  const PoissonResult r = m.pcg(settings);
  for (std::int64_t i = 0; i < n; ++i) p[static_cast<std::size_t>(i)] = m.x[i];
  return r;
}

}  // namespace breakwave::bake::mps
