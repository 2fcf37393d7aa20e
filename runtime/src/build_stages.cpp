// The stages of a build and their dispatch: strip tiling (sec. 3.2) with the links between
// adjacent lines' vertices, spray (sec. 4). Smoothing and normals live in smoothing.cpp and
// normals.cpp.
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

namespace {

// Each vertex's nearest partner along a tiling staircase (the first of equal distances): the
// edges (i, j) come in staircase order, so the edges of one vertex are one consecutive run.
// Selects instead of branches: which side steps next is as good as random.
struct NearestLinks {
  uint32_t* next;  // a's vertices: nearest on b
  uint32_t* prev;  // b's vertices: nearest on a
  float best_a = INFINITY, best_b = INFINITY;
  uint32_t arg_a = 0, arg_b = 0;

  static float d2(Vec2f p, Vec2f q) {
    return (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y);
  }
  void visit(uint32_t i, uint32_t j, float d) {
    const bool na = d < best_a, nb = d < best_b;
    best_a = na ? d : best_a, arg_a = na ? j : arg_a;
    best_b = nb ? d : best_b, arg_b = nb ? i : arg_b;
    next[i] = arg_a;  // rewritten until the run of i ends: the last write is the nearest
    prev[j] = arg_b;
  }
  // The staircase stepped to (i, j): a new run starts for the side that moved.
  void stepped(bool step_a, uint32_t i, uint32_t j) {
    best_a = step_a ? INFINITY : best_a, arg_a = step_a ? j : arg_a;
    best_b = step_a ? best_b : INFINITY, arg_b = step_a ? arg_b : i;
  }
};

// One step of the x merge from state (i, j): the triangle it closes (to a[i + 1] when a's next
// vertex comes first in x or b is spent, else to b[j + 1]), then the state moves on.
inline bool merge_step(std::span<const Vec2f> a, std::span<const Vec2f> b, uint32_t base_a,
                       uint32_t base_b, uint32_t& i, uint32_t& j, uint32_t* tri) {
  const bool more_a = i + 1 < a.size(), more_b = j + 1 < b.size();
  const float xa = a[more_a ? i + 1 : i].x, xb = b[more_b ? j + 1 : j].x;
  const bool step_a = !more_b || (more_a && xa <= xb);
  tri[0] = base_a + i;
  tri[1] = base_b + j;
  tri[2] = step_a ? base_a + i + 1 : base_b + j + 1;
  i += step_a;
  j += !step_a;
  return step_a;
}

// Two outlines that never run backwards in x: every vertex is clean, so the F = 1 partition
// cuts at every vertex and each segment is one edge of one outline; eq. (12) then has nothing
// to choose and the tiling is the merge of the two vertex sequences by x (ties: outline a
// first), exactly what tile_strip gives. Writes the triangles and the links in one pass.
void tile_merge(std::span<const Vec2f> a, std::span<const Vec2f> b, uint32_t base_a,
                uint32_t base_b, uint32_t* tri, NearestLinks& links) {
  const uint32_t na = uint32_t(a.size()), nb = uint32_t(b.size());
  uint32_t i = 0, j = 0;
  links.visit(0, 0, NearestLinks::d2(a[0], b[0]));
  for (uint32_t t = 0, steps = na - 1 + nb - 1; t < steps; ++t) {
    const bool step_a = merge_step(a, b, base_a, base_b, i, j, tri);
    tri += 3;
    links.stepped(step_a, i, j);
    links.visit(i, j, NearestLinks::d2(a[i], b[j]));
  }
}

// The start of a strip where both outlines are clean (see tile_merge): the same merge, stopped
// at the last state (i, j) whose next vertices i + 1 and j + 1 are still in both outlines'
// leading run of clean vertices. Every state up to there is a cut of tile_strip's partition
// with one-edge segments, so tile_strip on the rest (from (i, j)) gives the same tiling.
// Writes the triangles and the edges (edges[0] = (0, 0) .. edges[k] = (i, j)); returns k.
uint32_t tile_clean_start(std::span<const Vec2f> a, std::span<const Vec2f> b, uint32_t clean_a,
                          uint32_t clean_b, uint32_t base_a, uint32_t base_b, uint32_t*& tri,
                          CrossEdge* edges) {
  uint32_t i = 0, j = 0, k = 0;
  edges[0] = {0, 0};
  while (true) {
    const bool step_a = a[i + 1].x <= b[j + 1].x;
    const uint32_t ni = i + step_a, nj = j + !step_a;
    if (!(ni + 1 < clean_a && nj + 1 < clean_b)) break;
    tri[0] = base_a + i;
    tri[1] = base_b + j;
    tri[2] = step_a ? base_a + ni : base_b + nj;
    tri += 3;
    i = ni, j = nj;
    edges[++k] = {i, j};
  }
  return k;
}

// The end of a strip where both outlines are clean again (vertices from clean_a / clean_b on,
// so x never decreases there): the F = 1 sweep meets the clean vertices of both outlines in x
// order (ties: a first), and every state (i, j) it passes inside both runs is a cut. The first
// such state follows the later of a[clean_a] and b[clean_b]; the other side is then at its
// last vertex met before it (a binary search). Both outlines must end clean.
CrossEdge clean_end_cut(std::span<const Vec2f> a, std::span<const Vec2f> b, uint32_t clean_a,
                        uint32_t clean_b) {
  const float xa = a[clean_a].x, xb = b[clean_b].x;
  if (xb >= xa) {  // b[clean_b] is later: a is at its last vertex with x <= xb
    const auto it = std::upper_bound(a.begin() + clean_a, a.end(), xb,
                                     [](float x, Vec2f p) { return x < p.x; });
    return {uint32_t(it - a.begin()) - 1, clean_b};
  }
  // a[clean_a] is later: b is at its last vertex with x < xa
  const auto it =
      std::lower_bound(b.begin() + clean_b, b.end(), xa, [](Vec2f p, float x) { return p.x < x; });
  return {clean_a, uint32_t(it - b.begin()) - 1};
}

// The merge of tile_merge from the cut (i, j) to the end: the triangles, and one edge per triangle.
void tile_merge_tail(std::span<const Vec2f> a, std::span<const Vec2f> b, CrossEdge from,
                     uint32_t base_a, uint32_t base_b, uint32_t* tri, CrossEdge* edges) {
  const uint32_t na = uint32_t(a.size()), nb = uint32_t(b.size());
  uint32_t i = from.a, j = from.b;
  for (uint32_t t = 0, steps = na - 1 - i + nb - 1 - j; t < steps; ++t) {
    merge_step(a, b, base_a, base_b, i, j, tri);
    tri += 3;
    *edges++ = {i, j};
  }
}

}  // namespace

