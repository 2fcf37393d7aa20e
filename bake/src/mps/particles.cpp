// Particle arrays: append and count.
#include "breakwave/bake/mps/particles.hpp"

#include <algorithm>

namespace breakwave::bake::mps {

void Particles::reserve(std::size_t count) {
  id.reserve(count);
  type.reserve(count);
  motion.reserve(count);
  x.reserve(count);
  y.reserve(count);
  x0.reserve(count);
  y0.reserve(count);
  vx.reserve(count);
  vy.reserve(count);
  p.reserve(count);
  n.reserve(count);
}

void Particles::push(ParticleType t, double px, double py, std::int32_t wall_motion) {
  id.push_back(static_cast<std::int32_t>(id.size()));
  type.push_back(t);
  motion.push_back(t == ParticleType::fluid ? kStaticWall : wall_motion);
  x.push_back(px);
  y.push_back(py);
  x0.push_back(px);
  y0.push_back(py);
  vx.push_back(0.0);
  vy.push_back(0.0);
  p.push_back(0.0);
  n.push_back(0.0);
}

std::size_t Particles::count(ParticleType t) const {
  return static_cast<std::size_t>(std::count(type.begin(), type.end(), t));
}

}  // namespace breakwave::bake::mps
