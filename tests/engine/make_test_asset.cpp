// Writes the engine's small synthetic asset to the path given, for the tool tests.
#include <cstdio>

#include "breakwave/asset.hpp"
#include "breakwave/engine/synthetic_wave.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.bwave\n", argv[0]);
    return 2;
  }
  const breakwave::Status s =
      breakwave::write_asset_file(breakwave::engine::synthetic_asset(breakwave::engine::SyntheticWave{}), argv[1]);
  if (!s.ok()) {
    std::fprintf(stderr, "%s\n", s.message().c_str());
    return 1;
  }
  return 0;
}
