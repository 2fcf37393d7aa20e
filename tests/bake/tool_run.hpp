// Runs breakwave-bake (or another tool) as a child process for the CLI tests, its output
// (stdout + stderr) captured through a file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace breakwave::test {

struct ToolRun {
  int exit_code = -1;  // 128 + signal when killed
  std::string output;
  long max_rss_kib = 0;  // the child's peak resident memory
};

struct ToolOptions {
  std::string tool = BREAKWAVE_BAKE_TOOL;
  double interrupt_after = 0;  // > 0: SIGINT that many seconds after the start
  // The child is killed (SIGALRM) after this: a hang fails instead of blocking.
  unsigned timeout_seconds = 600;
  std::uint64_t address_space = 0;  // > 0: RLIMIT_AS of the child [bytes]
};

// `bake` and `simulate` run on one thread (see bake_job_test.cpp) unless args say --threads.
ToolRun run_tool(const std::vector<std::string>& args, const std::filesystem::path& log,
                 const ToolOptions& options = {});

}  // namespace breakwave::test
