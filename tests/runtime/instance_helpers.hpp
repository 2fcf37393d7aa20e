// Helpers shared by the WaveInstance tests.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "breakwave/wave_instance.hpp"

namespace breakwave::testing {

inline WaveInstancePtr make_instance(std::shared_ptr<const Asset> asset, const WaveSettings& s) {
  auto r = WaveInstance::create(std::move(asset), s);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return r ? std::move(r).value() : nullptr;
}

// Every index in range, every float finite, every normal unit length.
inline void expect_sane(const FrameGeometry& g) {
  for (uint32_t i : g.indices) ASSERT_LT(i, g.vertices.size());
  for (const SurfaceVertex& v : g.vertices) {
    ASSERT_TRUE(std::isfinite(v.px) && std::isfinite(v.py) && std::isfinite(v.pz));
    ASSERT_TRUE(std::isfinite(v.nx) && std::isfinite(v.ny) && std::isfinite(v.nz));
    ASSERT_NEAR(v.nx * v.nx + v.ny * v.ny + v.nz * v.nz, 1.0f, 1e-3f);
    ASSERT_TRUE(v.foam >= 0 && v.foam <= 1);
  }
  for (const SpraySprite& s : g.sprites) {
    ASSERT_TRUE(std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.z) &&
                std::isfinite(s.size));
    ASSERT_TRUE(std::isfinite(s.r) && std::isfinite(s.g) && std::isfinite(s.b) &&
                std::isfinite(s.a));
  }
  EXPECT_EQ(g.stats.vertices, g.vertices.size());
  EXPECT_EQ(g.stats.triangles * 3, g.indices.size());
  EXPECT_EQ(g.stats.sprites, g.sprites.size());
}

// A build through the job interface, each stage split unevenly and its ranges run out of order.
inline void build_with_jobs(WaveInstance& w, const View& view, FrameGeometry& out) {
  Result<BuildPlan> plan = w.begin_build(view, out);
  ASSERT_TRUE(plan.ok()) << plan.status().message();
  BuildWorker a = w.make_worker(), b = w.make_worker();
  for (uint32_t s = 0; s < plan->stage_count; ++s) {
    const uint32_t n = plan->items[s], mid = n / 3;
    w.run_stage(s, mid, n, b, out);
    w.run_stage(s, 0, mid, a, out);
  }
  ASSERT_TRUE(w.end_build(out).ok());
}

// FNV-1a over the geometry, for determinism checks.
inline uint64_t geometry_hash(const FrameGeometry& g) {
  uint64_t h = 1469598103934665603ull;
  const auto add = [&](const void* p, size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  add(g.vertices.data(), g.vertices.size() * sizeof(SurfaceVertex));
  add(g.indices.data(), g.indices.size() * sizeof(uint32_t));
  add(g.sprites.data(), g.sprites.size() * sizeof(SpraySprite));
  return h;
}

}  // namespace breakwave::testing
