// The CPU cost of one build, by phase, over a fixed run of frames: what scripts/build-ab.sh
// compares between two revisions. Only public API that the runtime has had since asset format
// 2.0 (b314e30), so the same file compiles against an older runtime.
//
//   bench_build ASSET|synthetic [FRAMES] [LINES] [straight|coast]
//
// Builds LINES lines (256) at full quality (the default settings) with the camera of
// bench_runtime, after a 240-frame warm-up, for FRAMES frames (480) of 1/60 s, each through
// the job interface on this thread, timed in thread-CPU time (fair on a shared machine). The
// frames are the same whatever the speed (unlike a benchmark that runs for a time), so two
// revisions build the same surfaces and sprites. Prints the median over frames of the whole
// build (begin_build .. end_build) and of each phase, in ms, the mean sprite count, and a digest
// of every timed frame's vertices, indices and sprites (FNV-1a over their bytes, 8 at a time): two
// runtimes that build the same output print the same digest. `coast` (a runtime with placement.hpp
// only) places the lines along a 12 m bay that starts at the flume's origin heading along +z, the
// curve of bench_runtime's BM_Frame_Placement, so the camera sees the same wave as on the straight
// flume.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "breakwave/wave_instance.hpp"
#if __has_include("breakwave/placement.hpp")
#include <cmath>

#include "breakwave/placement.hpp"
#define BENCH_BUILD_HAS_PLACEMENT 1
#endif
#include "synthetic_asset.hpp"

namespace {

double thread_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

// FNV-1a, 64 bits, over n bytes taken 8 at a time (the rest one by one): a frame's output is
// a megabyte, and the digest should not take longer than the build.
uint64_t fnv1a(uint64_t h, const void* data, size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    uint64_t word;
    std::memcpy(&word, p + i, 8);
    h = (h ^ word) * 0x100000001b3ull;
  }
  for (; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace breakwave;
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s ASSET|synthetic [FRAMES] [LINES]\n", argv[0]);
    return 2;
  }
  const std::string which = argv[1];
  const int frames = argc > 2 ? std::atoi(argv[2]) : 480;
  std::shared_ptr<const Asset> asset;
  if (which == "synthetic") {
    asset = testing::make_synthetic_asset();
  } else {
    auto r = Asset::load_file(which);
    if (!r) {
      std::fprintf(stderr, "%s\n", r.status().message().c_str());
      return 1;
    }
    asset = r.value();
  }
  WaveSettings s;
  s.lines = argc > 3 ? uint32_t(std::atoi(argv[3])) : 256;
  auto created = WaveInstance::create(asset, s);
  if (!created) {
    std::fprintf(stderr, "%s\n", created.status().message().c_str());
    return 1;
  }
  WaveInstancePtr w = std::move(created).value();
  const std::string place = argc > 4 ? argv[4] : "straight";
  if (place != "straight" && place != "coast") {
    std::fprintf(stderr, "bench_build: placement must be straight or coast, not %s\n", argv[4]);
    return 2;
  }
  if (place == "coast") {
#ifdef BENCH_BUILD_HAS_PLACEMENT
    WavePlacement p;
    for (int i = 0; i <= 12; ++i) {
      const float a = 6.0f / 12.0f * float(i) / 12;
      p.coast.push_back({12.0f - 12.0f * std::cos(a), 12.0f * std::sin(a)});
    }
    if (Status st = w->set_placement(p); !st.ok()) {
      std::fprintf(stderr, "%s\n", st.message().c_str());
      return 1;
    }
#else
    std::fprintf(stderr, "bench_build: this runtime has no placement\n");
    return 2;
#endif
  }
  FrameGeometry g;
  View view;
  view.eye = {3.0f, 1.5f, -1.0f};
  for (int i = 0; i < 240; ++i) {
    w->advance(1.0 / 60);
    w->build(view, g);
  }
  BuildWorker worker = w->make_worker();
  std::vector<double> build, phase[4];
  double sprites = 0;
  uint64_t digest = 0xcbf29ce484222325ull;
  for (int i = 0; i < frames; ++i) {
    w->advance(1.0 / 60);
    double ms[4] = {};
    const double t_begin = thread_ms();
    double t = t_begin;
    Result<BuildPlan> plan = w->begin_build(view, g);
    if (!plan) {
      std::fprintf(stderr, "%s\n", plan.status().message().c_str());
      return 1;
    }
    for (uint32_t st = 0; st < plan->stage_count; ++st) {
      w->run_stage(st, 0, plan->items[st], worker, g);
      const double t1 = thread_ms();
      ms[int(plan->phase[st])] += t1 - t;  // begin_build counts towards the first stage
      t = t1;
    }
    if (Status st = w->end_build(g); !st.ok()) {
      std::fprintf(stderr, "%s\n", st.message().c_str());
      return 1;
    }
    build.push_back(thread_ms() - t_begin);
    for (int p = 0; p < 4; ++p) phase[p].push_back(ms[p]);
    sprites += double(g.sprites.size());
    digest = fnv1a(digest, g.vertices.data(), g.vertices.size() * sizeof(g.vertices[0]));
    digest = fnv1a(digest, g.indices.data(), g.indices.size() * sizeof(g.indices[0]));
    digest = fnv1a(digest, g.sprites.data(), g.sprites.size() * sizeof(g.sprites[0]));
  }
  std::printf(
      "build %.4f tiling %.4f smoothing %.4f normals %.4f spray %.4f sprites %.0f digest %016llx\n",
      median(build), median(phase[0]), median(phase[1]), median(phase[2]), median(phase[3]),
      sprites / std::max(1, frames), static_cast<unsigned long long>(digest));
  return 0;
}
