// Google Benchmark of the runtime: the CPU build of a frame (advance, tiling, smoothing,
// normals, spray) on the default-beach-sized synthetic asset, its scaling in lines and outline
// vertices, the LOD knobs, and the cost of just writing the output bytes.
//
//   build-*/tests/runtime/bench_runtime --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstring>
#include <map>
#include <memory>

#include "breakwave/wave_instance.hpp"
#include "synthetic_asset.hpp"

namespace breakwave {
namespace {

std::shared_ptr<const Asset> asset_with_spacing(float spacing) {
  static std::map<float, std::shared_ptr<const Asset>> cache;  // benchmark process only
  auto& a = cache[spacing];
  if (!a) {
    testing::SyntheticAssetSpec spec;
    spec.vertex_spacing = spacing;
    a = testing::make_synthetic_asset(spec);
  }
  return a;
}

// One frame = advance(1/60) + build(view), after a warm-up that covers lips and spray.
void run_frames(benchmark::State& state, const std::shared_ptr<const Asset>& asset, const WaveSettings& s) {
  auto r = WaveInstance::create(asset, s);
  if (!r) {
    state.SkipWithError(r.status().message().c_str());
    return;
  }
  WaveInstancePtr w = std::move(r).value();
  FrameGeometry g;
  View view;
  view.eye = {3.0f, 1.5f, -1.0f};
  for (int i = 0; i < 240; ++i) {
    w->advance(1.0 / 60);
    w->build(view, g);
  }
  FrameStats sum{};
  for (auto _ : state) {
    w->advance(1.0 / 60);
    w->build(view, g);
    benchmark::DoNotOptimize(g.vertices.data());
    sum.advance_ms += g.stats.advance_ms;
    sum.tiling_ms += g.stats.tiling_ms;
    sum.smoothing_ms += g.stats.smoothing_ms;
    sum.normals_ms += g.stats.normals_ms;
    sum.spray_ms += g.stats.spray_ms;
  }
  const double n = double(state.iterations());
  state.counters["advance_ms"] = sum.advance_ms / n;
  state.counters["tiling_ms"] = sum.tiling_ms / n;
  state.counters["smoothing_ms"] = sum.smoothing_ms / n;
  state.counters["normals_ms"] = sum.normals_ms / n;
  state.counters["spray_ms"] = sum.spray_ms / n;
  state.counters["vertices"] = g.stats.vertices;
  state.counters["triangles"] = g.stats.triangles;
  state.counters["sprites"] = g.stats.sprites;
  state.counters["lines_built"] = g.stats.lines_built;
  // Time per output vertex, from the benchmark's own clock.
  state.counters["ns_per_vertex"] = benchmark::Counter(double(g.stats.vertices) * n,
                                                       benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetBytesProcessed(int64_t(n) * int64_t(g.vertices.size() * sizeof(SurfaceVertex) +
                                               g.indices.size() * 4 + g.sprites.size() * sizeof(SpraySprite)));
}

// The frame at the paper's scale and its curve in lines (256 = the paper's 256 slices).
void BM_Frame_Lines(benchmark::State& state) {
  WaveSettings s;
  s.lines = uint32_t(state.range(0));
  run_frames(state, asset_with_spacing(0.02f), s);
}
BENCHMARK(BM_Frame_Lines)->Arg(16)->Arg(32)->Arg(64)->Arg(128)->Arg(256)->Arg(512)->Arg(1024)
    ->Unit(benchmark::kMillisecond);

// The curve in outline vertices at 256 lines (vertex spacing 0.04 / 0.02 / 0.01 / 0.005 m).
void BM_Frame_OutlineVertices(benchmark::State& state) {
  WaveSettings s;
  s.lines = 256;
  run_frames(state, asset_with_spacing(0.04f / float(1 << state.range(0))), s);
}
BENCHMARK(BM_Frame_OutlineVertices)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

// LOD and quality knobs at 256 lines.
void BM_Frame_Decimation(benchmark::State& state) {
  WaveSettings s;
  s.lod.decimation_tolerance = float(state.range(0)) * 1e-4f;  // 0, 0.5, 1, 2, 5 mm
  run_frames(state, asset_with_spacing(0.02f), s);
}
BENCHMARK(BM_Frame_Decimation)->Arg(0)->Arg(5)->Arg(10)->Arg(20)->Arg(50)->Unit(benchmark::kMillisecond);

void BM_Frame_Thinning(benchmark::State& state) {
  WaveSettings s;
  s.lod.thinning_distance = float(state.range(0)) * 0.5f;  // off, 1, 2, 4 m (eye 1 m before line 0)
  run_frames(state, asset_with_spacing(0.02f), s);
}
BENCHMARK(BM_Frame_Thinning)->Arg(0)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);

void BM_Frame_SmoothingPasses(benchmark::State& state) {
  WaveSettings s;
  s.smoothing.passes = uint32_t(state.range(0));
  run_frames(state, asset_with_spacing(0.02f), s);
}
BENCHMARK(BM_Frame_SmoothingPasses)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

void BM_Frame_NoSpray(benchmark::State& state) {
  WaveSettings s;
  s.spray.enabled = false;
  run_frames(state, asset_with_spacing(0.02f), s);
}
BENCHMARK(BM_Frame_NoSpray)->Unit(benchmark::kMillisecond);

// Two threads through build_parallel (starts its threads every call).
void BM_Frame_Parallel2(benchmark::State& state) {
  WaveSettings s;
  auto w = WaveInstance::create(asset_with_spacing(0.02f), s).value();
  FrameGeometry g;
  for (int i = 0; i < 240; ++i) {
    w->advance(1.0 / 60);
    w->build(View{}, g);
  }
  for (auto _ : state) {
    w->advance(1.0 / 60);
    w->build_parallel(View{}, g, 2);
    benchmark::DoNotOptimize(g.vertices.data());
  }
}
BENCHMARK(BM_Frame_Parallel2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Just writing the bytes a 256-line frame outputs (vertices, indices, sprites): the floor.
void BM_WriteFrameBytes(benchmark::State& state) {
  WaveSettings s;
  auto w = WaveInstance::create(asset_with_spacing(0.02f), s).value();
  FrameGeometry g;
  for (int i = 0; i < 240; ++i) {
    w->advance(1.0 / 60);
    w->build(View{}, g);
  }
  FrameGeometry copy = g;
  for (auto _ : state) {
    for (size_t i = 0; i < copy.vertices.size(); ++i)
      copy.vertices[i] = {float(i), 0.5f, 0.25f, 0.0f, 1.0f, 0.0f, 0.0f};
    for (size_t i = 0; i < copy.indices.size(); ++i) copy.indices[i] = uint32_t(i);
    std::memset(copy.sprites.data(), 0, copy.sprites.size() * sizeof(SpraySprite));
    benchmark::DoNotOptimize(copy.vertices.data());
    benchmark::DoNotOptimize(copy.indices.data());
    benchmark::ClobberMemory();
  }
  state.counters["vertices"] = double(copy.vertices.size());
  state.counters["ns_per_vertex"] = benchmark::Counter(double(copy.vertices.size()) * double(state.iterations()),
                                                       benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetBytesProcessed(int64_t(state.iterations()) *
                          int64_t(copy.vertices.size() * sizeof(SurfaceVertex) + copy.indices.size() * 4 +
                                  copy.sprites.size() * sizeof(SpraySprite)));
}
BENCHMARK(BM_WriteFrameBytes)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace breakwave

BENCHMARK_MAIN();
