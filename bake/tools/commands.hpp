// The subcommands of breakwave-bake; each lives in its own file and registers itself
// on the CLI11 app. A subcommand's callback stores its exit code in `exit_code`.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>

namespace breakwave::bake_cli {

void add_info_command(CLI::App& app, int& exit_code);
void add_simulate_command(CLI::App& app, int& exit_code);
void add_bake_command(CLI::App& app, int& exit_code);
void add_measure_command(CLI::App& app, int& exit_code);
void add_plan_command(CLI::App& app, int& exit_code);

// --max-memory SIZE (4 GiB by default; "512M", "8G", bytes): the scene's estimated memory
// (bake::check_cost) must stay under it, or the run is refused before anything is allocated.
inline void add_max_memory_option(CLI::App& cmd, std::uint64_t& bytes) {
  cmd.add_option("--max-memory", bytes,
                 "Refuse a scene whose estimated memory is over SIZE (default 4G)")
      ->transform(CLI::AsSizeValue(false));
}

}  // namespace breakwave::bake_cli
