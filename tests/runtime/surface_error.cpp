// SurfaceErrorMeter (surface_error.hpp).
#include "surface_error.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace breakwave::testing {
namespace {

struct P3 {
  float x, y, z;
};
P3 sub(P3 a, P3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
float dot(P3 a, P3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Squared distance from p to triangle abc (Ericson, Real-Time Collision Detection 5.1.5).
float dist2_point_triangle(P3 p, P3 a, P3 b, P3 c) {
  const P3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const float d1 = dot(ab, ap), d2 = dot(ac, ap);
  const auto d2of = [&](P3 q) {
    const P3 d = sub(p, q);
    return dot(d, d);
  };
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

struct Summary {
  double rms = 0, p99 = 0, max = 0;
};
Summary summarise(std::vector<double> v) {
  Summary s;
  if (v.empty()) return s;
  double sum2 = 0;
  for (double d : v) sum2 += d * d;
  s.rms = std::sqrt(sum2 / double(v.size()));
  std::sort(v.begin(), v.end());
  s.p99 = v[std::min(v.size() - 1, size_t(0.99 * double(v.size())))];
  s.max = v.back();
  return s;
}

}  // namespace

double ErrorCamera::focal_px() const {
  return double(height_px) /
         (2.0 * std::tan(0.5 * double(fov_y_degrees) * std::numbers::pi / 180.0));
}

void SurfaceErrorMeter::add(const FrameGeometry& full, const FrameGeometry& lod) {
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
        const float dx = std::max({t.x0 - p.x, p.x - t.x1, 0.0f}),
                    dy = std::max({t.y0 - p.y, p.y - t.y1, 0.0f});
        if (dx * dx + dy * dy >= best) continue;
        best = std::min(best, dist2_point_triangle(p, t.a, t.b, t.c));
      }
    if (!std::isfinite(best)) continue;  // outside the LOD surface's z range (culled)
    const double d = std::sqrt(double(best));
    const double ex = p.x - camera_.eye[0], ey = p.y - camera_.eye[1], ez = p.z - camera_.eye[2];
    metres_.push_back(d);
    pixels_.push_back(d / std::max(std::sqrt(ex * ex + ey * ey + ez * ez), 1e-6) *
                      camera_.focal_px());
  }
}

SurfaceError SurfaceErrorMeter::result() const {
  SurfaceError e;
  e.samples = metres_.size();
  const Summary m = summarise(metres_), p = summarise(pixels_);
  e.rms_m = m.rms, e.p99_m = m.p99, e.max_m = m.max;
  e.rms_px = p.rms, e.p99_px = p.p99, e.max_px = p.max;
  return e;
}

}  // namespace breakwave::testing
