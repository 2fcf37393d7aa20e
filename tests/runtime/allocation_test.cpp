// advance() and build() allocate nothing in steady state, and create plus the first build
// allocate no more than estimate_create_cost() says: every global operator new in this
// executable is counted, with its bytes.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "breakwave/wave_instance.hpp"
#include "instance_helpers.hpp"
#include "synthetic_asset.hpp"

namespace {
std::atomic<uint64_t> g_allocations{0};  // test instrumentation only
std::atomic<uint64_t> g_bytes{0};        // all bytes ever asked for (frees not subtracted)

void* counted(std::size_t n) {
  ++g_allocations;
  g_bytes += n;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return counted(n); }
void* operator new[](std::size_t n) { return counted(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace breakwave {
namespace {

TEST(Allocation, SteadyStateAdvanceAndBuildAllocateNothing) {
  auto asset = testing::make_synthetic_asset();
  for (bool cull : {false, true}) {
    WaveSettings s = default_wave_settings();
    s.lines = 64;
    s.smoothing.passes = 2;
    s.lod.thinning_distance = cull ? 1.5f : 0.0f;
    auto w = testing::make_instance(asset, s);
    ASSERT_TRUE(w);
    FrameGeometry g;
    View v;
    v.eye = {3, 1, 0};
    BuildWorker worker = w->make_worker();
    ASSERT_TRUE(w->build(v, g).ok());  // first use: buffers grow here
    const uint64_t before = g_allocations.load();
    for (int f = 0; f < 600; ++f) {  // ten seconds: lips, spray births and deaths, a wrap
      ASSERT_TRUE(w->advance(1.0 / 60).ok());
      ASSERT_TRUE(w->build(v, g).ok());
      if (f % 100 == 0) {  // the job interface too
        Result<BuildPlan> plan = w->begin_build(v, g);
        ASSERT_TRUE(plan.ok());
        for (uint32_t st = 0; st < plan->stage_count; ++st)
          w->run_stage(st, 0, plan->items[st], worker, g);
        ASSERT_TRUE(w->end_build(g).ok());
      }
    }
    EXPECT_EQ(g_allocations.load() - before, 0u) << (cull ? "with thinning" : "all lines");
    EXPECT_GT(g.stats.sprites, 0u);
  }
}

// The estimate create checks against limits.max_create_bytes bounds what create and the first
// build ask for in all (so also their peak), across settings that weigh its terms differently.
TEST(Allocation, CreateAndFirstBuildStayWithinTheEstimate) {
  auto asset = testing::make_synthetic_asset();
  for (int variant = 0; variant < 4; ++variant) {
    WaveSettings s = default_wave_settings();
    s.lines = variant == 1 ? 16 : variant == 2 ? 1024 : 256;
    s.lod.decimation_tolerance = variant == 1 ? 0.002f : 0.0f;
    s.spray.enabled = variant != 2;
    s.smoothing.passes = variant == 3 ? 4 : 1;
    s.noise.table_length = variant == 3 ? 4096 : 1024;
    const CreateCost cost = estimate_create_cost(*asset, s);
    const uint64_t before = g_bytes.load();
    auto w = testing::make_instance(asset, s);
    ASSERT_TRUE(w);
    FrameGeometry g;
    ASSERT_TRUE(w->build(View{}, g).ok());
    const uint64_t used = g_bytes.load() - before;
    EXPECT_LE(used, cost.bytes) << "variant " << variant;
    EXPECT_GT(used, cost.bytes / 8) << "variant " << variant << ": the estimate is far too loose";
  }
}

// Along a coast with the edge taper: builds, water queries and bounds allocate nothing.
TEST(Allocation, PlacedBuildsAndWaterQueriesAllocateNothing) {
  auto w = testing::make_instance(testing::make_synthetic_asset(), default_wave_settings());
  ASSERT_TRUE(w);
  WavePlacement p;
  p.coast = {{0, 0}, {0.5f, 3.0f}, {1.5f, 6.0f}};
  p.taper = {0.3f, 0.3f};
  ASSERT_TRUE(w->set_placement(p).ok());  // allocates (once)
  FrameGeometry g;
  ASSERT_TRUE(w->build(View{}, g).ok());
  std::vector<std::array<float, 2>> xz(256);
  for (size_t i = 0; i < xz.size(); ++i) xz[i] = {0.02f * float(i), 0.01f * float(i)};
  std::vector<float> h(xz.size());
  std::vector<WaterSample> samples(xz.size());
  const uint64_t before = g_allocations.load();
  float sum = 0;
  for (int f = 0; f < 120; ++f) {
    ASSERT_TRUE(w->advance(1.0 / 60).ok());
    ASSERT_TRUE(w->build(View{}, g).ok());
    ASSERT_TRUE(w->water_heights(xz, h).ok());
    ASSERT_TRUE(w->sample_water(xz, samples).ok());
    sum += w->water_height(1.0f, 1.0f).value() + w->frame_bounds().hi[1] + w->loop_bounds().lo[1];
  }
  EXPECT_EQ(g_allocations.load() - before, 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

// build_parallel starts its pool on the first call; later calls with the same thread count
// reuse it and allocate nothing.
TEST(Allocation, SteadyStateParallelBuildAllocatesNothing) {
  auto asset = testing::make_synthetic_asset();
  WaveSettings s = default_wave_settings();
  s.lines = 64;
  auto w = testing::make_instance(asset, s);
  ASSERT_TRUE(w);
  FrameGeometry g;
  ASSERT_TRUE(w->build_parallel(View{}, g, 3).ok());  // first use: the pool and buffers
  const uint64_t before = g_allocations.load();
  for (int f = 0; f < 300; ++f) {
    ASSERT_TRUE(w->advance(1.0 / 60).ok());
    ASSERT_TRUE(w->build_parallel(View{}, g, 3).ok());
  }
  EXPECT_EQ(g_allocations.load() - before, 0u);
  EXPECT_GT(g.stats.triangles, 0u);
}

}  // namespace
}  // namespace breakwave
