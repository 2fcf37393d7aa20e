// Google Benchmark of the runtime: the CPU build of a frame (advance, tiling, smoothing,
// normals, spray) on the default-beach-sized synthetic asset, its scaling in lines and outline
// vertices, the LOD knobs, and the cost of just writing the output bytes.
//
//   build-*/tests/runtime/bench_runtime --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
//
// BREAKWAVE_BENCH_ASSET=out/beach.bwave adds the same frame on that asset (BM_Asset_*). The
// BM_*Phases cases drive the job interface and time each phase in thread-CPU time (what a
// loaded, shared machine still measures fairly; the FrameStats phases are wall time).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <vector>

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

double thread_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

// The instance after a warm-up of 240 frames that covers lips and spray; null (and the
// benchmark skipped) when it cannot be made.
WaveInstancePtr warm_instance(benchmark::State& state, const std::shared_ptr<const Asset>& asset,
                              const WaveSettings& s, const View& view, FrameGeometry& g,
                              const WavePlacement& placement = {}) {
  auto r = WaveInstance::create(asset, s);
  if (!r) {
    state.SkipWithError(r.status().message().c_str());
    return nullptr;
  }
  WaveInstancePtr w = std::move(r).value();
  if (Status st = w->set_placement(placement); !st.ok()) {
    state.SkipWithError(st.message().c_str());
    return nullptr;
  }
  for (int i = 0; i < 240; ++i) {
    w->advance(1.0 / 60);
    w->build(view, g);
  }
  return w;
}

