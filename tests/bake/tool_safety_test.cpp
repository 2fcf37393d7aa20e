// The tools on hostile or careless input (issue 15): a FIFO, a device or a huge file never
// hangs or floods them, a scene name cannot put output outside --out, a failed simulate
// leaves nothing, info shows no escape sequence, a piped progress is plain lines, and a
// scene too large for memory is refused before it is paid for. Every run has an alarm
// (tool_run.hpp) and the test a ctest TIMEOUT, so a regression fails instead of hanging.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "breakwave/asset.hpp"
#include "synthetic_asset.hpp"
#include "temp_dir_test.hpp"
#include "tool_run.hpp"

namespace {

namespace fs = std::filesystem;
using breakwave::test::run_tool;
using breakwave::test::ToolRun;
const std::string kScenes = std::string(BREAKWAVE_SOURCE_DIR) + "/data/scenes/";
const std::string kDamBreak = kScenes + "dambreak.toml";

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

class ToolSafety : public breakwave::test::TempDirTest {
 protected:
  // 60 s: each run here takes well under a second (a hang is what the alarm is for).
  ToolRun run(const std::vector<std::string>& args, breakwave::test::ToolOptions options = {}) {
    options.timeout_seconds = 60;
    return run_tool(args, dir_ / "log.txt", options);
  }
  // A failure is one line (plus any scene notes) that names `what`; the tool was not killed.
  static void expect_refused(const ToolRun& r, const std::string& what) {
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(what), std::string::npos) << r.output;
  }
};

// A FIFO with no writer: opening it for reading would block forever; a device would read
// forever. Each is refused at once, naming the file.
TEST_F(ToolSafety, NonRegularInputsAreRefusedWithoutBlocking) {
  const fs::path fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const std::string f = fifo.string();
  expect_refused(run({"info", f}), f + ": not a regular file (a FIFO)");
  expect_refused(run({"simulate", f, "--out", (dir_ / "out").string()}),
                 f + ": not a regular file (a FIFO)");
  expect_refused(run({"bake", f, "-o", (dir_ / "x.bwave").string()}),
                 f + ": not a regular file (a FIFO)");
  expect_refused(run({"simulate", "/dev/zero", "--out", (dir_ / "out").string()}),
                 "/dev/zero: not a regular file (a character device)");
  expect_refused(run({"info", "/dev/zero"}), "/dev/zero: not a regular file (a character device)");
#ifdef BREAKWAVE_BENCH_TOOL
  expect_refused(run({f, "--no-render"}, {.tool = BREAKWAVE_BENCH_TOOL}),
                 f + ": not a regular file (a FIFO)");
#endif
  EXPECT_EQ(entries(dir_), (std::vector<std::string>{"fifo", "log.txt"}));
}

// A 2 GiB sparse file that is not an asset: refused on its first 8 bytes. The child's peak
// memory shows that the rest was never read (reading it would take 2 GiB).
TEST_F(ToolSafety, HugeFileWithBadMagicIsRefusedOnItsHeader) {
  const fs::path big = dir_ / "big.bwave";
  {
    const int fd = ::open(big.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::ftruncate(fd, off_t(2) << 30), 0);
    ::close(fd);
  }
  const ToolRun r = run({"info", big.string()});
  expect_refused(r, big.string() + ": not a .bwave asset (bad magic at byte 0)");
  EXPECT_LT(r.max_rss_kib, 256 * 1024) << "info read the whole file";
  auto loaded = breakwave::Asset::load_file(big.string());
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.status().message().find("bad magic"), std::string::npos)
      << loaded.status().message();
}

