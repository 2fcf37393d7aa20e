// The cell-grid neighbour list equals a brute-force search, for any thread count.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <new>
#include <random>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "breakwave/bake/mps/neighbour_grid.hpp"

using namespace breakwave::bake::mps;

namespace {

// Points on a square lattice of spacing 0.01, row by row.
void lattice(int columns, int rows, std::vector<double>& x, std::vector<double>& y) {
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      x.push_back(0.01 * i);
      y.push_back(0.01 * j);
    }
}

// The particles closer than radius to particle i, in index order, by testing every one.
std::vector<int> brute_force_neighbours(const std::vector<double>& x, const std::vector<double>& y,
                                        std::size_t i, double radius) {
  std::vector<int> near;
  for (std::size_t j = 0; j < x.size(); ++j)
    if (j != i && (x[j] - x[i]) * (x[j] - x[i]) + (y[j] - y[i]) * (y[j] - y[i]) < radius * radius)
      near.push_back(static_cast<int>(j));
  return near;
}

}  // namespace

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
      std::vector<int> got(list.index.begin() + list.offset[i],
                           list.index.begin() + list.offset[i + 1]);
      const std::vector<int> want = brute_force_neighbours(x, y, i, radius);
      std::sort(got.begin(), got.end());
      ASSERT_EQ(got, want) << "particle " << i;
      // Each entry carries the pair's offset, the very doubles x_j - x_i, y_j - y_i.
      for (auto k = static_cast<std::size_t>(list.offset[i]);
           k < static_cast<std::size_t>(list.offset[i + 1]); ++k) {
        const auto j = static_cast<std::size_t>(list.index[k]);
        ASSERT_EQ(list.dx[k], x[j] - x[i]) << "particle " << i << ", neighbour " << j;
        ASSERT_EQ(list.dy[k], y[j] - y[i]) << "particle " << i << ", neighbour " << j;
      }
    }
    for (auto& v : x) v += 0.001;
  }
}

// On a lattice, with the radius just over and just under a lattice distance (pairs exactly
// on the edge of the circle, points on cell boundaries), the list is the brute-force one.
TEST(MpsNeighbourGrid, LatticePairsAtTheRadiusMatchBruteForce) {
  for (const double radius :
       {0.02 + 1e-12, 0.02 - 1e-12, std::sqrt(0.0002) + 1e-12, std::hypot(0.02, 0.01) + 1e-12}) {
    std::vector<double> x, y;
    lattice(15, 12, x, y);
    NeighbourGrid grid;
    NeighbourList list;
    grid.build(x, y, radius, list);
    for (std::size_t i = 0; i < x.size(); ++i) {
      std::vector<int> got(list.index.begin() + list.offset[i],
                           list.index.begin() + list.offset[i + 1]);
      const std::vector<int> want = brute_force_neighbours(x, y, i, radius);
      std::sort(got.begin(), got.end());
      ASSERT_EQ(got, want) << "particle " << i << ", radius " << radius;
    }
    EXPECT_GT(list.index.size(), 4 * x.size());
  }
}

// The builder writes into the index array's spare length and cuts it to the pair count:
// a sparse build after a dense one, and a denser one after that, must still be exact.
TEST(MpsNeighbourGrid, RebuildsAfterThePairCountShrinksAndGrows) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> x(600), y(600);
  const double radius = 0.031;
  NeighbourGrid grid;
  NeighbourList list;
  for (const double span : {0.1, 1.0, 0.05}) {
    for (std::size_t i = 0; i < x.size(); ++i) {
      x[i] = span * unit(rng);
      y[i] = span * unit(rng);
    }
    grid.build(x, y, radius, list);
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const std::vector<int> want = brute_force_neighbours(x, y, i, radius);
      std::vector<int> got(list.index.begin() + list.offset[i],
                           list.index.begin() + list.offset[i + 1]);
      std::sort(got.begin(), got.end());
      ASSERT_EQ(got, want) << "span " << span << ", particle " << i;
      pairs += want.size();
    }
    EXPECT_EQ(list.index.size(), pairs) << "span " << span;
    EXPECT_EQ(list.dx.size(), pairs) << "span " << span;
    EXPECT_EQ(list.dy.size(), pairs) << "span " << span;
  }
}

