// Piston path: still before the start, a smooth ramp, the full stroke after it, and a
// velocity that is the derivative of the displacement.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "breakwave/bake/mps/wall_motion.hpp"

using breakwave::bake::mps::PistonMotion;

TEST(MpsPiston, RampAndStroke) {
  PistonMotion m{0.05, 1.0, 2.0, 0.5};
  EXPECT_EQ(m.displacement(0.2), 0.0);
  EXPECT_EQ(m.velocity(0.2), 0.0);
  // After the ramp: X = (S/2) sin(omega (t - start)).
  for (double t = 2.6; t < 5.0; t += 0.1)
    EXPECT_NEAR(m.displacement(t), 0.025 * std::sin(2 * std::numbers::pi * (t - 0.5)), 1e-12);
  double peak = 0.0;
  for (double t = 0.0; t < 2.5; t += 0.001) peak = std::max(peak, std::abs(m.displacement(t)));
  EXPECT_LT(peak, 0.025);
}

TEST(MpsPiston, VelocityIsDerivative) {
  PistonMotion m{0.05, 1.3, 2.0, 0.0};
  const double h = 1e-6;
  for (double t = 0.01; t < 4.0; t += 0.037) {
    const double fd = (m.displacement(t + h) - m.displacement(t - h)) / (2 * h);
    EXPECT_NEAR(m.velocity(t), fd, 1e-6) << "t = " << t;
  }
}
