// breakwave-play
#include <CLI/CLI.hpp>
#include <cstdio>

int main(int argc, char** argv) {
  CLI::App app{"breakwave-play", "breakwave-play"};
  app.set_version_flag("--version", BREAKWAVE_VERSION);
  std::string asset;
  app.add_option("asset", asset, "wave asset (.bwave)")->required();
  CLI11_PARSE(app, argc, argv);
  std::fprintf(stderr, "breakwave-play: not built yet\n");
  return 2;
}