// Particles already in cell order (as after the solver's reordering) get their neighbours
// in ascending index order: the pressure matrix rows then need almost no sorting.
TEST(MpsNeighbourGrid, CellOrderedParticlesListAscending) {
  std::vector<double> x, y;
  lattice(30, 20, x, y);
  NeighbourGrid grid;
  std::vector<std::int32_t> order;
  grid.cell_order(x, y, 0.031, order);
  std::vector<double> sx, sy;
  for (const std::int32_t k : order) {
    sx.push_back(x[static_cast<std::size_t>(k)]);
    sy.push_back(y[static_cast<std::size_t>(k)]);
  }
  NeighbourList list;
  grid.build(sx, sy, 0.031, list);
  for (std::size_t i = 0; i < sx.size(); ++i) {
    ASSERT_GT(list.offset[i + 1], list.offset[i]);
    EXPECT_TRUE(std::is_sorted(list.index.begin() + list.offset[i],
                               list.index.begin() + list.offset[i + 1]))
        << "particle " << i;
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

// Rows only for the flagged particles: theirs are the full rows (the unflagged particles
// still among their neighbours), the others' rows are empty; on 1 and 2 threads.
TEST(MpsNeighbourGrid, RowsOnlyForListedParticles) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(0.0, 0.6), uy(0.0, 0.3);
  std::vector<double> x(3000), y(3000);
  std::vector<std::uint8_t> listed(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = ux(rng);
    y[i] = uy(rng);
    listed[i] = i % 3 != 0 ? 1 : 0;
  }
  NeighbourGrid grid;
  NeighbourList all, some;
  grid.build(x, y, 0.031, all);
#ifdef _OPENMP
  const int saved = omp_get_max_threads();
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
#endif
    grid.build(x, y, 0.031, listed, some);
    std::size_t unlisted_neighbours = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto begin = some.index.begin() + some.offset[i],
                 end = some.index.begin() + some.offset[i + 1];
      if (listed[i] == 0) {
        ASSERT_EQ(begin, end) << "particle " << i;
        continue;
      }
      const std::vector<int> want(all.index.begin() + all.offset[i],
                                  all.index.begin() + all.offset[i + 1]);
      ASSERT_EQ(std::vector<int>(begin, end), want) << "particle " << i;
      for (auto k = static_cast<std::size_t>(some.offset[i]);
           k < static_cast<std::size_t>(some.offset[i + 1]); ++k) {
        ASSERT_EQ(some.dx[k], x[static_cast<std::size_t>(some.index[k])] - x[i]);
        unlisted_neighbours += listed[static_cast<std::size_t>(some.index[k])] == 0 ? 1 : 0;
      }
    }
    EXPECT_GT(unlisted_neighbours, x.size());
#ifdef _OPENMP
  }
  omp_set_num_threads(saved);
#endif
}

#ifdef _OPENMP
// Threads list ranges of particles into buffers that are joined in order: the list must be
// the one-thread list, entry for entry.
TEST(MpsNeighbourGrid, SameListForAnyThreadCount) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(0.0, 0.6), uy(0.0, 0.3);
  std::vector<double> x(5000), y(5000);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = ux(rng);
    y[i] = uy(rng);
  }
  const int saved = omp_get_max_threads();
  NeighbourGrid grid;
  NeighbourList one, other;
  omp_set_num_threads(1);
  grid.build(x, y, 0.031, one);
  for (const int threads : {2, 3}) {
    omp_set_num_threads(threads);
    grid.build(x, y, 0.031, other);
    EXPECT_EQ(other.offset, one.offset) << threads << " threads";
    EXPECT_EQ(other.index, one.index) << threads << " threads";
    EXPECT_EQ(other.dx, one.dx) << threads << " threads";
    EXPECT_EQ(other.dy, one.dy) << threads << " threads";
  }
  omp_set_num_threads(saved);
  EXPECT_GT(one.index.size(), 10 * x.size());  // a dense enough cloud to test anything
}