// One frame = advance(1/60) + build(view), after a warm-up that covers lips and spray.
void run_frames(benchmark::State& state, const std::shared_ptr<const Asset>& asset,
                const WaveSettings& s) {
  FrameGeometry g;
  View view;
  view.eye = {3.0f, 1.5f, -1.0f};
  WaveInstancePtr w = warm_instance(state, asset, s, view, g);
  if (!w) return;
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
  state.counters["ns_per_vertex"] = benchmark::Counter(
      double(g.stats.vertices) * n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetBytesProcessed(int64_t(n) *
                          int64_t(g.vertices.size() * sizeof(SurfaceVertex) + g.indices.size() * 4 +
                                  g.sprites.size() * sizeof(SpraySprite)));
}

// One frame through the job interface on this thread, each phase timed in thread-CPU time.
void run_phases(benchmark::State& state, const std::shared_ptr<const Asset>& asset, uint32_t lines,
                const WavePlacement& placement = {}) {
  WaveSettings s;
  s.lines = lines;
  FrameGeometry g;
  View view;
  view.eye = {3.0f, 1.5f, -1.0f};
  WaveInstancePtr w = warm_instance(state, asset, s, view, g, placement);
  if (!w) return;
  BuildWorker worker = w->make_worker();
  double phase_ms[5] = {};  // advance, tiling (with culling), smoothing, normals, spray
  for (auto _ : state) {
    double t = thread_ms();
    w->advance(1.0 / 60);
    double t1 = thread_ms();
    phase_ms[0] += t1 - t;
    t = t1;
    Result<BuildPlan> plan = w->begin_build(view, g);
    for (uint32_t st = 0; st < plan->stage_count; ++st) {
      w->run_stage(st, 0, plan->items[st], worker, g);
      t1 = thread_ms();
      phase_ms[1 + int(plan->phase[st])] += t1 - t;
      t = t1;
    }
    w->end_build(g);
    benchmark::DoNotOptimize(g.vertices.data());
  }
  const double n = double(state.iterations());
  const char* names[5] = {"advance_cpu_ms", "tiling_cpu_ms", "smoothing_cpu_ms", "normals_cpu_ms",
                          "spray_cpu_ms"};
  double total = 0;
  for (int i = 0; i < 5; ++i) state.counters[names[i]] = phase_ms[i] / n, total += phase_ms[i] / n;
  state.counters["build_cpu_ms"] = total;
  state.counters["vertices"] = g.stats.vertices;
  state.counters["sprites"] = g.stats.sprites;
  state.counters["ns_per_vertex_cpu"] =
      total * 1e6 / double(std::max<uint32_t>(1, g.stats.vertices));
}

void BM_Frame_Phases(benchmark::State& state) {
  run_phases(state, asset_with_spacing(0.02f), uint32_t(state.range(0)));
}
BENCHMARK(BM_Frame_Phases)->Arg(256)->Unit(benchmark::kMillisecond);

// A 12 m bay: the coast is an arc bending towards the shore (the synthetic flume is 6 m, the
// 256 lines span 5.1 m of it), optionally with the edge taper.
WavePlacement curved_coast(bool taper) {
  WavePlacement p;
  p.position = {40.0f, 1.0f, -20.0f};
  p.heading = 0.5f;
  for (int i = 0; i <= 12; ++i) {
    const float a = 6.0f / 12.0f * float(i) / 12;
    p.coast.push_back({12.0f - 12.0f * std::cos(a), 12.0f * std::sin(a)});
  }
  if (taper) p.taper = {0.5f, 0.5f};
  return p;
}

// Placement at 256 lines, in thread-CPU time: the same frames built by three instances in
// lockstep (so each frame's content is the same for all three): the identity (the flume frame),
// the curved coast, and the curved coast with the edge taper. build_*_ms per frame, and the
// ratios against the identity.
void BM_Frame_Placement(benchmark::State& state) {
  WaveSettings s;
  s.lines = 256;
  View view;
  view.eye = {3.0f, 1.5f, -1.0f};
  FrameGeometry g[3];
  const WavePlacement placements[3] = {WavePlacement{}, curved_coast(false), curved_coast(true)};
  WaveInstancePtr w[3];
  for (int i = 0; i < 3; ++i)
    if (!(w[i] = warm_instance(state, asset_with_spacing(0.02f), s, view, g[i], placements[i])))
      return;
  double ms[3] = {};
  for (auto _ : state)
    for (int i = 0; i < 3; ++i) {
      w[i]->advance(1.0 / 60);
      const double t = thread_ms();
      w[i]->build(view, g[i]);
      ms[i] += thread_ms() - t;
    }
  const double n = double(state.iterations());
  state.counters["build_identity_ms"] = ms[0] / n;
  state.counters["build_coast_ms"] = ms[1] / n;
  state.counters["build_coast_taper_ms"] = ms[2] / n;
  state.counters["coast_ratio"] = ms[1] / ms[0];
  state.counters["coast_taper_ratio"] = ms[2] / ms[0];
}
BENCHMARK(BM_Frame_Placement)->Unit(benchmark::kMillisecond);

// Water queries on one core, in batches over the wave (256 lines, along the curved coast):
// state.range(0) = 0 heights only (water_heights), 1 everything (sample_water: height, normal,
// velocity).
void BM_Query(benchmark::State& state) {
  WaveSettings s;
  s.lines = 256;
  FrameGeometry g;
  View view;
  WaveInstancePtr w =
      warm_instance(state, asset_with_spacing(0.02f), s, view, g, curved_coast(false));
  if (!w) return;
  const WorldBox box = w->frame_bounds();
  // Points on the wave: a scattered 128 x 128 grid over its box, those the queries say are on
  // it (state.range(1) = 0: every grid point, about half of them off the wave).
  std::vector<std::array<float, 2>> xz;
  for (size_t i = 0; i < 128 * 128; ++i) {
    const std::array<float, 2> p{
        box.lo[0] + (box.hi[0] - box.lo[0]) * float((i * 37) % 128) / 128.0f,
        box.lo[2] + (box.hi[2] - box.lo[2]) * float(i / 128) / 128.0f};
    bool on = false;
    (void)w->water_height(p[0], p[1], &on);
    if (on || state.range(1) == 0) xz.push_back(p);
  }
  std::vector<float> h(xz.size());
  std::vector<uint8_t> on(xz.size());
  std::vector<WaterSample> out(xz.size());
  for (auto _ : state) {
    if (state.range(0) == 0)
      w->water_heights(xz, h, on);
    else
      w->sample_water(xz, out);
    benchmark::DoNotOptimize(h.data());
    benchmark::DoNotOptimize(out.data());
  }
  w->water_heights(xz, h, on);
  state.counters["on_wave"] =
      double(std::count(on.begin(), on.end(), uint8_t(1))) / double(xz.size());
  state.counters["ns_per_point"] =
      benchmark::Counter(double(xz.size()) * double(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Query)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMicrosecond);

// The frame at the paper's scale and its curve in lines (256 = the paper's 256 slices).
void BM_Frame_Lines(benchmark::State& state) {
  WaveSettings s;
  s.lines = uint32_t(state.range(0));
  run_frames(state, asset_with_spacing(0.02f), s);
}
BENCHMARK(BM_Frame_Lines)
    ->Arg(16)
    ->Arg(32)
    ->Arg(64)
    ->Arg(128)
    ->Arg(256)
    ->Arg(512)
    ->Arg(1024)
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
BENCHMARK(BM_Frame_Decimation)
    ->Arg(0)
    ->Arg(5)
    ->Arg(10)
    ->Arg(20)
    ->Arg(50)
    ->Unit(benchmark::kMillisecond);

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

// Two threads through build_parallel (the instance's persistent pool).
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
// Exact time: set_time at 256 lines to a time near the start, an hour and 60,000 s in (the
// seek that took 3.8 s by advancing), and a year in; each iteration seeks one tick further.
void BM_SetTime(benchmark::State& state) {
  WaveSettings s = default_wave_settings();
  s.lines = 256;
  auto r = WaveInstance::create(asset_with_spacing(0.02f), s);
  if (!r) {
    state.SkipWithError(r.status().message().c_str());
    return;
  }
  double t = double(state.range(0));
  for (auto _ : state) {
    benchmark::DoNotOptimize(r.value()->set_time(t));
    t += 1.0 / 60;
  }
}
BENCHMARK(BM_SetTime)->Arg(1)->Arg(3600)->Arg(60000)->Arg(31536000)->Unit(benchmark::kMicrosecond);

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
    std::fill(copy.sprites.begin(), copy.sprites.end(), SpraySprite{});
    benchmark::DoNotOptimize(copy.vertices.data());
    benchmark::DoNotOptimize(copy.indices.data());
    benchmark::ClobberMemory();
  }
  state.counters["vertices"] = double(copy.vertices.size());
  state.counters["ns_per_vertex"] =
      benchmark::Counter(double(copy.vertices.size()) * double(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetBytesProcessed(int64_t(state.iterations()) *
                          int64_t(copy.vertices.size() * sizeof(SurfaceVertex) +
                                  copy.indices.size() * 4 +
                                  copy.sprites.size() * sizeof(SpraySprite)));
}
BENCHMARK(BM_WriteFrameBytes)->Unit(benchmark::kMillisecond);

// The same frames on a real asset (BREAKWAVE_BENCH_ASSET): the line curve and the phases.
void register_asset_benchmarks(const char* path) {
  auto r = Asset::load_file(path);
  if (!r) {
    std::fprintf(stderr, "BREAKWAVE_BENCH_ASSET=%s: %s\n", path, r.status().message().c_str());
    return;
  }
  std::shared_ptr<const Asset> asset = r.value();
  benchmark::RegisterBenchmark("BM_Asset_Lines",
                               [asset](benchmark::State& st) {
                                 WaveSettings s;
                                 s.lines = uint32_t(st.range(0));
                                 run_frames(st, asset, s);
                               })
      ->Arg(16)
      ->Arg(64)
      ->Arg(256)
      ->Arg(1024)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(
      "BM_Asset_Phases",
      [asset](benchmark::State& st) { run_phases(st, asset, uint32_t(st.range(0))); })
      ->Arg(256)
      ->Unit(benchmark::kMillisecond);
}

}  // namespace
}  // namespace breakwave

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (const char* path = std::getenv("BREAKWAVE_BENCH_ASSET"))
    breakwave::register_asset_benchmarks(path);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
