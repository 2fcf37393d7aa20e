// write_asset_file is atomic: on any failure the old file survives byte for byte and no
// temp file is left in the directory.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "asset_file_io.hpp"
#include "breakwave/asset.hpp"
#include "synthetic_asset.hpp"

namespace breakwave {
namespace {

namespace fs = std::filesystem;

class AssetWrite : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("breakwave-asset-write-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add);
    fs::remove_all(dir_);
  }
  static std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path dir_;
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

TEST_F(AssetWrite, RenameFailureKeepsTheTargetAndLeavesNoTemp) {
  // The target is a non-empty directory: the temp file is written, the rename fails.
  const fs::path p = dir_ / "wave.bwave";
  fs::create_directories(p / "keep");
  const Status s = write_asset_file(test::make_small_asset(), p);
  EXPECT_EQ(s.code(), StatusCode::io_error);
  EXPECT_TRUE(s.message().find("rename") != std::string::npos) << s.message();
  EXPECT_TRUE(fs::is_directory(p / "keep"));
  EXPECT_EQ(entries(), std::vector<std::string>{"wave.bwave"});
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
