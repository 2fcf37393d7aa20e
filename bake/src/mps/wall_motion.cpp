// Piston wavemaker path X(t) = r(t) (S/2) sin(omega t), r a half-cosine ramp from 0 to 1.
#include "breakwave/bake/mps/wall_motion.hpp"

#include <cmath>
#include <numbers>

namespace breakwave::bake::mps {
namespace {

// Ramp r(s) and dr/ds for s = time since start: 0.5 (1 - cos(pi s / ramp)), C1 at both ends.
void ramp(double s, double ramp_time, double& r, double& dr) {
  if (s <= 0.0) {
    r = 0.0;
    dr = 0.0;
  } else if (ramp_time <= 0.0 || s >= ramp_time) {
    r = 1.0;
    dr = 0.0;
  } else {
    const double a = std::numbers::pi / ramp_time;
    r = 0.5 * (1.0 - std::cos(a * s));
    dr = 0.5 * a * std::sin(a * s);
  }
}

}  // namespace

double PistonMotion::displacement(double t) const {
  const double s = t - start_time;
  double r = 0.0, dr = 0.0;
  ramp(s, ramp_time, r, dr);
  const double omega = 2.0 * std::numbers::pi / period;
  return r * 0.5 * stroke * std::sin(omega * std::max(s, 0.0));
}

double PistonMotion::velocity(double t) const {
  const double s = t - start_time;
  if (s <= 0.0) return 0.0;
  double r = 0.0, dr = 0.0;
  ramp(s, ramp_time, r, dr);
  const double omega = 2.0 * std::numbers::pi / period;
  return 0.5 * stroke * (dr * std::sin(omega * s) + r * omega * std::cos(omega * s));
}

}  // namespace breakwave::bake::mps