// The solver builds inside its own parallel region, every thread of the team calling
// build(): the list must be the one-thread list, and stay so when the next build in the
// same region reuses the buffers of a list with other pairs.
TEST(MpsNeighbourGrid, SameListWhenTheTeamBuildsIt) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(0.0, 0.6), uy(0.0, 0.3);
  std::vector<double> x(5000), y(5000), x2(5000);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = ux(rng);
    y[i] = uy(rng);
    x2[i] = 0.5 * x[i];  // denser: more pairs than the first list
  }
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  NeighbourGrid serial;
  NeighbourList want, want2;
  serial.build(x, y, 0.031, want);
  serial.build(x2, y, 0.031, want2);
  for (const int threads : {2, 3}) {
    NeighbourGrid grid;
    NeighbourList got, got2;
#pragma omp parallel num_threads(threads)
    {
      grid.build(x, y, 0.031, got);
#pragma omp single
      got2 = got;  // a copy taken between the builds, by one thread
      grid.build(x2, y, 0.031, got);
    }
    EXPECT_EQ(got2.offset, want.offset) << threads << " threads";
    EXPECT_EQ(got2.index, want.index) << threads << " threads";
    EXPECT_EQ(got2.dx, want.dx) << threads << " threads";
    EXPECT_EQ(got.offset, want2.offset) << threads << " threads";
    EXPECT_EQ(got.index, want2.index) << threads << " threads";
    EXPECT_EQ(got.dy, want2.dy) << threads << " threads";
    EXPECT_EQ(got.order, want2.order) << threads << " threads";
  }
  omp_set_num_threads(saved);
  EXPECT_GT(want2.index.size(), want.index.size());
}
#endif

#if !defined(__SANITIZE_ADDRESS__)
// 20,000 particles at one point: 4e8 pairs (8 GB) under an address-space cap. Inside a
// team the bad_alloc is caught where it happens (an exception leaving an OpenMP construct
// aborts): every thread returns, the list is empty and out_of_memory() says so; outside a
// team build() throws std::bad_alloc once its own region has closed. (Not under ASan, whose
// shadow memory needs terabytes of address space.)
TEST(MpsNeighbourGrid, OutOfMemoryIsCaughtInsideTheTeam) {
  const std::vector<double> x(20000, 0.5), y(20000, 0.5);
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_AS, &saved), 0);
  std::ifstream statm("/proc/self/statm");
  std::uint64_t pages = 0;
  statm >> pages;
  rlimit cap = saved;
  cap.rlim_cur = pages * std::uint64_t(sysconf(_SC_PAGESIZE)) + (std::uint64_t(256) << 20);
  NeighbourList list;
  NeighbourGrid team_grid, own_grid;
  bool threw = false;
#ifdef _OPENMP
  // Start the team before the cap: thread stacks are not what this is about.
#pragma omp parallel num_threads(2)
  { (void)omp_get_thread_num(); }
#endif
  ASSERT_EQ(setrlimit(RLIMIT_AS, &cap), 0);
#pragma omp parallel num_threads(2)
  team_grid.build(x, y, 1.0, list);
  try {
    own_grid.build(x, y, 1.0, list);
  } catch (const std::bad_alloc&) {
    threw = true;
  }
  ASSERT_EQ(setrlimit(RLIMIT_AS, &saved), 0);
  EXPECT_TRUE(team_grid.out_of_memory());
  EXPECT_TRUE(list.index.empty());
  EXPECT_TRUE(
      std::all_of(list.offset.begin(), list.offset.end(), [](std::int32_t o) { return o == 0; }));
  EXPECT_TRUE(threw);
  EXPECT_TRUE(own_grid.out_of_memory());
  // Memory back: a new grid lists a small lattice as a brute-force search does.
  std::vector<double> lx, ly;
  lattice(10, 10, lx, ly);
  NeighbourGrid fresh;
  fresh.build(lx, ly, 0.021, list);
  EXPECT_FALSE(fresh.out_of_memory());
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < lx.size(); ++i)
    pairs += brute_force_neighbours(lx, ly, i, 0.021).size();
  EXPECT_EQ(list.index.size(), pairs);
}
#endif
