#include "tool_options.hpp"

#include <cstdio>
#include <exception>

namespace breakwave::tools {

void add_source_options(CLI::App& app, SourceOptions& o, int max_lines) {
  o.decimation_tolerance = kDefaultDecimation;
  o.thinning_distance.reset();
  app.add_option("asset", o.asset_path, "wave asset (.bwave)");
  app.add_flag("--synthetic", o.synthetic,
               "play the engine's small procedural asset instead of a file");
  CLI::Option* decimate =
      app.add_option("--decimate", o.decimation_tolerance,
                     "LOD: outline decimation tolerance [m], 0 = off (default 0.002)")
          ->check(CLI::NonNegativeNumber);
  CLI::Option* thin =
      app.add_option(
             "--thin-distance", o.thinning_distance,
             "LOD: beyond this distance [m] use every 2nd line, beyond twice it every 4th...; "
             "0 = off (default: 1.25 x the opening camera distance)")
          ->check(CLI::NonNegativeNumber);
  app.add_flag_callback(
         "--full-quality",
         [&o] {
           o.decimation_tolerance = 0.0f;
           o.thinning_distance = 0.0f;
         },
         "no LOD: every line, every outline vertex (--decimate 0 --thin-distance 0)")
      ->excludes(decimate)
      ->excludes(thin);
  app.add_option("--lines", o.lines, "parallel 2D lines along z")->check(CLI::Range(1, max_lines));
  app.add_option("--seed", o.seed, "instance seed");
  app.add_option("--scene", o.scene,
                 "flume: the wave in its own frame, on its beach (default); coast: the embedding "
                 "example's bay, two waves (seeds SEED, SEED + 1) along a curve and a buoy riding "
                 "them (no ground or ocean; the camera frames both waves)")
      ->check(CLI::IsMember({"flume", "coast"}));
  app.add_option("--scale", o.world_scale,
                 "world scale lambda (Froude; default: game scale, the asset's wave 1.5 m high)")
      ->check(CLI::PositiveNumber);
}

bool check_source_options(const char* tool, const SourceOptions& o) {
  if (o.asset_path.empty() != !o.synthetic) return true;
  std::fprintf(stderr, "%s: give an ASSET or --synthetic (not both)\n", tool);
  return false;
}

bool parse_size(const std::string& text, int& w, int& h) {
  const size_t x = text.find('x');
  if (x == std::string::npos) return false;
  try {
    size_t used_w = 0, used_h = 0;
    w = std::stoi(text.substr(0, x), &used_w);
    h = std::stoi(text.substr(x + 1), &used_h);
    return used_w == x && used_h == text.size() - x - 1 && w > 0 && h > 0 && w <= 16384 &&
           h <= 16384;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace breakwave::tools
