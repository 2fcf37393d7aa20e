// breakwave-bake simulate
#include <cstdio>

#include "commands.hpp"

namespace breakwave::bake_cli {

void add_simulate_command(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("simulate", "(not built yet)");
  cmd->callback([&exit_code] {
    std::fprintf(stderr, "breakwave-bake simulate: not built yet\n");
    exit_code = 2;
  });
}

}  // namespace breakwave::bake_cli
