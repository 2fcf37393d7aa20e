// write_asset_file is atomic: on any failure the old file survives byte for byte and no
// temp file is left in the directory.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <utility>

#include "asset_file_io.hpp"
#include "breakwave/asset.hpp"
#include "synthetic_asset.hpp"
#include "temp_dir_test.hpp"

namespace breakwave {
namespace {

namespace fs = std::filesystem;

class AssetWrite : public test::TempDirTest {
 protected:
  static std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
};

TEST_F(AssetWrite, WritesAFileThatLoadsAndMatchesEncode) {
  const AssetData d = test::make_small_asset();
  const fs::path p = dir_ / "wave.bwave";
  ASSERT_TRUE(write_asset_file(d, p).ok());
  Result<std::vector<std::byte>> bytes = encode_asset(d);
  ASSERT_TRUE(bytes.ok());
  const std::string on_disk = slurp(p);
  ASSERT_EQ(on_disk.size(), bytes->size());
  EXPECT_EQ(0, std::memcmp(on_disk.data(), bytes->data(), on_disk.size()));
  Result<std::shared_ptr<const Asset>> a = Asset::load_file(p);
  ASSERT_TRUE(a.ok()) << a.status().message();
  EXPECT_EQ(a.value()->frame_count(), d.frames.size());
  EXPECT_EQ(entries(), std::vector<std::string>{"wave.bwave"});
  struct stat st {};
  ASSERT_EQ(0, ::stat(p.c_str(), &st));
  EXPECT_EQ(st.st_mode & 0777, 0644u);
}

TEST_F(AssetWrite, SimulatedFailuresKeepTheOldFile) {
  const fs::path p = dir_ / "wave.bwave";
  ASSERT_TRUE(write_asset_file(test::make_small_asset(), p).ok());
  const std::string old = slurp(p);
  Result<std::vector<std::byte>> other = encode_asset(test::make_synthetic_asset({.frames = 3}));
  ASSERT_TRUE(other.ok());
  using asset_format::WriteFault;
  for (WriteFault f :
       {WriteFault::after_create, WriteFault::mid_write, WriteFault::before_rename}) {
    const Status s = asset_format::write_file_atomic(p, other.value(), f);
    EXPECT_EQ(s.code(), StatusCode::io_error);
    EXPECT_EQ(slurp(p), old) << s.message();
    EXPECT_EQ(entries(), std::vector<std::string>{"wave.bwave"}) << s.message();
  }
}

// A target that is not a regular file is refused before a temp file exists: renaming over
// it would replace a folder, a FIFO, a device or a link with a file.
TEST_F(AssetWrite, NonRegularTargetsAreRefusedAndLeaveNoTemp) {
  const fs::path folder = dir_ / "folder.bwave", fifo = dir_ / "fifo.bwave",
                 link = dir_ / "link.bwave";
  fs::create_directories(folder / "keep");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  std::ofstream(dir_ / "target") << "not an asset";
  fs::create_symlink("target", link);
  for (const auto& [p, why] :
       {std::pair{folder, "a directory"}, {fifo, "a FIFO"}, {link, "symbolic link"}}) {
    const Status s = write_asset_file(test::make_small_asset(), p);
    EXPECT_EQ(s.code(), StatusCode::io_error) << p;
    EXPECT_NE(s.message().find(p.string()), std::string::npos) << s.message();
    EXPECT_NE(s.message().find(why), std::string::npos) << s.message();
  }
  EXPECT_TRUE(fs::is_directory(folder / "keep"));
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_EQ(slurp(dir_ / "target"), "not an asset");
  EXPECT_EQ(entries(),
            (std::vector<std::string>{"fifo.bwave", "folder.bwave", "link.bwave", "target"}));
  // A device node too (/dev/null is one everywhere this runs; writing needs no privilege).
  const Status dev = write_asset_file(test::make_small_asset(), "/dev/null");
  EXPECT_NE(dev.message().find("character device"), std::string::npos) << dev.message();
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

// A replaced file keeps its mode (owner: only root may give one, see asset_file_io.hpp).
TEST_F(AssetWrite, ReplacingKeepsTheFileMode) {
  const fs::path p = dir_ / "wave.bwave";
  std::ofstream(p) << "old";
  ASSERT_EQ(::chmod(p.c_str(), 0600), 0);
  ASSERT_TRUE(write_asset_file(test::make_small_asset(), p).ok());
  struct stat st {};
  ASSERT_EQ(::stat(p.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  const fs::path fresh = dir_ / "new.bwave";
  ASSERT_TRUE(write_asset_file(test::make_small_asset(), fresh).ok());
  ASSERT_EQ(::stat(fresh.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0644u);
}

// What a kill -9 between mkstemp and rename leaves is removed by the next write of the same
// output: a temp whose writer pid is dead, or a pid-less one over an hour old. A live
// writer's temp, a fresh pid-less one and other names are kept.
TEST_F(AssetWrite, NextWriteRemovesStaleTempFilesOnly) {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);  // a pid that was ours and is gone
  const std::string dead = "wave.bwave.tmp." + std::to_string(child) + ".a1B2c3";
  const std::string live = "wave.bwave.tmp." + std::to_string(::getppid()) + ".d4E5f6";
  const std::string fresh_legacy = "wave.bwave.tmp.g7H8i9", old_legacy = "wave.bwave.tmp.j0K1l2";
  const std::string other = "other.bwave.tmp." + std::to_string(child) + ".m3N4o5";
  const std::string not_ours = "wave.bwave.tmp.notapid.p6Q7r8";
  for (const std::string& name : {dead, live, fresh_legacy, old_legacy, other, not_ours})
    std::ofstream(dir_ / name) << "partial";
  const struct timespec two_hours_ago[2] = {{::time(nullptr) - 7200, 0},
                                            {::time(nullptr) - 7200, 0}};
  ASSERT_EQ(::utimensat(AT_FDCWD, (dir_ / old_legacy).c_str(), two_hours_ago, 0), 0);
  ASSERT_TRUE(write_asset_file(test::make_small_asset(), dir_ / "wave.bwave").ok());
  std::vector<std::string> expect = {"wave.bwave", live, fresh_legacy, other, not_ours};
  std::sort(expect.begin(), expect.end());
  EXPECT_EQ(entries(), expect);
}

TEST_F(AssetWrite, UnwritableDirectoryKeepsTheOldFile) {
  const fs::path p = dir_ / "wave.bwave";
  ASSERT_TRUE(write_asset_file(test::make_small_asset(), p).ok());
  const std::string old = slurp(p);
  const AssetData next = test::make_synthetic_asset({.frames = 3});
  fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                            fs::perms::group_exec | fs::perms::others_read |
                            fs::perms::others_exec);
  int outcome = 0;  // 0: io_error, 1: another result, 2: could not drop root
  if (::geteuid() != 0) {
    outcome = write_asset_file(next, p).code() == StatusCode::io_error ? 0 : 1;
  } else {
    // Root ignores directory permissions, so the write is tried as user "nobody" in a
    // child process (CI runs as root).
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(2);
      ::_exit(write_asset_file(next, p).code() == StatusCode::io_error ? 0 : 1);
    }
    int st = 0;
    ASSERT_EQ(::waitpid(pid, &st, 0), pid);
    ASSERT_TRUE(WIFEXITED(st));
    outcome = WEXITSTATUS(st);
  }
  fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add);
  if (outcome == 2) GTEST_SKIP() << "running as root and cannot switch to an unprivileged user";
  EXPECT_EQ(outcome, 0) << "writing into a read-only directory did not give io_error";
  EXPECT_EQ(slurp(p), old);
  EXPECT_EQ(entries(), std::vector<std::string>{"wave.bwave"});
}

TEST_F(AssetWrite, InvalidDataKeepsTheOldFile) {
  const fs::path p = dir_ / "wave.bwave";
  ASSERT_TRUE(write_asset_file(test::make_small_asset(), p).ok());
  const std::string old = slurp(p);
  AssetData bad = test::make_small_asset();
  bad.meta.frame_interval = -1;
  EXPECT_EQ(write_asset_file(bad, p).code(), StatusCode::invalid_argument);
  EXPECT_EQ(slurp(p), old);
  EXPECT_EQ(entries(), std::vector<std::string>{"wave.bwave"});
}

TEST_F(AssetWrite, MissingDirectoryAndMissingFile) {
  const Status w = write_asset_file(test::make_small_asset(), dir_ / "no" / "such" / "w.bwave");
  EXPECT_EQ(w.code(), StatusCode::io_error);
  Result<std::shared_ptr<const Asset>> r = Asset::load_file(dir_ / "missing.bwave");
  EXPECT_EQ(r.status().code(), StatusCode::io_error);
  EXPECT_TRUE(r.status().message().find("missing.bwave") != std::string::npos);
  Result<std::shared_ptr<const Asset>> d = Asset::load_file(dir_);
  EXPECT_EQ(d.status().code(), StatusCode::io_error);
  EXPECT_TRUE(d.status().message().find("not a regular file") != std::string::npos);
}

}  // namespace
}  // namespace breakwave
