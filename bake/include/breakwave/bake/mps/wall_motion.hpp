// Prescribed wall motion: a piston wavemaker X(t) = (S/2) sin(omega t) with a smooth ramp.
#pragma once

namespace breakwave::bake::mps {

struct PistonMotion {
  double stroke = 0.0;     // S [m], full peak-to-peak excursion
  double period = 1.0;     // T [s]
  double ramp_time = 0.0;  // [s] the amplitude grows as a half-cosine from 0 to 1
  double start_time = 0.0; // [s] the paddle is still before this (spin-up)

  // Displacement X(t) and velocity dX/dt of the paddle. The ramp multiplies the
  // displacement, so the velocity includes its derivative and X is C1 at every time.
  double displacement(double t) const;
  double velocity(double t) const;
};

}  // namespace breakwave::bake::mps
