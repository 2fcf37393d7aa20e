// A test fixture with its own empty directory, dir_, under the system's temp directory: named
// for the process, the suite and the test (so parallel ctest runs never share one), removed
// after the test even where a test took its write permission away.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace breakwave::test {

class TempDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("breakwave_" + std::string(t->test_suite_name()) + "_" + std::to_string(::getpid()) +
            "_" + t->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::permissions(dir_, std::filesystem::perms::owner_all,
                                 std::filesystem::perm_options::add, ec);
    std::filesystem::remove_all(dir_, ec);
  }
  // The names in a directory (dir_ by default), sorted.
  std::vector<std::string> entries(const std::filesystem::path& d) const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(d))
      names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  std::vector<std::string> entries() const { return entries(dir_); }

  std::filesystem::path dir_;
};

}  // namespace breakwave::test
