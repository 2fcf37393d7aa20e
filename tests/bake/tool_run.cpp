#include "tool_run.hpp"

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

namespace breakwave::test {

ToolRun run_tool(const std::vector<std::string>& args, const std::filesystem::path& log,
                 const ToolOptions& options) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(options.tool.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    static char threads[] = "--threads=1";
    bool has_threads = false;
    for (const std::string& a : args) has_threads = has_threads || a.rfind("--threads", 0) == 0;
    if (!has_threads && !args.empty() && (args.front() == "bake" || args.front() == "simulate"))
      argv.push_back(threads);
    argv.push_back(nullptr);
    if (!freopen(log.c_str(), "w", stdout) || !freopen(log.c_str(), "a", stderr)) _exit(127);
    if (options.address_space > 0) {
      const rlimit limit{options.address_space, options.address_space};
      if (setrlimit(RLIMIT_AS, &limit) != 0) _exit(126);
    }
    alarm(options.timeout_seconds);  // survives exec; SIGALRM ends the tool
    execv(options.tool.c_str(), argv.data());
    _exit(127);
  }
  ToolRun r;
  if (pid < 0) return r;
  if (options.interrupt_after > 0) {
    std::this_thread::sleep_for(std::chrono::duration<double>(options.interrupt_after));
    kill(pid, SIGINT);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.max_rss_kib = usage.ru_maxrss;
  std::ifstream in(log);
  std::ostringstream text;
  text << in.rdbuf();
  r.output = text.str();
  return r;
}

}  // namespace breakwave::test
