// Encode / decode time and size of a synthetic 300-frame asset of realistic size
// (~300 outline vertices and 100 splash particles a frame). Run:
//   build/tests/asset/asset_benchmark --benchmark_repetitions=5
// The counters report file bytes and the ratio against plain float32 records
// (8 bytes per outline vertex, 20 per splash particle).
#include <benchmark/benchmark.h>

#include "breakwave/asset.hpp"
#include "synthetic_asset.hpp"

namespace {

using namespace breakwave;

double plain_bytes(const AssetData& d) {
  double n = 0;
  for (const AssetFrame& f : d.frames) n += 8.0 * f.outline.size() + 20.0 * f.splash.size();
  return n;
}

void set_size_counters(benchmark::State& state, const AssetData& d,
                       const std::vector<std::byte>& bytes) {
  state.counters["file_bytes"] = double(bytes.size());
  state.counters["plain_f32_bytes"] = plain_bytes(d);
  state.counters["ratio"] = plain_bytes(d) / double(bytes.size());
}

void BM_EncodeAsset(benchmark::State& state) {
  const AssetData d = test::make_synthetic_asset({.frames = uint32_t(state.range(0))});
  std::vector<std::byte> bytes;
  for (auto _ : state) {
    Result<std::vector<std::byte>> r = encode_asset(d);
    if (!r) state.SkipWithError(r.status().message().c_str());
    bytes = std::move(r).value();
    benchmark::DoNotOptimize(bytes.data());
  }
  set_size_counters(state, d, bytes);
}
BENCHMARK(BM_EncodeAsset)->Arg(300)->Unit(benchmark::kMillisecond);

void BM_LoadAsset(benchmark::State& state) {
  const AssetData d = test::make_synthetic_asset({.frames = uint32_t(state.range(0))});
  const std::vector<std::byte> bytes = encode_asset(d).value();
  for (auto _ : state) {
    Result<std::shared_ptr<const Asset>> a = Asset::load_memory(bytes);
    if (!a) state.SkipWithError(a.status().message().c_str());
    benchmark::DoNotOptimize(a);
  }
  set_size_counters(state, d, bytes);
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(bytes.size()));
}
BENCHMARK(BM_LoadAsset)->Arg(300)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
