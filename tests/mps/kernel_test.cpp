// Weight function and lattice constants against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "breakwave/bake/mps/kernel.hpp"

using breakwave::bake::mps::inverse_distance;
using breakwave::bake::mps::lattice_constants;
using breakwave::bake::mps::weight;
using breakwave::bake::mps::weight_inverse;

TEST(MpsKernel, WeightIsKoshizukaOka) {
  EXPECT_DOUBLE_EQ(weight(1.0, 2.1), 1.1);
  EXPECT_DOUBLE_EQ(weight(2.1, 2.1), 0.0);
  EXPECT_DOUBLE_EQ(weight(3.0, 2.1), 0.0);
  EXPECT_DOUBLE_EQ(weight(0.0, 2.1), 0.0);  // a particle is not its own neighbour
}

// The branch-free form the solver's pair loops use gives the same weight to rounding, 0 from
// r = re on and 0 for two particles on one spot.
TEST(MpsKernel, WeightFromInverseDistanceMatches) {
  for (const double re : {0.021, 0.031}) {
    for (int k = 0; k <= 500; ++k) {
      const double r = 1e-4 * k;
      const double dx = 0.6 * r, dy = -0.8 * r;  // the pair's distance is r to rounding
      const double w = weight_inverse(inverse_distance(dx, dy), re);
      EXPECT_NEAR(w, weight(std::sqrt(dx * dx + dy * dy), re), 1e-12 * (1.0 + w)) << "r = " << r << ", re = " << re;
      if (r > re * (1.0 + 1e-12)) {
        EXPECT_EQ(w, 0.0) << "r = " << r;
      }
    }
    EXPECT_EQ(weight_inverse(inverse_distance(0.0, 0.0), re), 0.0);
  }
  EXPECT_EQ(inverse_distance(0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(inverse_distance(3.0, 4.0), 0.2);
}

TEST(MpsKernel, LatticeN0ForRe21) {
  // re = 2.1 l0 reaches the 12 lattice neighbours at distance 1, sqrt 2 and 2.
  const double expected = 4 * (2.1 - 1) + 4 * (2.1 / std::sqrt(2.0) - 1) + 4 * (2.1 / 2 - 1);
  const auto c = lattice_constants(0.01, 2.1, 2.1);
  EXPECT_NEAR(c.n0_density, expected, 1e-12);
  EXPECT_EQ(c.neighbours_density, 12);
  // lambda = sum w r^2 / sum w, here in units of l0^2 times l0^2.
  const double num = 4 * 1.1 * 1 + 4 * (2.1 / std::sqrt(2.0) - 1) * 2 + 4 * 0.05 * 4;
  EXPECT_NEAR(c.lambda, num / expected * 1e-4, 1e-16);
}

TEST(MpsKernel, LargerRadiusHasMoreNeighbours) {
  const auto a = lattice_constants(0.01, 2.1, 3.1);
  const auto b = lattice_constants(0.01, 2.1, 4.0);
  EXPECT_GT(b.n0_laplacian, a.n0_laplacian);
  EXPECT_GT(a.lambda, 0.0);
  EXPECT_DOUBLE_EQ(a.n0_density, b.n0_density);
}
