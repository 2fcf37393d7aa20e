// The bake job on a tiny scene: determinism, file round trip, cancellation, bad keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "breakwave/bake/bake_job.hpp"

namespace breakwave::bake {
namespace {

const std::string kTiny = std::string(BREAKWAVE_TEST_DATA_DIR) + "/tiny.toml";

// One thread: the tiny scene gains nothing from two, and on a loaded machine OpenMP's
// barriers cost far more than the work.
BakeSettings tiny_settings() {
#ifdef _OPENMP
  omp_set_num_threads(1);
#endif
  BakeSettings s;
  s.loop.min_periods = 1;
  s.loop.max_periods = 2;
  return s;
}

Result<BakeOutput> bake_tiny(const std::vector<std::string>& overrides = {}) {
  BakeSettings settings = tiny_settings();
  auto scene = load_baked_scene(kTiny, Preset::standard, overrides, &settings.bake_settings);
  if (!scene.ok()) return scene.status();
  return run_bake(scene.value(), settings);
}

TEST(BakeJob, SameSceneTwiceGivesIdenticalBytes) {
  auto a = bake_tiny();
  auto b = bake_tiny();
  ASSERT_TRUE(a.ok()) << a.status().message();
  ASSERT_TRUE(b.ok()) << b.status().message();
  auto bytes_a = encode_asset(a.value().asset);
  auto bytes_b = encode_asset(b.value().asset);
  ASSERT_TRUE(bytes_a.ok() && bytes_b.ok());
  EXPECT_GT(bytes_a.value().size(), 1000u);
  EXPECT_TRUE(bytes_a.value() == bytes_b.value());
}

#ifdef _OPENMP
// The bake the CLI runs on both cores gives the bytes of the one-thread bake.
TEST(BakeJob, ThreadCountDoesNotChangeTheBytes) {
  auto one = bake_tiny();  // tiny_settings() asks for one thread
  BakeSettings settings = tiny_settings();
  omp_set_num_threads(2);
  auto scene = load_baked_scene(kTiny, Preset::standard, {}, &settings.bake_settings);
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  auto two = run_bake(scene.value(), settings);
  omp_set_num_threads(1);
  ASSERT_TRUE(one.ok() && two.ok());
  EXPECT_TRUE(encode_asset(one.value().asset).value() == encode_asset(two.value().asset).value());
}
#endif

TEST(BakeJob, ChangedSettingChangesTheAsset) {
  auto a = bake_tiny();
  auto b = bake_tiny({"wavemaker.stroke=0.05"});
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_FALSE(encode_asset(a.value().asset).value() == encode_asset(b.value().asset).value());
}

TEST(BakeJob, WriteAndLoadRoundTrip) {
  auto baked = bake_tiny();
  ASSERT_TRUE(baked.ok()) << baked.status().message();
  const AssetData& data = baked.value().asset;
  const BakeReport& r = baked.value().report;
  // The segment lies in the recording and spans the requested periods.
  EXPECT_EQ(data.meta.loop_end - data.meta.loop_start, data.frames.size());
  EXPECT_LE(data.meta.loop_end, r.frames_recorded);
  const double periods =
      double(data.frames.size()) * data.meta.frame_interval / data.meta.wavemaker_period;
  EXPECT_GE(periods, 1.0 - 1e-9);
  EXPECT_LE(periods, 2.0 + 1e-9);
  EXPECT_EQ(data.meta.scene_name, "tiny");
  EXPECT_DOUBLE_EQ(data.meta.particle_spacing, 0.04);
  EXPECT_DOUBLE_EQ(data.meta.still_water_level, 0.2);  // tiny.toml's water box at the paddle
  // Splash candidates carry the particle's velocity (format version 2), not only its speed.
  bool any_moving = false;
  for (const AssetFrame& f : data.frames)
    for (const SplashParticle& p : f.splash) any_moving |= p.vx != 0 || p.vy != 0;
  EXPECT_TRUE(any_moving || r.mean_splash == 0);
  EXPECT_NE(data.meta.bake_settings.find("[wavemaker]"), std::string::npos);
  EXPECT_GE(data.ground_profile.size(), 3u);
  EXPECT_GT(r.steps, 100);
  EXPECT_GT(r.timings.simulate, 0.0);

  const auto path = std::filesystem::temp_directory_path() / "breakwave_bake_job_roundtrip.bwave";
  ASSERT_TRUE(write_asset_file(data, path.string()).ok());
  auto loaded = Asset::load_file(path.string());
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  // The file quantises coordinates; frame counts, metadata and ids survive exactly.
  const AssetData& back = loaded.value()->data();
  EXPECT_EQ(back.frames.size(), data.frames.size());
  EXPECT_EQ(back.meta.loop_start, data.meta.loop_start);
  EXPECT_EQ(back.meta.bake_settings, data.meta.bake_settings);
  for (size_t i = 0; i < data.frames.size(); ++i) {
    ASSERT_EQ(back.frames[i].outline.size(), data.frames[i].outline.size()) << "frame " << i;
    ASSERT_EQ(back.frames[i].splash.size(), data.frames[i].splash.size()) << "frame " << i;
    for (size_t k = 0; k < data.frames[i].outline.size(); ++k)
      // Rounding to the l0/128 grid: at most l0/256, plus float rounding of the decode.
      ASSERT_NEAR(back.frames[i].outline[k].y, data.frames[i].outline[k].y, 1.001 * 0.04 / 256)
          << "frame " << i;
  }
  std::filesystem::remove(path);
}

// The seam blend is part of the bake: the metadata's seam error is the blended one, below the
// loop finder's D(sa, sb), and bake_settings says what was asked for and what was blended.
TEST(BakeJob, BlendsTheSeamAndRecordsIt) {
  BakeSettings settings = tiny_settings();
  settings.seam_blend_frames = 8;
  auto scene = load_baked_scene(kTiny, Preset::standard, {}, &settings.bake_settings);
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  auto blended = run_bake(scene.value(), settings);
  settings.seam_blend_frames = 0;
  auto plain = run_bake(scene.value(), settings);
  ASSERT_TRUE(blended.ok() && plain.ok());
  const BakeReport& r = blended.value().report;
  const AssetMetadata& m = blended.value().asset.meta;
  EXPECT_EQ(r.seam.frames, std::min<uint32_t>(8, r.loop.start));
  ASSERT_GT(r.seam.frames, 0u);
  const std::string note =
      "# --seam-blend 8 (" + std::to_string(r.seam.frames) + " frames blended)\n";
  ASSERT_GE(m.bake_settings.size(), note.size());
  EXPECT_EQ(m.bake_settings.substr(m.bake_settings.size() - note.size()), note);
  EXPECT_DOUBLE_EQ(m.seam_error_rms, r.seam.seam_error_rms);
  EXPECT_LT(m.seam_error_rms, r.loop.seam_error_rms);
  // Without the blend the metadata holds D(sa, sb) and the frames are the recording's.
  const BakeOutput& p = plain.value();
  EXPECT_DOUBLE_EQ(p.asset.meta.seam_error_rms, p.report.loop.seam_error_rms);
  for (size_t f = 0; f < p.asset.frames.size(); ++f)
    ASSERT_EQ(p.asset.frames[f].outline, p.recording.frames[p.report.loop.start + f].outline) << f;
  const size_t F = p.asset.frames.size();
  EXPECT_EQ(blended.value().asset.frames[F - r.seam.frames - 1],
            p.asset.frames[F - r.seam.frames - 1]);
  EXPECT_NE(blended.value().asset.frames[F - 1], p.asset.frames[F - 1]);
}

TEST(BakeJob, CancelStopsWithInterrupted) {
  BakeSettings settings = tiny_settings();
  auto scene = load_baked_scene(kTiny, Preset::standard, {});
  ASSERT_TRUE(scene.ok());
  std::atomic<bool> cancel{false};
  int calls = 0;
  // Cancel from the progress callback after a few reports, as a signal would mid-run.
  auto baked = run_bake(
      scene.value(), settings,
      [&](const BakeProgress&) {
        if (++calls == 3) cancel.store(true);
      },
      &cancel, 10);
  ASSERT_FALSE(baked.ok());
  EXPECT_NE(baked.status().message().find("interrupted"), std::string::npos)
      << baked.status().message();
}

TEST(BakeJob, LoopLongerThanTheRecordingFailsClearly) {
  BakeSettings settings = tiny_settings();
  settings.loop.min_periods = 10;
  settings.loop.max_periods = 12;
  auto scene = load_baked_scene(kTiny, Preset::standard, {});
  ASSERT_TRUE(scene.ok());
  auto baked = run_bake(scene.value(), settings);
  ASSERT_FALSE(baked.ok());
  EXPECT_NE(baked.status().message().find("loop segment"), std::string::npos)
      << baked.status().message();
}

TEST(BakeJob, BadSceneKeyIsNamed) {
  auto scene = load_baked_scene(kTiny, Preset::draft, {"physics.viscosity=1"});
  ASSERT_FALSE(scene.ok());
  EXPECT_NE(scene.status().message().find("physics.viscosity"), std::string::npos)
      << scene.status().message();
  auto range = load_baked_scene(kTiny, Preset::standard, {"wavemaker.period=-1"});
  ASSERT_FALSE(range.ok());
  EXPECT_NE(range.status().message().find("wavemaker.period"), std::string::npos)
      << range.status().message();
}

TEST(BakeJob, PresetNames) {
  EXPECT_EQ(parse_preset("draft").value(), Preset::draft);
  EXPECT_EQ(parse_preset("default").value(), Preset::standard);
  EXPECT_EQ(parse_preset("fine").value(), Preset::fine);
  ASSERT_FALSE(parse_preset("coarse").ok());
  EXPECT_NE(parse_preset("coarse").status().message().find("coarse"), std::string::npos);
}

}  // namespace
}  // namespace breakwave::bake