TEST_F(ToolSafety, SceneFileOverTheSizeLimitIsRefused) {
  const fs::path scene = dir_ / "huge.toml";
  {
    std::ofstream out(scene);
    std::ifstream in(kDamBreak);
    out << in.rdbuf();
    const std::string comment = "# " + std::string(1000, 'x') + "\n";
    for (int i = 0; i < 1100; ++i) out << comment;  // 1.1 MB, over the 1 MiB limit
  }
  expect_refused(run({"simulate", scene.string(), "--out", (dir_ / "out").string()}),
                 "bytes, larger than a scene file may be (1048576)");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// The name goes into NAME_000000.csv: a name with '/', "..", a control character or
// nothing is refused, naming the key; no file is written anywhere.
TEST_F(ToolSafety, SceneNameCannotLeaveTheOutputFolder) {
  const fs::path out = dir_ / "out";
  const fs::path scene = dir_ / "named.toml";
  for (const std::string name :
       {"../escaped", "/tmp/x/escaped", "..", "", "red\x1b[31m", ".hidden", "a b"}) {
    {
      std::ofstream s(scene);
      s << "[scene]\nname = \"" << (name == "red\x1b[31m" ? "red\\u001b[31m" : name) << "\"\n";
      std::ifstream in(kDamBreak);
      std::string line;
      while (std::getline(in, line))
        if (line.rfind("name", 0) != 0 && line != "[scene]") s << line << "\n";
    }
    const ToolRun r =
        run({"simulate", scene.string(), "--out", out.string(), "--set", "time.end=0.002"});
    expect_refused(r, scene.string() + ":2: scene.name");
    EXPECT_EQ(r.output.find('\x1b'), std::string::npos)
        << "an escape sequence reached the terminal";
    EXPECT_FALSE(fs::exists(out)) << name;
  }
  EXPECT_EQ(entries(dir_), (std::vector<std::string>{"log.txt", "named.toml"}));
  EXPECT_FALSE(fs::exists(dir_.parent_path() / "escaped"));
}

// A run that fails after writing snapshots leaves neither the snapshots nor the folders it
// created; an existing folder keeps what it held.
TEST_F(ToolSafety, FailedSimulateLeavesNothing) {
  const fs::path out = dir_ / "new" / "out";
  const std::vector<std::string> failing = {"--set", "solver.max_iterations=1", "--set",
                                            "solver.tolerance=1e-15"};
  std::vector<std::string> args = {"simulate", kDamBreak, "--out", out.string()};
  args.insert(args.end(), failing.begin(), failing.end());
  ToolRun r = run(args);
  expect_refused(r, "not converged");
  EXPECT_NE(r.output.find("nothing written to " + out.string()), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "new"));
  fs::create_directories(dir_ / "kept");
  std::ofstream(dir_ / "kept" / "old.txt") << "old";
  args[3] = (dir_ / "kept").string();
  r = run(args);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_EQ(entries(dir_ / "kept"), std::vector<std::string>{"old.txt"});
}

