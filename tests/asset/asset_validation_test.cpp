// "Valid means playable" (issue 15): metadata that is non-finite or inconsistent, and a
// quantization step that decodes to absurd coordinates, are refused naming the field.
#include <gtest/gtest.h>

#include <cmath>

#include "breakwave/asset.hpp"
#include "crafted_assets.hpp"
#include "synthetic_asset.hpp"

namespace breakwave {
namespace {

TEST(AssetValidation, EveryCraftedFileIsRefusedNamingItsFieldOrLoads) {
  const std::vector<test::CraftedFile> files = test::crafted_files();
  ASSERT_GT(files.size(), 20u);
  for (const test::CraftedFile& f : files) {
    SCOPED_TRACE(f.name);
    ASSERT_FALSE(f.bytes.empty());
    Result<std::shared_ptr<const Asset>> a = Asset::load_memory(f.bytes, f.name + ".bwave");
    if (f.refusal.empty()) {
      EXPECT_TRUE(a.ok()) << a.status().message();
      continue;
    }
    ASSERT_FALSE(a.ok());
    EXPECT_EQ(a.status().code(), StatusCode::corrupt_data);
    EXPECT_NE(a.status().message().find(f.name + ".bwave"), std::string::npos)
        << a.status().message();
    EXPECT_NE(a.status().message().find(f.refusal), std::string::npos) << a.status().message();
  }
}

TEST(AssetValidation, LoopBoundsMustSpanTheStoredFrames) {
  AssetData d = test::make_small_asset();
  const uint32_t frames = uint32_t(d.frames.size());
  d.meta.loop_start = 4000000000u;
  d.meta.loop_end = 4000000000u + frames;
  EXPECT_TRUE(Asset::from_data(d).ok());
  d.meta.loop_end = 4294967295u;
  const Status s = Asset::from_data(d).status();
  EXPECT_NE(s.message().find("loop_end (4294967295)"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find(std::to_string(frames) + " stored frames"), std::string::npos)
      << s.message();
  d.meta.loop_start = d.meta.loop_end = 0;
  EXPECT_FALSE(Asset::from_data(d).ok());
}

TEST(AssetValidation, PointsMayLieWithinTheMarginOutsideTheDomain) {
  AssetData d = test::make_small_asset();  // domain [0, 3] x [0, 0.6]: margin 3 m
  ASSERT_EQ(asset_point_margin(d.meta), 3.0);
  d.frames[0].outline[0] = {-2.9f, 3.5f};  // a splash-height excursion, still inside
  EXPECT_TRUE(Asset::from_data(d).ok());
  d.frames[0].outline[0] = {6.5f, 0.3f};
  const Status s = Asset::from_data(d).status();
  EXPECT_NE(s.message().find("frame 0: outline vertex 0 (6.5, 0.300000012) lies outside"),
            std::string::npos)
      << s.message();
}

TEST(AssetValidation, TheWriterRefusesWhatTheReaderWould) {
  AssetData d = test::make_small_asset();
  d.meta.wave_height = std::nan("");
  Result<std::vector<std::byte>> b = encode_asset(d);
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.status().code(), StatusCode::invalid_argument);
  EXPECT_NE(b.status().message().find("metadata.wave_height"), std::string::npos)
      << b.status().message();
}

}  // namespace
}  // namespace breakwave
