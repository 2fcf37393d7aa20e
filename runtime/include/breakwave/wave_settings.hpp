// The settings of a WaveInstance, with their documented defaults (default_wave_settings()).
// Public: a game fills these in; the classes that use them are internal to the runtime.
#pragma once

#include <array>
#include <cstdint>

#include "breakwave/resource_limits.hpp"

namespace breakwave {

struct NoiseSettings {
  float beta = 2.0f;      // spectral exponent: power ~ 1/f^beta, 0 (white) .. 4; H = (beta-1)/2
  uint32_t octaves = 16;  // frequency octaves along t kept (1 .. 16); fewer = smoother
  uint32_t table_length = 1024;  // T: columns in t, a power of two in [16, 65536]
  float amplitude = 0.25f;       // values in [1 - a, 1 + a], a in [0, 0.5]
};

enum class TilingWeights {
  ekoule,      // hull-projected lengths (Ekoule et al. 1991): the default
  arc_length,  // plain normalised edge length, for comparison
};

// Spray (the seed paper's sec. 4; runtime/src/spray.hpp has the model). A build's sprites are a
// function of (asset, settings, time): each line's history is replayed, not stored.
// Lengths and speeds are asset units (x world_scale, x sqrt(world_scale) at playback).
struct SpraySettings {
  bool enabled = true;
  float threshold_min = 0.80f;     // per-line n/n0 threshold, uniform in [min, max]: a source is
  float threshold_max = 0.95f;     //   born on a line when its n/n0 falls below the line's value
  float sprites_per_speed = 1.5f;  // extra sprites per m/s of source speed
  uint32_t max_sprites_per_particle = 8;  // 1 .. 64
  float lifespan_min = 0.4f;              // [s] asset time, random per sprite in [min, max];
  float lifespan_max = 1.5f;              //   max <= 10 s (the history a build walks)
  float size = 0.012f;                    // mean sprite diameter [m]; each is 0.5 .. 1.5 x this
  float spread = 0.015f;                  // sprites start this far (x, y) around the source [m]
  float spread_speed = 0.3f;   // [m/s] random kick added to each sprite's velocity, x, y and z
  float drag = 2.0f;           // [1/s] linear air drag on a flying sprite (0 = none)
  float min_speed = 0.5f;      // [m/s] slower candidates are drips or film, not thrown spray
  float min_clearance = 2.0f;  // [particle spacings] candidates closer to the ground are
                               //   run-up film on the sand, not spray
  std::array<float, 4> spray_colour{1.0f, 1.0f, 1.0f, 0.9f};  // alpha: the most opaque sprite
  uint32_t max_sprites = 262144;  // cap on sprites per frame (buffer size, 44 bytes each): a
                                  //   frame under it is unchanged, one over it keeps an even
                                  //   share of every line's sprites; the work is bounded by 8 x
                                  //   the cap (when tight, only an even share of lines throws)
};

struct SmoothingSettings {
  float weight = 0.5f;  // second pass (sec. 3.3): p += weight * (mean of the nearest tiling
                        //   neighbours on the adjacent lines - p), the part across the outline only
  uint32_t passes = 1;  // 0 .. 16
};

struct LodSettings {
  float decimation_tolerance =
      0.0f;  // [m] asset units: Douglas-Peucker tolerance on outlines; 0 = off
  float thinning_distance =
      0.0f;  // [m] world: beyond d use every 2nd line, beyond 2d every 4th ...; 0 = off
  uint32_t max_thinning = 8;  // largest line stride (power of two, 1 .. 64)
};

// Per-vertex foam (FrameGeometry's SurfaceVertex::foam): whitecaps where the wave breaks.
// Computed once per stored frame at create (the outlines are fixed), so a build only copies
// it. Two cues, the larger wins: the overturning lip (the outline runs backwards, against
// the wave travel, on the underside of a curl; spread along the outline from there so the
// tip and the top of the curl foam too) and splash candidates of that frame near the vertex.
struct FoamSettings {
  bool enabled = true;          // false: foam is 0 everywhere
  float lip_spread = 0.06f;     // [m] asset units: foam falls off linearly over this arc length
                                //   from where the outline runs backwards
  float splash_radius = 0.04f;  // [m] asset units: splash candidates this close add foam
  float splash_full = 3.0f;     // kernel-weighted candidates that make full foam (> 0)
};

struct WaveSettings {
  uint64_t seed = 1;
  uint32_t lines = 256;        // n: parallel 2D lines along z (1 .. 65536)
  float line_spacing = 0.02f;  // distance between lines along z, in asset metres
  float world_scale = 1.0f;    // lambda: lengths x lambda, times x sqrt(lambda) (Froude)
  double tick_hz = 60.0;       // sampler steps per second of playback (one step of eq. 8)
  double ds = 0.0;             // base rate: stored frames per tick; 0 = real time, i.e.
                               //   1 / (tick_hz * frame_interval * sqrt(world_scale))
  uint32_t dk = 20;            // lines move on dk noise rows each time t wraps the table; 0 = off
  NoiseSettings noise;         // fBm: beta 2, table length 1024, values in [0.75, 1.25]
  SpraySettings spray;
  SmoothingSettings smoothing;
  FoamSettings foam;
  LodSettings lod;
  TilingWeights tiling_weights = TilingWeights::ekoule;
  ResourceLimits limits;  // what create may spend on an asset (resource_limits.hpp)
};

WaveSettings default_wave_settings();

}  // namespace breakwave
