// Options breakwave-play and breakwave-bench share: the wave source and the WxH size.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "wave_source.hpp"

namespace breakwave::tools {

// The tools' default level of detail, chosen on the default beach at 256 lines and 1280x720
// (engine/README.md has the measurements): outline decimation by 2 mm in asset units (the
// Douglas-Peucker bound; about 0.3 px at the opening view's distance, and it scales with
// the world like the camera does), and thinning of the lines farther than 1.25 opening
// camera distances (where 256 lines lie under 2 px apart). Together about 0.42x the
// triangles and 0.7x the CPU time of a frame, surface error RMS 1.4 mm (max 56 mm, a far
// line's lip). --full-quality turns both off.
constexpr float kDefaultDecimation = 0.002f;       // [m] asset units
constexpr float kAutoThinningPerDistance = 1.25f;  // thinning distance / opening camera distance

// Registers ASSET, --synthetic, --decimate, --thin-distance, --full-quality, --lines
// (1..max_lines), --seed, --scale, --scene, and sets the default LOD above in `options` (the
// thinning distance left unset: open_session resolves it from the opening view).
void add_source_options(CLI::App& app, SourceOptions& options, int max_lines);

// Checks what CLI11 cannot: exactly one of ASSET and --synthetic. Prints "TOOL: ..." and
// returns false when wrong.
bool check_source_options(const char* tool, const SourceOptions& options);

// "WxH" with 0 < W, H <= 16384 and nothing else in the text.
bool parse_size(const std::string& text, int& w, int& h);

}  // namespace breakwave::tools