// Links every vertex of strip s's two lines to its nearest tiling neighbour on the other line.
void WaveInstance::Impl::link_nearest(uint32_t s, const CrossEdge* e, uint32_t count) {
  const uint32_t b = strip_first[s];
  const std::span<const Vec2f> a = line_outline(b), c = line_outline(b + 1);
  NearestLinks links{next_of.data() + vbase[b], prev_of.data() + vbase[b + 1]};
  links.visit(e[0].a, e[0].b, NearestLinks::d2(a[e[0].a], c[e[0].b]));
  for (uint32_t t = 1; t < count; ++t) {
    links.stepped(e[t].a != e[t - 1].a, e[t].a, e[t].b);
    links.visit(e[t].a, e[t].b, NearestLinks::d2(a[e[t].a], c[e[t].b]));
  }
  next_link[b] = links.next;
  prev_link[b + 1] = links.prev;
}

namespace {

// Two outlines from the same stored frame: vertex i joins vertex i, two triangles per quad
// (the same orientation as tile_strip's).
void tile_same_frame(uint32_t n, uint32_t base_a, uint32_t base_b, uint32_t* tri) {
  for (uint32_t i = 0; i + 1 < n; ++i) {
    const uint32_t a = base_a + i, b = base_b + i;
    tri[0] = a, tri[1] = b, tri[2] = a + 1;
    tri[3] = a + 1, tri[4] = b, tri[5] = b + 1;
    tri += 6;
  }
}

}  // namespace

