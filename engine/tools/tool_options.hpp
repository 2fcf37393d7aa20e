// Command-line pieces breakwave-play and breakwave-bench share: the wave-source options and
// the WxH size argument.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "wave_source.hpp"

namespace breakwave::tools {

// Registers ASSET, --synthetic, --decimate, --thin-distance, --lines (1..max_lines), --seed, --scale.
void add_source_options(CLI::App& app, SourceOptions& options, int max_lines);

// Checks what CLI11 cannot: exactly one of ASSET and --synthetic. Prints "TOOL: ..." and
// returns false when wrong.
bool check_source_options(const char* tool, const SourceOptions& options);

// "WxH" with 0 < W, H <= 16384 and nothing else in the text.
bool parse_size(const std::string& text, int& w, int& h);

}  // namespace breakwave::tools
