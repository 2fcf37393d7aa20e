// Particles of the 2D MPS solver, stored as structure-of-arrays in double precision.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace breakwave::bake::mps {

// Fluid particles carry the flow; wall particles get a pressure equation so the fluid
// next to a wall feels it; dummy-wall particles only complete the number density of the
// wall layers and have no pressure equation (Koshizuka & Oka 1996).
enum class ParticleType : std::uint8_t { fluid = 0, wall = 1, dummy = 2 };

// Index into the solver's list of wall motions; static walls use kStaticWall.
inline constexpr std::int32_t kStaticWall = -1;

struct Particles {
  std::vector<std::int32_t> id;       // stable through reordering
  std::vector<ParticleType> type;
  std::vector<std::int32_t> motion;   // wall motion index or kStaticWall
  std::vector<double> x, y;           // position [m]
  std::vector<double> x0, y0;         // position at t = 0 (moving walls follow x0 + X(t))
  std::vector<double> vx, vy;         // velocity [m/s]
  std::vector<double> p;              // pressure [Pa]
  std::vector<double> n;              // number density (re for density) after the last step

  std::size_t size() const { return id.size(); }
  void reserve(std::size_t count);
  void push(ParticleType t, double px, double py, std::int32_t wall_motion = kStaticWall);
  std::size_t count(ParticleType t) const;
};

}  // namespace breakwave::bake::mps
