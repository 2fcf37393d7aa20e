// The MPS weight function and the initial-lattice constants n0 and lambda.
#pragma once

namespace breakwave::bake::mps {

// Koshizuka & Oka 1996 eq. (1): w(r) = re/r - 1 for 0 < r < re, else 0.
inline double weight(double r, double re) { return (r > 0.0 && r < re) ? re / r - 1.0 : 0.0; }

// Constants of a particle inside a full square lattice of spacing l0.
struct LatticeConstants {
  double n0_density = 0.0;    // sum of w(re_density) over the lattice neighbours
  double n0_laplacian = 0.0;  // sum of w(re_laplacian)
  double lambda = 0.0;        // eq. (4): sum w r^2 / sum w, with re_laplacian
  int neighbours_density = 0; // lattice neighbours inside re_density
};

LatticeConstants lattice_constants(double l0, double re_density, double re_laplacian);

}  // namespace breakwave::bake::mps
