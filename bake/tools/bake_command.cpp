// breakwave-bake bake
#include <cstdio>

#include "commands.hpp"

namespace breakwave::bake_cli {

void add_bake_command(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("bake", "(not built yet)");
  cmd->callback([&exit_code] {
    std::fprintf(stderr, "breakwave-bake bake: not built yet\n");
    exit_code = 2;
  });
}

}  // namespace breakwave::bake_cli
