// The still-water level of an asset. Until the asset stores it, it is read from the bake
// settings (the top of the scene's first [[fluid]] box, `y = [bottom, top]`); an asset without
// them (built in memory) uses the mean height of the outlines' paddle-side ends over the loop.
#include <cmath>
#include <cstdlib>
#include <string>
#include <string_view>

#include "wave_instance_impl.hpp"

namespace breakwave {

namespace {

// The top of the first [[fluid]] box's `y = [a, b]`, or false.
bool fluid_top(std::string_view toml, float& top) {
  const size_t block = toml.find("[[fluid]]");
  if (block == std::string_view::npos) return false;
  for (size_t at = toml.find('\n', block); at != std::string_view::npos && at + 1 < toml.size();
       at = toml.find('\n', at + 1)) {
    std::string_view line = toml.substr(at + 1, toml.find('\n', at + 1) - (at + 1));
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
    if (!line.empty() && line.front() == '[') return false;  // the next table: no y in the box
    if (line.size() < 2 || line[0] != 'y' || (line[1] != ' ' && line[1] != '=')) continue;
    const size_t comma = line.find(','), close = line.find(']');
    if (comma == std::string_view::npos || close == std::string_view::npos || close < comma)
      return false;
    const std::string number(line.substr(comma + 1, close - comma - 1));
    char* end = nullptr;
    top = std::strtof(number.c_str(), &end);
    return end != number.c_str() && std::isfinite(top);
  }
  return false;
}

}  // namespace

float asset_still_water_level(const Asset& asset) {
  float top = 0;
  if (fluid_top(asset.metadata().bake_settings, top)) return top;
  double sum = 0;
  size_t count = 0;
  for (size_t f = 0; f < asset.frame_count(); ++f) {
    const FrameView frame = asset.frame(f);
    if (frame.outline.empty()) continue;
    sum += frame.outline.front().y;
    ++count;
  }
  return count ? float(sum / double(count)) : 0.0f;
}

}  // namespace breakwave
