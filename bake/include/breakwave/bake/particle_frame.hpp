// One recorded instant of a 2D particle simulation, as the bake pipeline reads it.
//
// The pipeline (outline extraction, splash selection, recorder) depends only on this
// struct, not on the solver, so any particle source can feed it. Structure of arrays:
// particle k is (id[k], type[k], x[k], y[k], vx[k], vy[k], density_ratio[k]).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace breakwave::bake {

enum class ParticleType : uint8_t {
  fluid = 0,
  wall = 1,   // solid boundary particles (bed, beach, wharf, paddle)
  dummy = 2,  // solid particles behind the wall layer (no pressure solve)
};

struct ParticleFrame {
  double time = 0;             // simulated time [s]
  double wavemaker_phase = 0;  // omega * t of the piston, radians (any range; wrapped on use)
  double l0 = 0;               // initial particle spacing [m]

  std::vector<uint32_t> id;             // stable across frames
  std::vector<ParticleType> type;
  std::vector<float> x, y;              // position [m]
  std::vector<float> vx, vy;            // velocity [m/s]
  std::vector<float> density_ratio;     // particle number density n / n0

  size_t size() const { return id.size(); }
  // Resizes every array to n (keeps capacity, so a reused frame does not reallocate).
  void resize(size_t n) {
    id.resize(n);
    type.resize(n);
    x.resize(n);
    y.resize(n);
    vx.resize(n);
    vy.resize(n);
    density_ratio.resize(n);
  }
  // True when every array has the same length.
  bool consistent() const {
    const size_t n = id.size();
    return type.size() == n && x.size() == n && y.size() == n && vx.size() == n &&
           vy.size() == n && density_ratio.size() == n;
  }
};

}  // namespace breakwave::bake
