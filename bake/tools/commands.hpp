// The subcommands of breakwave-bake; each lives in its own file and registers itself
// on the CLI11 app. A subcommand's callback stores its exit code in `exit_code`.
#pragma once

#include <CLI/CLI.hpp>

namespace breakwave::bake_cli {

void add_info_command(CLI::App& app, int& exit_code);
void add_simulate_command(CLI::App& app, int& exit_code);
void add_bake_command(CLI::App& app, int& exit_code);
void add_measure_command(CLI::App& app, int& exit_code);
void add_plan_command(CLI::App& app, int& exit_code);

}  // namespace breakwave::bake_cli
