// Splash candidates (the seed paper's section 4): fluid particles that may become spray.
#pragma once

#include <vector>

#include "breakwave/asset.hpp"
#include "breakwave/bake/particle_frame.hpp"
#include "breakwave/status.hpp"

namespace breakwave::bake {

struct SplashSettings {
  // The largest n/n0 threshold the runtime may use to turn a particle into spray: the asset
  // keeps every fluid particle below it, so the runtime can pick any threshold up to this.
  float max_density_ratio = 0.8f;
};

// Writes the fluid particles of `frame` with n/n0 < max_density_ratio into `out` (cleared
// first), sorted by id, with position and speed |v|. Inconsistent arrays, a non-finite value
// on a fluid particle or a threshold outside (0, 1] give invalid_argument, `out` empty.
Status select_splash(const ParticleFrame& frame, const SplashSettings& settings,
                     std::vector<SplashParticle>& out);

}  // namespace breakwave::bake
