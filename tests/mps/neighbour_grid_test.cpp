// The cell-grid neighbour list equals a brute-force search.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "breakwave/bake/mps/neighbour_grid.hpp"

using namespace breakwave::bake::mps;

TEST(MpsNeighbourGrid, MatchesBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-0.3, 0.5), uy(0.0, 0.2);
  std::vector<double> x(800), y(800);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = ux(rng);
    y[i] = uy(rng);
  }
  NeighbourGrid grid;
  NeighbourList list;
  const double radius = 0.031;
  for (int rebuild = 0; rebuild < 2; ++rebuild) {  // the second build reuses the buffers
    grid.build(x, y, radius, list);
    ASSERT_EQ(list.offset.size(), x.size() + 1);
    for (std::size_t i = 0; i < x.size(); ++i) {
      std::vector<int> got(list.index.begin() + list.offset[i], list.index.begin() + list.offset[i + 1]);
      std::vector<int> want;
      for (std::size_t j = 0; j < x.size(); ++j)
        if (j != i && (x[j] - x[i]) * (x[j] - x[i]) + (y[j] - y[i]) * (y[j] - y[i]) < radius * radius)
          want.push_back(static_cast<int>(j));
      std::sort(got.begin(), got.end());
      ASSERT_EQ(got, want) << "particle " << i;
    }
    for (auto& v : x) v += 0.001;
  }
}

TEST(MpsNeighbourGrid, CellOrderIsAPermutation) {
  std::vector<double> x{0.5, 0.0, 0.25, 0.1}, y{0.0, 0.0, 0.3, 0.0};
  NeighbourGrid grid;
  std::vector<std::int32_t> order;
  grid.cell_order(x, y, 0.1, order);
  std::vector<std::int32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<std::int32_t>{0, 1, 2, 3}));
  EXPECT_EQ(order.back(), 2);  // the highest cell row comes last
}