void WaveInstance::Impl::stage_tiling(uint32_t begin, uint32_t end, BuildWorker::Impl& w) {
  const TilingOptions options{settings.tiling_weights, true};
  for (uint32_t s = begin; s < end; ++s) {
    const uint32_t b = strip_first[s];
    const uint32_t fa = sampler.frame(built[b]), fb = sampler.frame(built[b + 1]);
    const std::span<const Vec2f> a = outline(fa), c = outline(fb);
    uint32_t* tri = out_indices + size_t(3) * tri_base[s];
    if (a.empty() || c.empty()) continue;  // no triangles, no neighbours across
    if (fa == fb) {                        // vertex i is vertex i's neighbour
      tile_same_frame(uint32_t(a.size()), vbase[b], vbase[b + 1], tri);
      next_link[b] = prev_link[b + 1] = identity.data();
      continue;
    }
    BuildWorker::Impl::CachedStrip& e =
        w.strip_cache[(fa * 2654435761u ^ fb * 40503u) % w.strip_cache.size()];
    if (e.build == build_number && e.frame_a == fa && e.frame_b == fb) {
      // The vertices of a strip's two lines are contiguous, so one offset moves the whole copy;
      // the links are relative to the lines, so they are shared, not copied.
      const uint32_t cb = strip_first[e.strip], delta = vbase[b] - vbase[cb];
      const uint32_t* from = out_indices + size_t(3) * tri_base[e.strip];
      for (uint32_t i = 0, n = 3 * (tri_base[s + 1] - tri_base[s]); i < n; ++i)
        tri[i] = from[i] + delta;
      next_link[b] = next_link[cb];
      prev_link[b + 1] = prev_link[cb + 1];
      continue;
    }
    if (frame_monotone[fa] && frame_monotone[fb]) {
      NearestLinks links{next_of.data() + vbase[b], prev_of.data() + vbase[b + 1]};
      tile_merge(a, c, vbase[b], vbase[b + 1], tri, links);
      next_link[b] = links.next;
      prev_link[b + 1] = links.prev;
    } else {
      // A clean start and a clean end by the merge, tile_strip between the last cut of the
      // start (when that is past both outlines' first vertex; before, the partition may not
      // cut there) and the first cut of the end.
      const uint32_t na = uint32_t(a.size()), nc = uint32_t(c.size());
      const uint32_t ca = frame_clean_start[fa], cc = frame_clean_start[fb];
      uint32_t k = 0;
      CrossEdge from{0, 0};
      uint32_t* t = tri;
      if (ca > 1 && cc > 1) {
        k = tile_clean_start(a, c, ca, cc, vbase[b], vbase[b + 1], t, w.edges.data());
        from = w.edges[k];
        if (from.a < 1 || from.b < 1) k = 0, from = {0, 0}, t = tri;
      }
      const uint32_t ea = frame_clean_end[fa], ec = frame_clean_end[fb];
      CrossEdge to{na - 1, nc - 1};
      if (ea < na && ec < nc) {
        to = clean_end_cut(a, c, ea, ec);
        if (to.a < from.a || to.b < from.b) to = {na - 1, nc - 1};
      }
      tile_strip(a.subspan(from.a, to.a - from.a + 1), c.subspan(from.b, to.b - from.b + 1),
                 vbase[b] + from.a, vbase[b + 1] + from.b, options, w.tiling, t,
                 w.edges.data() + k);
      const uint32_t middle = to.a - from.a + to.b - from.b;  // its triangles
      for (uint32_t e_i = k; e_i <= k + middle; ++e_i)
        w.edges[e_i].a += from.a, w.edges[e_i].b += from.b;
      tile_merge_tail(a, c, to, vbase[b], vbase[b + 1], t + 3 * middle,
                      w.edges.data() + k + middle + 1);
      link_nearest(s, w.edges.data(), strip_edge_count(a.size(), c.size()));
    }
    e = {build_number, fa, fb, s};
  }
}

// Spray is replayed from each line's history (spray.hpp), so it does not matter which lines
// were built before, how often, or on how many threads. One pass simulates each built line
// that emits (SprayBudget: all of them unless max_sprites is tight) into the scratch: line b
// may keep `slot` sprites, and a range of lines writes its lines back to back from its first
// line's place (b x slot), so the writes stay together in memory whatever the slot. The plan
// places the lines back to back within max_sprites, and the emit stage copies them there.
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
  uint32_t total = 0;
  for (uint32_t b = 0; b < built_count; ++b) {
    sprite_count[b] = std::min(sprite_count[b], settings.spray.max_sprites - total);
    sprite_base[b] = total;
    total += sprite_count[b];
  }
  sprite_total = total;
  out.sprites.resize(total);  // within the capacity reserved at the first build
}

void WaveInstance::Impl::stage_spray_emit(uint32_t begin, uint32_t end, FrameGeometry& out) {
  for (uint32_t b = begin; b < end; ++b)
    std::copy_n(sprite_scratch.data() + sprite_from[b], sprite_count[b],
                out.sprites.data() + sprite_base[b]);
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
