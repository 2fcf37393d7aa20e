// Splash candidates (the seed paper's section 4): fluid particles that may become spray.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "breakwave/asset.hpp"
#include "breakwave/bake/particle_frame.hpp"
#include "breakwave/status.hpp"

namespace breakwave::bake {

struct SplashSettings {
  // The largest n/n0 threshold the runtime may use to turn a particle into spray: the asset
  // keeps every candidate below it, so the runtime can pick any threshold up to this. 0.95 is
  // the runtime's default per-line threshold_max (thresholds 0.80 - 0.95): the bake keeps what
  // the runtime may need and the runtime's per-line thresholds decide.
  float max_density_ratio = 0.95f;
  // Airborne only: a candidate closer than clearance x l0 to a particle of the water body or
  // to a wall or dummy particle is left out. Without it a fifth of the default beach's
  // candidates lay on the sand (the thin run-up sheet, which the body leaves out) and more
  // sat on the water's surface; the runtime drew them as white sprites there. 0: off.
  float clearance = 1.5f;
};

// Writes the splash candidates of `frame` into `out` (cleared first), sorted by id, with
// position and velocity: the fluid particles outside the water body (`in_body[k] == 0`,
// one byte per particle, OutlineExtractor::body()) whose n/n0 is below max_density_ratio.
// Why not n/n0 alone: the free-surface row of an MPS body sits at n/n0 0.5 - 0.95, so a
// limit of 0.8 takes in about half the row (90 of the default beach's ~165 surface particles
// per frame), while airborne particles spread over 0 - 1 (a lone one near 0, a droplet's
// higher). Outside the body: about 20 per frame (tests/bake/beach_validation_test.cpp), fewer
// once those touching the body or a wall are left out (SplashSettings::clearance, with the
// frame's l0). Inconsistent arrays, a mask of another size, a non-finite value on a fluid
// particle, a threshold outside (0, 1], a negative clearance or, with a clearance, a frame
// without a positive l0 give invalid_argument, `out` empty.
Status select_splash(const ParticleFrame& frame, const SplashSettings& settings,
                     std::span<const uint8_t> in_body, std::vector<SplashParticle>& out);

}  // namespace breakwave::bake
