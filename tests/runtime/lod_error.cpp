// lod_error: the surface error each level-of-detail knob introduces (RMS and max distance from
// the full-quality surface's vertices to the LOD surface) next to the build time it saves
// (median thread-CPU time of build() over many frames). Prints a Markdown table.
//
//   build-*/tests/runtime/lod_error [frames] [smoothing passes for every row, default 1]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "breakwave/wave_instance.hpp"
#include "synthetic_asset.hpp"

namespace breakwave {
namespace {

double thread_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

struct P3 {
  float x, y, z;
};
P3 sub(P3 a, P3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
float dot(P3 a, P3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Squared distance from p to triangle abc (Ericson, Real-Time Collision Detection 5.1.5).
float dist2_point_triangle(P3 p, P3 a, P3 b, P3 c) {
  const P3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const float d1 = dot(ab, ap), d2 = dot(ac, ap);
  const auto d2of = [&](P3 q) { const P3 d = sub(p, q); return dot(d, d); };
  if (d1 <= 0 && d2 <= 0) return d2of(a);
  const P3 bp = sub(p, b);
  const float d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return d2of(b);
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const float v = d1 / (d1 - d3);
    return d2of({a.x + v * ab.x, a.y + v * ab.y, a.z + v * ab.z});
  }
  const P3 cp = sub(p, c);
  const float d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return d2of(c);
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const float w = d2 / (d2 - d6);
    return d2of({a.x + w * ac.x, a.y + w * ac.y, a.z + w * ac.z});
  }
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const float w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    const P3 bc = sub(c, b);
    return d2of({b.x + w * bc.x, b.y + w * bc.y, b.z + w * bc.z});
  }
  const float denom = 1.0f / (va + vb + vc);
  const float v = vb * denom, w = vc * denom;
  return d2of({a.x + ab.x * v + ac.x * w, a.y + ab.y * v + ac.y * w, a.z + ab.z * v + ac.z * w});
}

struct Error {
  double rms = 0, max = 0;
  size_t samples = 0;
};

// Distances from every vertex of `full` to the triangles of `lod` whose z range holds it.
void accumulate_error(const FrameGeometry& full, const FrameGeometry& lod, Error& e, double& sum2) {
  struct Tri {
    P3 a, b, c;
    float z0, z1, x0, x1, y0, y1;
  };
  std::vector<Tri> tris;
  for (size_t t = 0; t < lod.indices.size(); t += 3) {
    const auto v = [&](size_t i) {
      const SurfaceVertex& s = lod.vertices[lod.indices[t + i]];
      return P3{s.px, s.py, s.pz};
    };
    Tri r{v(0), v(1), v(2), 0, 0, 0, 0, 0, 0};
    r.z0 = std::min({r.a.z, r.b.z, r.c.z}), r.z1 = std::max({r.a.z, r.b.z, r.c.z});
    r.x0 = std::min({r.a.x, r.b.x, r.c.x}), r.x1 = std::max({r.a.x, r.b.x, r.c.x});
    r.y0 = std::min({r.a.y, r.b.y, r.c.y}), r.y1 = std::max({r.a.y, r.b.y, r.c.y});
    tris.push_back(r);
  }
  // Triangles come strip by strip, in increasing z: index the runs of equal z range.
  struct Strip {
    float z0, z1;
    size_t first, last;
  };
  std::vector<Strip> strips;
  for (size_t t = 0; t < tris.size(); ++t) {
    if (strips.empty() || strips.back().z0 != tris[t].z0 || strips.back().z1 != tris[t].z1)
      strips.push_back({tris[t].z0, tris[t].z1, t, t});
    strips.back().last = t + 1;
  }
  for (const SurfaceVertex& s : full.vertices) {
    const P3 p{s.px, s.py, s.pz};
    float best = INFINITY;
    auto it = std::lower_bound(strips.begin(), strips.end(), p.z - 1e-6f,
                               [](const Strip& st, float z) { return st.z1 < z; });
    for (; it != strips.end() && it->z0 <= p.z + 1e-6f; ++it)
      for (size_t i = it->first; i < it->last; ++i) {
        const Tri& t = tris[i];
        const float dx = std::max({t.x0 - p.x, p.x - t.x1, 0.0f}), dy = std::max({t.y0 - p.y, p.y - t.y1, 0.0f});
        if (dx * dx + dy * dy >= best) continue;
        best = std::min(best, dist2_point_triangle(p, t.a, t.b, t.c));
      }
    if (!std::isfinite(best)) continue;  // outside the LOD surface's z range (culled)
    const double d = std::sqrt(double(best));
    sum2 += d * d;
    e.max = std::max(e.max, d);
    ++e.samples;
  }
}

struct Knob {
  std::string name;
  WaveSettings settings;
};

}  // namespace
}  // namespace breakwave

