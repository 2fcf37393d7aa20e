// A checked-in version-2.0 file pins the format: this reader must keep reading it, and the
// writer must keep producing it. If a change to the layout is deliberate, it needs a new
// version number (docs/asset-format.md) and then a new golden file:
//   build/tests/asset/bwave-make-test-files /tmp/f
//   cp /tmp/f/valid.bwave tests/asset/data/small-v2.0.bwave
// The version-1.0 file (small-v1.0.bwave, the same data before splash velocities and the
// still-water level) stays as the refused-old-version case.
#include <gtest/gtest.h>

#include <cstdio>

#include "breakwave/asset.hpp"
#include "synthetic_asset.hpp"

namespace breakwave {
namespace {

const std::string kGolden = std::string(BREAKWAVE_TEST_DATA_DIR) + "/small-v2.0.bwave";
const std::string kVersionOne = std::string(BREAKWAVE_TEST_DATA_DIR) + "/small-v1.0.bwave";

TEST(AssetGolden, VersionOneFileIsRefusedWithARebakeHint) {
  Result<std::shared_ptr<const Asset>> old = Asset::load_file(kVersionOne);
  ASSERT_FALSE(old.ok());
  EXPECT_EQ(old.status().code(), StatusCode::unsupported);
  const std::string& why = old.status().message();
  EXPECT_NE(why.find(kVersionOne), std::string::npos) << why;
  EXPECT_NE(why.find("version 1 asset: rebake with this tool"), std::string::npos) << why;
}

TEST(AssetGolden, VersionTwoFileStillLoadsToTheSameData) {
  Result<std::shared_ptr<const Asset>> golden = Asset::load_file(kGolden);
  ASSERT_TRUE(golden.ok()) << golden.status().message();
  Result<std::vector<std::byte>> fresh = encode_asset(test::make_small_asset());
  ASSERT_TRUE(fresh.ok());
  Result<std::shared_ptr<const Asset>> now = Asset::load_memory(fresh.value());
  ASSERT_TRUE(now.ok());
  // Same source data, same quantization: the decoded values must agree exactly.
  EXPECT_EQ(golden.value()->data(), now.value()->data());
}

TEST(AssetGolden, WriterStillProducesTheSameBytes) {
  // Re-encoding the decoded golden data involves only the writer and zstd (no libm), so
  // a difference means the writer changed - or a different zstd version compresses
  // differently, which is allowed but should be noticed.
  Result<std::shared_ptr<const Asset>> golden = Asset::load_file(kGolden);
  ASSERT_TRUE(golden.ok()) << golden.status().message();
  Result<std::vector<std::byte>> again = encode_asset(golden.value()->data());
  ASSERT_TRUE(again.ok());
  std::vector<std::byte> file;
  {
    FILE* f = std::fopen(kGolden.c_str(), "rb");
    ASSERT_NE(f, nullptr);
    std::byte buf[4096];
    size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) file.insert(file.end(), buf, buf + n);
    std::fclose(f);
  }
  EXPECT_EQ(again.value(), file) << "writer output differs from " << kGolden;
}

}  // namespace
}  // namespace breakwave
