// Round trip: what is stored exactly (metadata, ground, counts, ids) comes back bit for
// bit; quantized values (frame coordinates, n/n0, speed) come back within the documented
// bound: half a quantization step, plus float32 rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "asset_format.hpp"
#include "breakwave/asset.hpp"
#include "synthetic_asset.hpp"

namespace breakwave {
namespace {

std::shared_ptr<const Asset> round_trip(const AssetData& d, double* step = nullptr) {
  Result<std::vector<std::byte>> bytes = encode_asset(d);
  EXPECT_TRUE(bytes.ok()) << bytes.status().message();
  if (!bytes) return nullptr;
  if (step) {
    Result<AssetFileLayout> layout = describe_asset_file(bytes.value());
    EXPECT_TRUE(layout.ok()) << layout.status().message();
    *step = layout.ok() ? layout->quantization_step : 0;
  }
  Result<std::shared_ptr<const Asset>> a = Asset::load_memory(bytes.value(), "roundtrip");
  EXPECT_TRUE(a.ok()) << a.status().message();
  return a ? a.value() : nullptr;
}

// The documented bound: step/2 from rounding to the grid, plus half an ulp of the float
// the decoded double is rounded to (at most |v| * 2^-24), plus double rounding slack.
void expect_near_q(float got, float want, double step, const char* what) {
  const double bound = step / 2 + std::abs(double(want)) * std::ldexp(1.0, -24) + 1e-12;
  EXPECT_LE(std::abs(double(got) - double(want)), bound) << what;
}

void expect_round_trip(const AssetData& d) {
  double step = 0;
  std::shared_ptr<const Asset> a = round_trip(d, &step);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->metadata(), d.meta);
  ASSERT_EQ(a->ground_profile().size(), d.ground_profile.size());
  for (size_t i = 0; i < d.ground_profile.size(); ++i)
    EXPECT_EQ(a->ground_profile()[i], d.ground_profile[i]);  // stored exactly
  ASSERT_EQ(a->frame_count(), d.frames.size());
  for (size_t f = 0; f < d.frames.size(); ++f) {
    const FrameView v = a->frame(f);
    const AssetFrame& want = d.frames[f];
    ASSERT_EQ(v.outline.size(), want.outline.size()) << "frame " << f;
    for (size_t i = 0; i < want.outline.size(); ++i) {
      expect_near_q(v.outline[i].x, want.outline[i].x, step, "outline x");
      expect_near_q(v.outline[i].y, want.outline[i].y, step, "outline y");
    }
    ASSERT_EQ(v.splash.size(), want.splash.size()) << "frame " << f;
    for (size_t i = 0; i < want.splash.size(); ++i) {
      EXPECT_EQ(v.splash[i].id, want.splash[i].id);
      expect_near_q(v.splash[i].x, want.splash[i].x, step, "splash x");
      expect_near_q(v.splash[i].y, want.splash[i].y, step, "splash y");
      expect_near_q(v.splash[i].density_ratio, want.splash[i].density_ratio,
                    asset_format::kDensityStep, "density ratio");
      expect_near_q(v.splash[i].vx, want.splash[i].vx, asset_format::kVelocityStep, "vx");
      expect_near_q(v.splash[i].vy, want.splash[i].vy, asset_format::kVelocityStep, "vy");
    }
  }
}

TEST(AssetRoundTrip, SmallAsset) { expect_round_trip(test::make_small_asset()); }

TEST(AssetRoundTrip, RealisticSizedAsset) {
  expect_round_trip(test::make_synthetic_asset({.frames = 70}));
}

TEST(AssetRoundTrip, StepIsFarBelowParticleSpacing) {
  const AssetData d = test::make_small_asset();
  double step = 0;
  ASSERT_TRUE(round_trip(d, &step));
  // The error bound step/2 must be small against l0 (the issue asks for <= l0/100).
  EXPECT_GT(step, 0);
  EXPECT_LE(step / 2, d.meta.particle_spacing / 100);
}

TEST(AssetRoundTrip, ZeroParticleSpacingAndCoincidentPoints) {
  AssetData d = test::make_small_asset();
  d.meta.particle_spacing = 0;  // allowed by validation; the step then follows the extent
  expect_round_trip(d);
  for (AssetFrame& f : d.frames) {
    for (Vec2f& p : f.outline) p = {1.25f, -0.5f};
    for (SplashParticle& s : f.splash) s.x = 1.25f, s.y = -0.5f;
  }
  std::shared_ptr<const Asset> a = round_trip(d);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->frame(0).outline[0], (Vec2f{1.25f, -0.5f}));  // one point: no error at all
}

TEST(AssetRoundTrip, UnsortedAndLargeSplashIdsStillRoundTrip) {
  AssetData d = test::make_small_asset();
  d.frames[5].splash = {{4000000000u, 1.0f, 0.4f, 0.5f, 2.0f},
                        {7u, 1.1f, 0.41f, 0.6f, 2.5f},
                        {7u, 1.2f, 0.42f, 0.7f, 3.0f}};
  expect_round_trip(d);
}

TEST(AssetRoundTrip, SingleFrameWithNothingInIt) {
  AssetData d = test::make_small_asset();
  d.frames.resize(1);
  d.meta.loop_end = d.meta.loop_start + 1;
  d.frames[0] = {};
  d.ground_profile.clear();
  d.meta.scene_name.clear();
  expect_round_trip(d);
}

TEST(AssetRoundTrip, SameInputGivesSameBytes) {
  const AssetData d = test::make_synthetic_asset({.frames = 40});
  Result<std::vector<std::byte>> a = encode_asset(d);
  Result<std::vector<std::byte>> b = encode_asset(test::make_synthetic_asset({.frames = 40}));
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a.value(), b.value());
  AssetData changed = d;
  changed.frames[39].splash[0].vx += 1.0f;
  Result<std::vector<std::byte>> c = encode_asset(changed);
  ASSERT_TRUE(c.ok());
  EXPECT_NE(a.value(), c.value());
}

TEST(AssetRoundTrip, DecodeThenEncodeIsAFixedPoint) {
  // Decoded coordinates lie on the grid, so re-encoding them gives the same bytes.
  Result<std::vector<std::byte>> first = encode_asset(test::make_small_asset());
  ASSERT_TRUE(first.ok());
  Result<std::shared_ptr<const Asset>> a = Asset::load_memory(first.value());
  ASSERT_TRUE(a.ok()) << a.status().message();
  Result<std::vector<std::byte>> second = encode_asset(a.value()->data());
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(first.value(), second.value());
}

TEST(AssetEncode, RefusesWhatTheReaderWouldRefuse) {
  AssetData d = test::make_small_asset();
  d.frames[2].outline[1].y = std::numeric_limits<float>::quiet_NaN();
  Result<std::vector<std::byte>> bytes = encode_asset(d);
  ASSERT_FALSE(bytes.ok());
  EXPECT_EQ(bytes.status().code(), StatusCode::invalid_argument);
  EXPECT_NE(bytes.status().message().find("frame 2"), std::string::npos)
      << bytes.status().message();
  d = test::make_small_asset();
  d.frames.clear();
  EXPECT_EQ(encode_asset(d).status().code(), StatusCode::invalid_argument);
}

TEST(AssetEncode, RefusesCoordinatesTooLargeToQuantize) {
  AssetData d = test::make_small_asset();
  d.frames[0].outline[0].x = 1e35f;
  Result<std::vector<std::byte>> bytes = encode_asset(d);
  ASSERT_FALSE(bytes.ok());
  EXPECT_EQ(bytes.status().code(), StatusCode::invalid_argument);
}

}  // namespace
}  // namespace breakwave