// Piped, the progress is plain lines (no carriage return), as bake's is.
TEST_F(ToolSafety, PipedSimulateProgressIsPlainLines) {
  const fs::path out = dir_ / "out";
  const ToolRun r =
      run({"simulate", kDamBreak, "--out", out.string(), "--set", "time.end=0.01", "--no-vtu"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find('\r'), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("t =   0.0000 / 0.0100 s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\ndambreak: 10 steps"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out / "dambreak_000000.csv"));
}

// An asset's strings come from the file: info shows their control bytes as \xHH.
TEST_F(ToolSafety, InfoEscapesControlCharacters) {
  breakwave::AssetData d = breakwave::test::make_small_asset();
  d.meta.scene_name = "evil\x1b]0;owned\x07\x1b[2J\rname";
  d.meta.tool_version = "1.0\x1b[31m";
  d.meta.bake_settings = "[scene]\nname = \"x\"\x1b[1A\x7f\n";
  const fs::path asset = dir_ / "evil.bwave";
  ASSERT_TRUE(breakwave::write_asset_file(d, asset.string()).ok());
  const ToolRun r = run({"info", asset.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char c : r.output) {
    const auto b = static_cast<unsigned char>(c);
    EXPECT_TRUE(b == '\n' || (b >= 0x20 && b < 0x7f))
        << "byte " << int(b) << " reached the terminal";
  }
  EXPECT_NE(r.output.find("scene           evil\\x1b]0;owned\\x07\\x1b[2J\\x0dname\n"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("tool version    1.0\\x1b[31m\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("  | name = \"x\"\\x1b[1A\\x7f\n"), std::string::npos) << r.output;
}

// l0 = 3e-4 over the dam-break tank: 1.4 million particles, refused with the numbers before
// any is placed (the child stays under 256 MiB, also under ASan; placing them took 8 GB);
// --max-memory moves the line.
TEST_F(ToolSafety, SceneOverTheMemoryLimitIsRefusedBeforeAllocating) {
  const fs::path out = dir_ / "out";
  ToolRun r = run({"simulate", kDamBreak, "--out", out.string(), "--set", "physics.l0=3e-4"});
  expect_refused(r,
                 "scene dambreak needs about 1425377 particles (1388611 fluid, 36766 wall and "
                 "dummy) at physics.l0 = "
                 "0.0003, about 4176 MiB, over the limit of 4096 MiB (--max-memory)");
  EXPECT_LT(r.max_rss_kib, 256 * 1024);
  r = run({"bake", kDamBreak, "-o", (dir_ / "x.bwave").string(), "--set", "physics.l0=3e-4"});
  expect_refused(r, "over the limit of 4096 MiB");
  EXPECT_LT(r.max_rss_kib, 256 * 1024);
  // measure shares bake's set-up: the same refusal, and the scene's notes before it (the
  // dam's x = [0, 0.25] snaps to the lattice at this l0).
  const fs::path json = dir_ / "m.json";
  r = run({"measure", kDamBreak, "--json", json.string(), "--set", "physics.l0=3e-4"});
  expect_refused(r, "over the limit of 4096 MiB (--max-memory); raise physics.l0 or the limit; " +
                        json.string() + " not written");
  EXPECT_NE(r.output.find("dambreak.toml:38: note: fluid[0].x = [0, 0.25] fills"),
            std::string::npos)
      << r.output;
  EXPECT_LT(r.max_rss_kib, 256 * 1024);
  r = run({"measure", kDamBreak, "--json", json.string(), "--max-memory", "1M"});
  expect_refused(r, "about 8 MiB, over the limit of 1 MiB");
  EXPECT_FALSE(fs::exists(json));
  // The shipped scene needs 8 MiB: under a 100M limit, over a 1M one.
  r = run({"simulate", kDamBreak, "--out", out.string(), "--max-memory", "1M", "--set",
           "time.end=0.002"});
  expect_refused(r,
                 "needs about 2450 particles (1250 fluid, 1200 wall and dummy) at physics.l0 = "
                 "0.01, about 8 MiB");
  r = run({"simulate", kDamBreak, "--out", out.string(), "--max-memory", "100M", "--set",
           "time.end=0.002"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(entries(dir_), (std::vector<std::string>{"log.txt", "out"}));
}

// Under an address-space cap the estimate allows (--max-memory raised), the allocation
// fails for real: a clear error naming the scene, exit 1, not SIGABRT from an exception
// thrown inside an OpenMP region; nothing is left in --out. (ASan reserves terabytes of
// address space, so this runs in the plain build only.)
TEST_F(ToolSafety, OutOfMemoryIsAClearErrorNamingTheScene) {
  if (kSanitized) GTEST_SKIP() << "RLIMIT_AS and AddressSanitizer do not mix";
  const fs::path out = dir_ / "out";
  for (const char* threads : {"--threads=1", "--threads=2"}) {
    const ToolRun r =
        run({"simulate", kScenes + "wavemaker.toml", "--out", out.string(), "--max-memory", "100G",
             "--set", "physics.l0=0.0015", "--set", "time.end=0.01", threads},
            {.address_space = std::uint64_t(384) << 20});
    expect_refused(r, "scene wavemaker");
    EXPECT_NE(r.output.find("out of memory"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
}

}  // namespace
