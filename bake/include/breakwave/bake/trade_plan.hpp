// The planner behind `breakwave-bake plan`: from the trade study's measured curves
// (data/trade/curves.toml, written by scripts/trade/analyse.py) it picks the cheapest bake
// preset and runtime settings whose surface error stays under a pixel tolerance for a camera
// at a given distance from a wave at a given world scale (docs/trade-study.md).
//
// Errors scale with Froude similarity: a wave played at world_scale lambda has every length,
// so every error, x lambda; seen from distance D by a camera of vertical field of view fov on
// H pixels, an error e covers e / D * H / (2 tan(fov / 2)) pixels at most.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "breakwave/status.hpp"

namespace breakwave::bake {

struct TradeCurves {
  struct Bake {
    std::string preset;  // draft | default | fine
    std::string label;   // the preset, or "l0 = X" for a resolution between presets
    double l0 = 0;
    double seconds = 0;  // measured bake wall time (under the load in `load`)
    double seconds_over_default = 0;
    std::string load;
    double envelope_error_rms = 0, envelope_error_max = 0;  // against the reference [asset m]
    bool is_reference = false;  // the finest bake: its own error is not measured
    std::string breaker_type;
  };
  struct Knob {
    std::string group;  // full | decimation | thinning | smoothing | spray | stride | lines
    double value = 0;
    double build_ms = 0;
    bool has_error = false;
    double rms_mm = 0, p99_mm = 0, max_mm = 0;  // against full quality [asset mm]
  };
  struct Fps {
    uint32_t lines = 0;
    double full_quality = 0, default_lod = 0;
  };
  std::map<std::string, std::vector<Bake>> scenes;  // by scene name
  std::vector<Knob> knobs;
  std::vector<Fps> fps;
  double line_spacing = 0.02;  // [asset m] of the runtime measurements
};

// Fails with a message naming the file and the key when the file is missing or malformed.
Result<TradeCurves> load_trade_curves(const std::string& path);

enum class ErrorMetric : uint8_t { rms, p99, max };

struct PlanRequest {
  std::string scene;           // a scene name in the curves
  double scale = 1;            // lambda, WaveSettings::world_scale
  double distance = 0;         // [world m] from the camera to the nearest part of the wave
  double resolution_px = 720;  // vertical resolution
  double fov_degrees = 50;     // vertical field of view
  double tolerance_px = 1;
  double crest_length = 0;  // [world m]; 0: 256 lines at the measured spacing
  ErrorMetric metric = ErrorMetric::p99;
  bool same_breaker = true;  // only bakes whose breaker type is the finest bake's
};

struct Plan {
  TradeCurves::Bake bake;
  double bake_error_px = 0;    // the bake's error against the finest bake (0 for the reference)
  uint32_t lines = 256;        // WaveSettings::lines: the crest at the measured spacing
  double line_spacing = 0.02;  // [asset m], WaveSettings::line_spacing
  uint32_t stride = 1;  // thinning's stride at the nearest distance: every stride-th line built
  uint32_t built_lines = 256;       // lines / stride: the most lines a view builds
  double stride_error_px = 0;       // that stride's error there
  double decimation_tolerance = 0;  // [asset m], LodSettings::decimation_tolerance
  double decimation_error_px = 0;
  uint32_t smoothing_passes = 1;
  double smoothing_error_px = 0;
  double thinning_distance = 0;  // [world m], LodSettings::thinning_distance (0: off)
  uint32_t max_thinning = 1;
  double build_ms = 0;  // predicted CPU build per frame of built_lines (at most)
  double fps_full_quality =
      0;  // llvmpipe fps measured at about built_lines, full quality (at least)
  std::vector<std::string> notes;
};

// Pixels an asset-space error of `metres` covers for the request's camera and scale.
double error_pixels(const PlanRequest& request, double metres);

// Fails (invalid_argument) for an unknown scene or out-of-range request values.
Result<Plan> make_plan(const TradeCurves& curves, const PlanRequest& request);

}  // namespace breakwave::bake
