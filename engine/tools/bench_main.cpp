// breakwave-bench
#include <CLI/CLI.hpp>
#include <cstdio>

int main(int argc, char** argv) {
  CLI::App app{"breakwave-bench", "breakwave-bench"};
  app.set_version_flag("--version", BREAKWAVE_VERSION);
  std::string asset;
  app.add_option("asset", asset, "wave asset (.bwave)")->required();
  CLI11_PARSE(app, argc, argv);
  std::fprintf(stderr, "breakwave-bench: not built yet\n");
  return 2;
}
