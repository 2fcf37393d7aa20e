// breakwave-bake bake as a process: bake -> info, a failing bake and Ctrl-C keep an existing
// OUT intact and leave no temp file, a bad key is named.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "breakwave/asset.hpp"
#include "temp_dir_test.hpp"
#include "tool_run.hpp"

namespace {

namespace fs = std::filesystem;
const std::string kTiny = std::string(BREAKWAVE_TEST_DATA_DIR) + "/tiny.toml";
const std::string kBeach = std::string(BREAKWAVE_SOURCE_DIR) + "/data/scenes/beach.toml";

using breakwave::test::run_tool;
using breakwave::test::ToolRun;

class BakeCli : public breakwave::test::TempDirTest {
 protected:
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
    for (const std::string& name : entries())
      EXPECT_TRUE(name == "out.bwave" || name == "log.txt") << "left behind: " << name;
  }
};

TEST_F(BakeCli, BakeThenInfoThenLoad) {
  const fs::path out = dir_ / "tiny.bwave";
  const ToolRun bake =
      run_tool({"bake", kTiny, "-o", out.string(), "--min-periods", "1", "--max-periods", "2"},
               dir_ / "log.txt");
  ASSERT_EQ(bake.exit_code, 0) << bake.output;
  for (const char* what :
       {"particles", "ms/step", "loop segment", "seam error", "frames stored", "asset"})
    EXPECT_NE(bake.output.find(what), std::string::npos) << what << " missing from the summary:\n"
                                                         << bake.output;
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
  const ToolRun r =
      run_tool({"bake", kTiny, "-o", out.string(), "--min-periods", "10", "--max-periods", "12"},
               dir_ / "log.txt");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("not written"), std::string::npos) << r.output;
  expect_old_output_intact(out);
}

TEST_F(BakeCli, InterruptKeepsOldOutput) {
  const fs::path out = old_output();
  // The draft beach takes several seconds; SIGINT arrives mid-simulation.
  const ToolRun r = run_tool({"bake", kBeach, "-o", out.string(), "--preset", "draft"},
                             dir_ / "log.txt", {.interrupt_after = 1.0});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("interrupted"), std::string::npos) << r.output;
  expect_old_output_intact(out);
}

TEST_F(BakeCli, BadKeyIsNamedAndNothingWritten) {
  const fs::path out = old_output();
  const ToolRun r =
      run_tool({"bake", kTiny, "-o", out.string(), "--set", "tank.wdth=2"}, dir_ / "log.txt");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("tank.wdth"), std::string::npos) << r.output;
  expect_old_output_intact(out);
}

}  // namespace
