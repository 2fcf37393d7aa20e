// breakwave-bake bake as a process: bake -> info, a failing bake and Ctrl-C keep an existing
// OUT intact and leave no temp file, a bad key is named.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "breakwave/asset.hpp"

namespace {

namespace fs = std::filesystem;
const std::string kTool = BREAKWAVE_BAKE_TOOL;
const std::string kTiny = std::string(BREAKWAVE_TEST_DATA_DIR) + "/tiny.toml";
const std::string kBeach = std::string(BREAKWAVE_SOURCE_DIR) + "/data/scenes/beach.toml";

struct ToolRun {
  int exit_code = -1;
  std::string output;
};

// Runs the tool with `args`, output (stdout + stderr) captured through a file; with
// `interrupt_after` > 0 sends SIGINT that many seconds after the start.
ToolRun run_tool(const std::vector<std::string>& args, const fs::path& log, double interrupt_after = 0) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(kTool.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    // One thread (see bake_job_test.cpp); `info` has no such option.
    static char threads[] = "--threads=1";
    if (args.front() == "bake") argv.push_back(threads);
    argv.push_back(nullptr);
    if (!freopen(log.c_str(), "w", stdout) || !freopen(log.c_str(), "a", stderr)) _exit(127);
    execv(kTool.c_str(), argv.data());
    _exit(127);
  }
  ToolRun r;
  if (pid < 0) return r;
  if (interrupt_after > 0) {
    std::this_thread::sleep_for(std::chrono::duration<double>(interrupt_after));
    kill(pid, SIGINT);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::ifstream in(log);
  std::ostringstream text;
  text << in.rdbuf();
  r.output = text.str();
  return r;
}

class BakeCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("breakwave_bake_cli_" + std::to_string(getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // An existing OUT the failing bakes must not touch.
  fs::path old_output() {
    const fs::path out = dir_ / "out.bwave";
    std::ofstream(out) << "previous asset";
    return out;
  }
  void expect_old_output_intact(const fs::path& out) {
    std::ifstream in(out);
    std::string text;
    std::getline(in, text);
    EXPECT_EQ(text, "previous asset");
    for (const auto& entry : fs::directory_iterator(dir_)) {
      const std::string name = entry.path().filename().string();
      EXPECT_TRUE(name == "out.bwave" || name == "log.txt") << "left behind: " << name;
    }
  }
  fs::path dir_;
};

TEST_F(BakeCli, BakeThenInfoThenLoad) {
  const fs::path out = dir_ / "tiny.bwave";
  const ToolRun bake = run_tool({"bake", kTiny, "-o", out.string(), "--min-periods", "1", "--max-periods", "2"}, dir_ / "log.txt");
  ASSERT_EQ(bake.exit_code, 0) << bake.output;
  for (const char* what : {"particles", "ms/step", "loop segment", "seam error", "frames stored", "asset"})
    EXPECT_NE(bake.output.find(what), std::string::npos) << what << " missing from the summary:\n" << bake.output;
  const ToolRun info = run_tool({"info", out.string()}, dir_ / "info.txt");
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_NE(info.output.find("tiny"), std::string::npos) << info.output;
  auto loaded = breakwave::Asset::load_file(out.string());
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  EXPECT_GT(loaded.value()->frame_count(), 10u);
}

TEST_F(BakeCli, FailedBakeKeepsOldOutput) {
  const fs::path out = old_output();
  // The recording is too short for a 10-period loop: fails after the whole simulation.
  const ToolRun r = run_tool({"bake", kTiny, "-o", out.string(), "--min-periods", "10", "--max-periods", "12"}, dir_ / "log.txt");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("not written"), std::string::npos) << r.output;
  expect_old_output_intact(out);
}

TEST_F(BakeCli, InterruptKeepsOldOutput) {
  const fs::path out = old_output();
  // The draft beach takes several seconds; SIGINT arrives mid-simulation.
  const ToolRun r = run_tool({"bake", kBeach, "-o", out.string(), "--preset", "draft"}, dir_ / "log.txt", 1.0);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("interrupted"), std::string::npos) << r.output;
  expect_old_output_intact(out);
}

TEST_F(BakeCli, BadKeyIsNamedAndNothingWritten) {
  const fs::path out = old_output();
  const ToolRun r = run_tool({"bake", kTiny, "-o", out.string(), "--set", "tank.wdth=2"}, dir_ / "log.txt");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("tank.wdth"), std::string::npos) << r.output;
  expect_old_output_intact(out);
}

}  // namespace
