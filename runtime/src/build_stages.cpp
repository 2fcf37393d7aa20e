// The stages of a build and their dispatch: spray (sec. 4) here; the tiling stage lives in
// tiling_stage.cpp, smoothing and normals in smoothing.cpp and normals.cpp.
#include <algorithm>
#include <cmath>

#include "wave_instance_impl.hpp"

namespace breakwave {

constexpr size_t kStripCacheSize = 512;  // direct-mapped

void BuildWorker::Impl::reserve(size_t n) {
  tiling.reserve(n);
  if (strip_cache.size() < kStripCacheSize) strip_cache.resize(kStripCacheSize);
  if (edges.size() < 2 * n) edges.resize(2 * n);
  if (line_scratch.size() < 5 * n) line_scratch.resize(5 * n);
}

BuildWorker::BuildWorker() : impl_(std::make_unique<Impl>()) {}
BuildWorker::~BuildWorker() = default;
BuildWorker::BuildWorker(BuildWorker&&) noexcept = default;
BuildWorker& BuildWorker::operator=(BuildWorker&&) noexcept = default;

// Spray is replayed from each line's history (spray.hpp), so it does not matter which lines
// were built before, how often, or on how many threads. One pass simulates each built line
// that emits (SprayBudget: all of them unless max_sprites is tight) into the scratch: line b
// may keep `slot` sprites, and a range of lines writes its lines back to back from its first
// line's place (b x slot), so the writes stay together in memory whatever the slot. The plan
// places the lines back to back, each keeping its spray_keep share when they threw more than
// max_sprites, and the emit stage copies them there.
void WaveInstance::Impl::stage_spray_update(uint32_t begin, uint32_t end) {
  const uint64_t tick = sampler.tick();
  const SprayBudget budget =
      SprayBudget::of(sprite_scratch.empty() ? 0 : settings.spray.max_sprites, built_count);
  const float across = float(1 / budget.share);  // lines each emitting line stands for
  size_t at = size_t(begin) * budget.slot;
  for (uint32_t b = begin; b < end; ++b) {
    sprite_from[b] = uint32_t(at);
    sprite_count[b] = 0;
    if (!budget.emits(built[b])) continue;
    sprite_count[b] = spray.emit_line(sampler, built[b], tick, line_z(b), scale, across,
                                      sprite_scratch.data() + at, budget.slot);
    at += sprite_count[b];
  }
}

void WaveInstance::Impl::stage_spray_plan(FrameGeometry& out) {
  uint64_t thrown = 0;
  for (uint32_t b = 0; b < built_count; ++b) thrown += sprite_count[b];
  uint32_t total = 0;
  uint64_t before = 0;
  for (uint32_t b = 0; b < built_count; ++b) {
    const uint32_t count = sprite_count[b];
    sprite_count[b] = spray_keep(before, count, thrown, settings.spray.max_sprites);
    sprite_thrown[b] = count;
    before += count;
    sprite_base[b] = total;
    total += sprite_count[b];
  }
  sprite_total = total;
  out.sprites.resize(total);  // within the capacity reserved at the first build
}

void WaveInstance::Impl::stage_spray_emit(uint32_t begin, uint32_t end, FrameGeometry& out) {
  for (uint32_t b = begin; b < end; ++b) {
    const SpraySprite* from = sprite_scratch.data() + sprite_from[b];
    SpraySprite* to = out.sprites.data() + sprite_base[b];
    const uint32_t keep = sprite_count[b], thrown = sprite_thrown[b];
    if (keep == thrown) {
      std::copy_n(from, keep, to);
      continue;
    }
    // Over the cap: an evenly spaced share of the line's sprites (all ages, all sources).
    for (uint32_t j = 0; j < keep; ++j) to[j] = from[(uint64_t(2 * j + 1) * thrown) / (2 * keep)];
  }
}

void WaveInstance::run_stage(uint32_t stage, uint32_t begin, uint32_t end, BuildWorker& worker,
                             FrameGeometry& out) {
  Impl& m = *impl_;
  if (!m.building || begin >= end) return;
  const StageLayout& L = m.stages;
  BuildWorker::Impl& w = *worker.impl_;
  w.reserve(m.max_vertices);  // a worker made by make_worker() is already large enough
  const auto clamp_to = [&](uint32_t items) { end = std::min(end, items); };
  if (stage == L.tiling()) {
    clamp_to(m.strip_count);
    m.stage_tiling(begin, end, w);
  } else if (stage >= L.smoothing(0) && stage < L.smoothing(L.passes)) {
    clamp_to(m.built_count);
    m.stage_smoothing(stage - L.smoothing(0), begin, end, w);
  } else if (stage == L.normals()) {
    clamp_to(m.built_count);
    m.stage_normals(begin, end, w);
  } else if (stage == L.spray_update()) {
    clamp_to(m.built_count);
    m.stage_spray_update(begin, end);
  } else if (stage == L.spray_plan()) {
    m.stage_spray_plan(out);
  } else if (stage == L.spray_emit()) {
    clamp_to(m.built_count);
    m.stage_spray_emit(begin, end, out);
  }
}

}  // namespace breakwave
