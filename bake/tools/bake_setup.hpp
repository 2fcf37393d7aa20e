// What `bake` and `measure` share: the scene and bake options, loading the scene at its
// preset with the overrides, its notes, the memory check (--max-memory) before anything is
// allocated, and running the bake with an out-of-memory failure named.
#pragma once

#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "breakwave/bake/bake_job.hpp"

namespace breakwave::bake_cli {

struct BakeJobOptions {
  std::string scene, preset = "default", outline = "quadratic";
  std::vector<std::string> overrides;
  double min_periods = 2, max_periods = 4;
  int threads = 0;
  uint32_t seam_blend = bake::BakeSettings{}.seam_blend_frames;
  std::uint64_t max_memory = bake::kDefaultMaxMemory;
};

// Registers SCENE, --preset, --set (`set_example` in its help), --min-periods, --max-periods,
// --seam-blend, --outline, --threads and --max-memory.
void add_bake_job_options(CLI::App& cmd, BakeJobOptions& options, const std::string& set_example);

struct BakeJob {
  bake::Scene scene;
  bake::BakeSettings settings;
};

// Sets the OpenMP threads, loads the scene, prints its notes on stderr and refuses it when its
// estimated memory is over --max-memory (the message ends "; `output` not written").
Result<BakeJob> prepare_bake_job(const BakeJobOptions& options, const std::string& output);

// bake::run_bake, with running out of memory a Status naming the scene file and the scene.
Result<bake::BakeOutput> run_bake_job(
    const BakeJob& job, const BakeJobOptions& options,
    const std::function<void(const bake::BakeProgress&)>& progress = {},
    const std::atomic<bool>* cancel = nullptr);

}  // namespace breakwave::bake_cli