int main(int argc, char** argv) {
  using namespace breakwave;
  const int frames = argc > 1 ? std::max(10, std::atoi(argv[1])) : 60;
  auto asset = testing::make_synthetic_asset();
  WaveSettings base;  // 256 lines, defaults
  if (argc > 2) base.smoothing.passes = uint32_t(std::clamp(std::atoi(argv[2]), 0, 16));
  View view;
  view.eye = {3.0f, 1.5f, -1.0f};  // 1 m before line 0, looking along the crest
  std::vector<Knob> knobs;
  knobs.push_back({"full quality (256 lines, smoothing passes " + std::to_string(base.smoothing.passes) + ")", base});
  for (float tol : {0.0005f, 0.001f, 0.002f, 0.005f}) {
    Knob k{"decimation " + std::to_string(tol * 1000).substr(0, 3) + " mm", base};
    k.settings.lod.decimation_tolerance = tol;
    knobs.push_back(k);
  }
  for (float d : {4.0f, 2.0f, 1.0f}) {
    Knob k{"thinning from " + std::to_string(d).substr(0, 3) + " m", base};
    k.settings.lod.thinning_distance = d;
    knobs.push_back(k);
  }
  for (uint32_t p : {0u, 2u}) {
    Knob k{"smoothing passes " + std::to_string(p), base};
    k.settings.smoothing.passes = p;
    knobs.push_back(k);
  }
  {
    Knob k{"spray off", base};
    k.settings.spray.enabled = false;
    knobs.push_back(k);
  }
  // All knobs run side by side, frame by frame (interleaved, so machine load hits them alike);
  // knob 0 is the full-quality reference and has the same state as every other instance.
  std::vector<WaveInstancePtr> inst;
  for (const Knob& k : knobs) inst.push_back(WaveInstance::create(asset, k.settings).value());
  std::vector<FrameGeometry> geo(knobs.size());
  std::vector<std::vector<double>> times(knobs.size());
  std::vector<Error> err(knobs.size());
  std::vector<double> sum2(knobs.size(), 0.0);
  for (int f = 0; f < 240 + frames; ++f) {
    for (size_t k = 0; k < knobs.size(); ++k) {
      inst[k]->advance(1.0 / 60);
      const double t0 = thread_ms();
      inst[k]->build(view, geo[k]);
      const double t1 = thread_ms();
      if (f >= 240) times[k].push_back(t1 - t0);  // after a warm-up with lips and spray present
    }
    if (f >= 240 && f % 10 == 0)
      for (size_t k = 1; k < knobs.size(); ++k) accumulate_error(geo[0], geo[k], err[k], sum2[k]);
  }
  std::printf("| knob | build ms (median) | saving | vertices | RMS error [mm] | max error [mm] |\n");
  std::printf("|---|---|---|---|---|---|\n");
  double base_ms = 0;
  for (size_t k = 0; k < knobs.size(); ++k) {
    std::vector<double>& t = times[k];
    std::nth_element(t.begin(), t.begin() + long(t.size() / 2), t.end());
    const double ms = t[t.size() / 2];
    if (k == 0) base_ms = ms;
    const double rms = err[k].samples ? std::sqrt(sum2[k] / double(err[k].samples)) : 0;
    std::printf("| %s | %.3f | %+.0f%% | %u | %.3f | %.3f |\n", knobs[k].name.c_str(), ms,
                100.0 * (ms - base_ms) / base_ms, geo[k].stats.vertices, rms * 1e3, err[k].max * 1e3);
  }
  return 0;
}
