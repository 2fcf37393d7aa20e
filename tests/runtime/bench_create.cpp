// bench_create: time and peak memory of WaveInstance::create on the crafted assets of issue 15
// (tests/asset/crafted_assets.hpp). Each case runs in a child process with its address space
// capped (so an absurd allocation fails instead of swapping the machine) and a time limit.
//
//   build/tests/runtime/bench_create [seconds per case, default 60] [address-space cap in MiB,
//   default 8192]
//
// Prints a Markdown table: case, settings, create's result, wall time, peak RSS of the child.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "breakwave/wave_instance.hpp"
#include "crafted_assets.hpp"

namespace {

using namespace breakwave;

struct Case {
  std::string name, settings;
  std::function<AssetData()> data;
  std::function<void(WaveSettings&)> tweak;
};

AssetData crafted(const std::string& name) {
  for (const test::CraftedFile& f : test::crafted_files())
    if (f.name == name) {
      auto a = Asset::load_memory(f.bytes, name);
      if (a) return a.value()->data();
    }
  std::fprintf(stderr, "no loadable crafted file %s\n", name.c_str());
  std::exit(2);
}

void run_case(const Case& c, int seconds, long cap_mib) {
  int pipe_fd[2];
  if (pipe(pipe_fd) != 0) return;
  const pid_t pid = fork();
  if (pid == 0) {
    close(pipe_fd[0]);
    rlimit as{rlim_t(cap_mib) << 20, rlim_t(cap_mib) << 20};
    setrlimit(RLIMIT_AS, &as);
    auto asset = Asset::from_data(c.data());
    std::string result;
    double ms = 0;
    if (!asset) {
      result = "load: " + asset.status().message();
    } else {
      WaveSettings s;
      c.tweak(s);
      const auto t0 = std::chrono::steady_clock::now();
      auto inst = WaveInstance::create(asset.value(), s);
      ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      result = inst ? "OK" : inst.status().message();
    }
    char line[640];
    const int n = std::snprintf(line, sizeof line, "%.1f\t%.300s", ms, result.c_str());
    if (write(pipe_fd[1], line, size_t(n)) < 0) _exit(1);
    _exit(0);
  }
  close(pipe_fd[1]);
  const auto t0 = std::chrono::steady_clock::now();
  int status = 0;
  rusage ru{};
  bool killed = false;
  while (wait4(pid, &status, WNOHANG, &ru) == 0) {
    if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(seconds)) {
      kill(pid, SIGKILL);
      wait4(pid, &status, 0, &ru);
      killed = true;
      break;
    }
    usleep(20000);
  }
  char buf[640] = {};
  const ssize_t got = read(pipe_fd[0], buf, sizeof buf - 1);
  close(pipe_fd[0]);
  std::string ms = "-",
              result = killed ? "killed after " + std::to_string(seconds) + " s" : "crashed";
  if (!killed && got > 0) {
    const std::string s(buf, size_t(got));
    const size_t tab = s.find('\t');
    ms = s.substr(0, tab);
    result = s.substr(tab + 1);
  }
  std::printf("| %s | %s | %s | %s | %.0f |\n", c.name.c_str(), c.settings.c_str(), result.c_str(),
              ms.c_str(), double(ru.ru_maxrss) / 1024.0);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const int seconds = argc > 1 ? std::atoi(argv[1]) : 60;
  const long cap = argc > 2 ? std::atol(argv[2]) : 8192;
  const auto lines = [](uint32_t n, float tol) {
    return [=](WaveSettings& s) {
      s.lines = n;
      s.lod.decimation_tolerance = tol;
    };
  };
  std::vector<Case> cases;
  for (uint32_t n : {10000u, 20000u, 40000u, 1000000u})
    cases.push_back({"zigzag " + std::to_string(n / 1000) + "k", "16 lines, decimation 1 mm",
                     [=] { return test::zigzag_asset(n); }, lines(16, 0.001f)});
  for (uint32_t n : {5000u, 10000u, 20000u})
    cases.push_back(
        {"dense splash " + std::to_string(n / 1000) + "k x " + std::to_string(n / 1000) + "k",
         "16 lines", [=] { return test::dense_splash_asset(n, n); }, lines(16, 0)});
  cases.push_back({"huge counts (891 B)", "defaults (256 lines)",
                   [] { return crafted("huge-counts"); }, lines(256, 0)});
  cases.push_back(
      {"huge counts (891 B)", "4 lines", [] { return crafted("huge-counts"); }, lines(4, 0)});
  cases.push_back({"huge counts (891 B)", "4 lines, foam off",
                   [] { return crafted("huge-counts"); },
                   [](WaveSettings& s) {
                     s.lines = 4;
                     s.foam.enabled = false;
                   }});
  // Past the default limits: what the work bounds alone give.
  const auto raised = [](uint32_t n, bool foam) {
    return [=](WaveSettings& s) {
      s.lines = n;
      s.lod.decimation_tolerance = 0.001f;
      s.foam.enabled = foam;
      s.limits.max_splash_particles = s.limits.max_line_vertices = uint64_t(1) << 32;
      s.limits.max_create_bytes = uint64_t(16) << 30;
    };
  };
  cases.push_back({"zigzag 1000k", "4 lines, decimation 1 mm, limits raised",
                   [] { return test::zigzag_asset(1000000); }, raised(4, true)});
  cases.push_back({"huge counts (891 B)", "4 lines, limits raised",
                   [] { return crafted("huge-counts"); }, raised(4, true)});
  cases.push_back({"huge counts (891 B)", "4 lines, foam off, limits raised",
                   [] { return crafted("huge-counts"); }, raised(4, false)});
  std::printf("| case | settings | create | ms | peak RSS [MiB] |\n|---|---|---|---:|---:|\n");
  const std::string only = argc > 3 ? argv[3] : "";
  for (const Case& c : cases)
    if ((c.name + " " + c.settings).find(only) != std::string::npos) run_case(c, seconds, cap);
  return 0;
}
