// The pressure Poisson solve on a lattice block: the returned pressure meets the tolerance
// on the true residual of A p = b (A rebuilt here from its definition, not from the
// solver's matrix), free-surface and dummy particles get p = 0, a warm start from the
// solution needs no iteration, and one, two or three threads give the same bits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "breakwave/bake/mps/kernel.hpp"
#include "breakwave/bake/mps/neighbour_grid.hpp"
#include "breakwave/bake/mps/particles.hpp"
#include "breakwave/bake/mps/pressure_solver.hpp"
#include "breakwave/bake/mps/solver_settings.hpp"

using namespace breakwave::bake::mps;

namespace {

constexpr Preconditioner kPreconditioners[] = {Preconditioner::incomplete_cholesky, Preconditioner::jacobi,
                                               Preconditioner::modified_incomplete_cholesky};

// A block of fluid (16 x 12 unless told) on a floor of one wall and two dummy rows; the top
// fluid row is the free surface. b varies over the block so that p is not a multiple of one
// mode.
struct Problem {
  Particles particles;
  NeighbourList neighbours;
  std::vector<double> weight_l;
  std::vector<std::uint8_t> surface;
  std::vector<double> source;
  double c = 0.0;

  explicit Problem(int columns = 16) {
    const double l0 = 0.01;
    for (int row = -3; row < 12; ++row)
      for (int col = 0; col < columns; ++col) {
        const ParticleType t = row >= 0 ? ParticleType::fluid : row == -1 ? ParticleType::wall : ParticleType::dummy;
        particles.push(t, l0 * col, l0 * row);
        surface.push_back(row == 11 ? 1 : 0);
      }
    const double re = 3.1 * l0;
    NeighbourGrid grid;
    grid.build(particles.x, particles.y, re, neighbours);
    weight_l.resize(neighbours.index.size());
    for (std::size_t k = 0; k < weight_l.size(); ++k)
      weight_l[k] = weight(std::hypot(neighbours.dx[k], neighbours.dy[k]), re);
    c = 2.0 * 2.0 / (l0 * l0);  // any positive scale
    for (std::size_t i = 0; i < particles.size(); ++i)
      source.push_back(1000.0 * (1.0 + 0.3 * std::sin(7.0 * particles.x[i]) + 0.5 * particles.y[i]));
  }

  bool unknown(std::size_t i) const { return particles.type[i] != ParticleType::dummy && surface[i] == 0; }

  // |b - A p| and |b| over the unknowns, A p from eq. (3): sum_j c w_ij (p_i - p_j) over
  // the non-dummy neighbours, p_j = 0 on the free surface.
  void residual(const std::vector<double>& p, double& r_norm, double& b_norm) const {
    double rr = 0.0, bb = 0.0;
    for (std::size_t i = 0; i < particles.size(); ++i) {
      if (!unknown(i)) continue;
      double ap = 0.0;
      for (std::int32_t k = neighbours.offset[i]; k < neighbours.offset[i + 1]; ++k) {
        const auto j = static_cast<std::size_t>(neighbours.index[static_cast<std::size_t>(k)]);
        if (particles.type[j] == ParticleType::dummy) continue;
        ap += c * weight_l[static_cast<std::size_t>(k)] * (p[i] - (unknown(j) ? p[j] : 0.0));
      }
      rr += (source[i] - ap) * (source[i] - ap);
      bb += source[i] * source[i];
    }
    r_norm = std::sqrt(rr);
    b_norm = std::sqrt(bb);
  }
};

}  // namespace

TEST(MpsPressureSolver, MeetsToleranceOnTrueResidual) {
  const Problem pb;
  for (const Preconditioner pc : kPreconditioners) {
    SolverSettings settings;
    settings.tolerance = 1e-8;
    settings.preconditioner = pc;
    PressureSolver solver;
    std::vector<double> p(pb.particles.size(), 0.0);
    const PoissonResult res = solver.solve(pb.particles, pb.neighbours, pb.weight_l, pb.surface, pb.source, pb.c, settings, p);
    ASSERT_TRUE(res.converged);
    EXPECT_GT(res.iterations, 0);
    EXPECT_LE(res.error, settings.tolerance);
    double r_norm = 0.0, b_norm = 0.0;
    pb.residual(p, r_norm, b_norm);
    // The recursive residual that stopped CG drifts from the true one only by rounding.
    EXPECT_LE(r_norm, 1.5 * settings.tolerance * b_norm);
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!pb.unknown(i)) {
        EXPECT_EQ(p[i], 0.0) << "particle " << i;
      }
    }
  }
}

