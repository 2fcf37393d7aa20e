// What the recorder keeps of each stored frame: the reduced data the loop finder and the
// asset builder need, not the particles themselves.
#pragma once

#include <vector>

#include "breakwave/asset.hpp"
#include "breakwave/bake/particle_frame.hpp"

namespace breakwave::bake {

struct RecordedFrame {
  double time = 0;                       // simulated time of the step it was taken at [s]
  double wavemaker_phase = 0;            // omega * t [rad], as the source reported it
  std::vector<Vec2f> outline;            // smoothed top outline, paddle -> shore
  std::vector<SplashParticle> splash;    // splash candidates, sorted by id
};

struct Recording {
  double l0 = 0;                         // particle spacing [m]
  double frame_interval = 0;             // nominal time between frames [s]
  std::vector<RecordedFrame> frames;
  std::vector<ParticleFrame> particles;  // raw frames, only with RecorderSettings::keep_particles
};

}  // namespace breakwave::bake
