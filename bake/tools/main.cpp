// breakwave-bake: bake a wave asset from a scene file, run a raw simulation, inspect assets.
#include <cstdio>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"breakwave-bake: offline MPS wave-flume simulation and wave-asset baking",
               "breakwave-bake"};
  app.set_version_flag("--version", BREAKWAVE_VERSION);
  app.require_subcommand(1);
  int exit_code = 0;
  breakwave::bake_cli::add_info_command(app, exit_code);
  breakwave::bake_cli::add_simulate_command(app, exit_code);
  breakwave::bake_cli::add_bake_command(app, exit_code);
  breakwave::bake_cli::add_measure_command(app, exit_code);
  breakwave::bake_cli::add_plan_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "breakwave-bake: error: %s\n", e.what());
    return 1;
  }
  return exit_code;
}