TEST(MpsPressureSolver, IncompleteCholeskyNeedsFewerIterationsThanJacobi) {
  const Problem pb;
  int iterations[3] = {};
  for (const Preconditioner pc : kPreconditioners) {
    SolverSettings settings;
    settings.preconditioner = pc;
    PressureSolver solver;
    std::vector<double> p(pb.particles.size(), 0.0);
    const PoissonResult res = solver.solve(pb.particles, pb.neighbours, pb.weight_l, pb.surface, pb.source, pb.c, settings, p);
    ASSERT_TRUE(res.converged);
    iterations[static_cast<int>(pc)] = res.iterations;
  }
  const int jacobi = iterations[static_cast<int>(Preconditioner::jacobi)];
  EXPECT_LT(iterations[static_cast<int>(Preconditioner::incomplete_cholesky)], jacobi);
  EXPECT_LT(iterations[static_cast<int>(Preconditioner::modified_incomplete_cholesky)], jacobi);
}

TEST(MpsPressureSolver, WarmStartFromSolutionNeedsNoIteration) {
  const Problem pb;
  SolverSettings settings;
  PressureSolver solver;
  std::vector<double> p(pb.particles.size(), 0.0);
  ASSERT_TRUE(solver.solve(pb.particles, pb.neighbours, pb.weight_l, pb.surface, pb.source, pb.c, settings, p).converged);
  const std::vector<double> first = p;
  // A tighter first solve makes the second start below the (looser) tolerance.
  settings.tolerance = 1e-3;
  const PoissonResult again = solver.solve(pb.particles, pb.neighbours, pb.weight_l, pb.surface, pb.source, pb.c, settings, p);
  EXPECT_TRUE(again.converged);
  EXPECT_EQ(again.iterations, 0);
  EXPECT_EQ(p, first);
}

#ifdef _OPENMP
// One, two or three threads (the assembly splits its rows between them) must give the
// same pressure bit for bit, and with it the same iterations, for every preconditioner and
// also when the solve stops at max_iterations; the wide block has about 1200 rows.
TEST(MpsPressureSolver, ResultDoesNotDependOnThreadCount) {
  const int saved = omp_get_max_threads();
  for (const int columns : {16, 100})
  for (const Preconditioner pc : kPreconditioners) {
    const Problem pb(columns);
    for (const int max_iterations : {2000, 3}) {
      SolverSettings settings;
      settings.tolerance = 1e-10;
      settings.preconditioner = pc;
      settings.max_iterations = max_iterations;
      std::vector<double> p[3];
      PoissonResult res[3];
      for (int t = 0; t < 3; ++t) {
        omp_set_num_threads(t + 1);
        PressureSolver solver;
        p[t].assign(pb.particles.size(), 0.0);
        res[t] = solver.solve(pb.particles, pb.neighbours, pb.weight_l, pb.surface, pb.source, pb.c, settings, p[t]);
        // A second solve from the first one's pressure (the warm start of the next step).
        std::vector<double> b2 = pb.source;
        for (double& v : b2) v *= 1.1;
        res[t] = solver.solve(pb.particles, pb.neighbours, pb.weight_l, pb.surface, b2, pb.c, settings, p[t]);
      }
      omp_set_num_threads(saved);
      EXPECT_EQ(res[0].converged, max_iterations == 2000);
      for (int t = 1; t < 3; ++t) {
        EXPECT_EQ(res[t].iterations, res[0].iterations);
        EXPECT_EQ(res[t].converged, res[0].converged);
        EXPECT_EQ(res[t].error, res[0].error);
        ASSERT_EQ(p[t], p[0]) << (t + 1) << " threads, " << columns << " columns";
      }
    }
  }
}
#endif
