// AssetBuilder: the loop segment, ground and metadata land in AssetData as the runtime reads it.
#include "breakwave/bake/pipeline/asset_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "breakwave/bake/version.hpp"

namespace breakwave::bake {
namespace {

Recording sample_recording(size_t frames) {
  Recording r;
  r.l0 = 0.02;
  r.frame_interval = 0.01;
  for (size_t f = 0; f < frames; ++f) {
    RecordedFrame rf;
    rf.time = 0.01 * static_cast<double>(f);
    for (int i = 0; i <= 10; ++i)
      rf.outline.push_back({0.1f * static_cast<float>(i), 0.3f + 0.01f * static_cast<float>((f + static_cast<size_t>(i)) % 7)});
    rf.splash.push_back({static_cast<uint32_t>(f), 0.5f, 0.6f, 0.4f, 1.5f});
    rf.splash.push_back({static_cast<uint32_t>(1000 + f), 0.7f, 0.8f, 0.7f, 0.5f});
    r.frames.push_back(std::move(rf));
  }
  return r;
}

LoopResult sample_loop(uint32_t start, uint32_t end) {
  LoopResult loop;
  loop.start = start;
  loop.end = end;
  loop.seam_error_rms = 0.001;
  loop.seam_error_max = 0.004;
  loop.frame_motion_rms = 0.002;
  loop.wave_height = 0.12;
  return loop;
}

TEST(AssetBuilder, CopiesTheSegmentAndFillsMetadata) {
  const Recording rec = sample_recording(30);
  const std::vector<Vec2f> ground{{0, 0}, {2, 0}, {3, 0.4f}};
  AssetMetadata meta;
  meta.scene_name = "beach";
  meta.wavemaker_period = 1.3;
  meta.domain_min = {-0.1f, -0.1f};
  meta.domain_max = {4, 1};
  meta.bake_settings = "[scene]\nname = \"beach\"\n";
  auto built = build_asset(rec, sample_loop(7, 23), ground, meta);
  ASSERT_TRUE(built.ok()) << built.status().message();
  const AssetData& d = built.value();
  EXPECT_EQ(d.meta.scene_name, "beach");
  EXPECT_EQ(d.meta.bake_settings, meta.bake_settings);
  EXPECT_DOUBLE_EQ(d.meta.particle_spacing, 0.02);
  EXPECT_DOUBLE_EQ(d.meta.frame_interval, 0.01);
  EXPECT_DOUBLE_EQ(d.meta.wavemaker_period, 1.3);
  EXPECT_DOUBLE_EQ(d.meta.wave_height, 0.12);  // the loop finder's estimate: none given
  EXPECT_EQ(d.meta.loop_start, 7u);
  EXPECT_EQ(d.meta.loop_end, 23u);
  EXPECT_DOUBLE_EQ(d.meta.seam_error_max, 0.004);
  EXPECT_DOUBLE_EQ(d.meta.seam_error_rms, 0.001);
  EXPECT_DOUBLE_EQ(d.meta.frame_motion_rms, 0.002);
  EXPECT_EQ(d.meta.tool_version, tool_version());
  EXPECT_EQ(d.ground_profile, ground);
  ASSERT_EQ(d.frames.size(), 16u);
  for (size_t k = 0; k < d.frames.size(); ++k) {
    EXPECT_EQ(d.frames[k].outline, rec.frames[7 + k].outline);
    EXPECT_EQ(d.frames[k].splash, rec.frames[7 + k].splash);
  }
  // The runtime accepts it, and it survives the file format within its quantisation.
  auto asset = Asset::from_data(d);
  ASSERT_TRUE(asset.ok()) << asset.status().message();
  auto bytes = encode_asset(d);
  ASSERT_TRUE(bytes.ok()) << bytes.status().message();
  auto loaded = Asset::load_memory(bytes.value(), "built.bwave");
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  const Asset& a = *loaded.value();
  EXPECT_EQ(a.metadata().loop_start, 7u);
  EXPECT_EQ(a.metadata().scene_name, "beach");
  ASSERT_EQ(a.frame_count(), 16u);
  for (size_t k = 0; k < a.frame_count(); ++k) {
    FrameView v = a.frame(k);
    ASSERT_EQ(v.outline.size(), d.frames[k].outline.size());
    for (size_t i = 0; i < v.outline.size(); ++i) {
      EXPECT_NEAR(v.outline[i].y, d.frames[k].outline[i].y, 0.02 / 256);
    }
    ASSERT_EQ(v.splash.size(), 2u);
    EXPECT_EQ(v.splash[1].id, d.frames[k].splash[1].id);
  }
}

TEST(AssetBuilder, KeepsGivenWaveHeightAndVersion) {
  AssetMetadata meta;
  meta.wave_height = 0.2;
  meta.tool_version = "breakwave-bake 9.9.9";
  auto built = build_asset(sample_recording(5), sample_loop(1, 4), {}, meta);
  ASSERT_TRUE(built.ok());
  EXPECT_DOUBLE_EQ(built->meta.wave_height, 0.2);
  EXPECT_EQ(built->meta.tool_version, "breakwave-bake 9.9.9");
}

TEST(AssetBuilder, RefusesBadSegments) {
  const Recording rec = sample_recording(10);
  EXPECT_FALSE(build_asset(rec, sample_loop(4, 4), {}, {}).ok());
  EXPECT_FALSE(build_asset(rec, sample_loop(5, 3), {}, {}).ok());
  auto past = build_asset(rec, sample_loop(2, 10), {}, {});  // frame sb must exist too
  EXPECT_NE(past.status().message().find("10 frames"), std::string::npos) << past.status().message();

  Recording hole = rec;
  hole.frames[5].outline.clear();
  auto h = build_asset(hole, sample_loop(2, 8), {}, {});
  EXPECT_NE(h.status().message().find("frame 5"), std::string::npos) << h.status().message();

  Recording unsorted = rec;
  std::swap(unsorted.frames[3].splash[0], unsorted.frames[3].splash[1]);
  auto u = build_asset(unsorted, sample_loop(2, 8), {}, {});
  EXPECT_NE(u.status().message().find("frame 3"), std::string::npos) << u.status().message();

  AssetMetadata upside_down;
  upside_down.domain_min = {1, 1};
  upside_down.domain_max = {0, 0};
  auto d = build_asset(rec, sample_loop(2, 8), {}, upside_down);
  EXPECT_NE(d.status().message().find("domain_min"), std::string::npos) << d.status().message();

  const std::vector<Vec2f> bad_ground{{0, 0}, {NAN, 1}};
  auto g = build_asset(rec, sample_loop(2, 8), bad_ground, {});
  EXPECT_NE(g.status().message().find("ground profile point 1"), std::string::npos) << g.status().message();
}

}  // namespace
}  // namespace breakwave::bake
