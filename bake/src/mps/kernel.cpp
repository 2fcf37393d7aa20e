// n0 and lambda of a particle in the middle of a full square lattice.
#include "breakwave/bake/mps/kernel.hpp"

#include <cmath>

namespace breakwave::bake::mps {

LatticeConstants lattice_constants(double l0, double re_density, double re_laplacian) {
  LatticeConstants c;
  const double rn = re_density * l0;
  const double rl = re_laplacian * l0;
  const int reach = static_cast<int>(std::ceil(std::max(re_density, re_laplacian))) + 1;
  double sum_wr2 = 0.0;
  for (int i = -reach; i <= reach; ++i) {
    for (int j = -reach; j <= reach; ++j) {
      if (i == 0 && j == 0) continue;
      const double r = l0 * std::sqrt(double(i * i + j * j));
      const double wn = weight(r, rn);
      const double wl = weight(r, rl);
      c.n0_density += wn;
      if (wn > 0.0) ++c.neighbours_density;
      c.n0_laplacian += wl;
      sum_wr2 += wl * r * r;
    }
  }
  c.lambda = sum_wr2 / c.n0_laplacian;  // eq. (4)
  return c;
}

}  // namespace breakwave::bake::mps
