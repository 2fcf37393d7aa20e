// Placement (placement.hpp): the world frame of every line, from a position, a heading and
// an optional coast curve; the still-water level; the edge taper's weights.
#include <algorithm>
#include <cmath>
#include <string>

#include "wave_instance_impl.hpp"

namespace breakwave {

namespace {

Status bad(const std::string& m) { return {StatusCode::invalid_argument, "set_placement: " + m}; }

struct CurvePoint {
  double x = 0, z = 0;
};

// The centripetal Catmull-Rom spline through `p` (Barry-Goldman's pyramid), `per_span` samples
// per span. Consecutive points must differ.
void sample_spline(const std::vector<std::array<float, 2>>& p, uint32_t per_span,
                   std::vector<CurvePoint>& out) {
  const long n = long(p.size());
  // Beyond the ends: the parabola through the last three points (a straight line for two),
  // so an arc's end tangent is the arc's, not its first chord's.
  const auto extend = [&](size_t a, size_t b, size_t c, int points) -> CurvePoint {
    if (points < 3) return {2.0 * p[a][0] - p[b][0], 2.0 * p[a][1] - p[b][1]};
    return {3.0 * p[a][0] - 3.0 * p[b][0] + p[c][0], 3.0 * p[a][1] - 3.0 * p[b][1] + p[c][1]};
  };
  const auto at = [&](long i) -> CurvePoint {
    if (i < 0) return extend(0, 1, 2, int(n));
    if (i >= n) return extend(size_t(n - 1), size_t(n - 2), size_t(n - 3 + (n < 3)), int(n));
    return {p[size_t(i)][0], p[size_t(i)][1]};
  };
  const auto mix = [](CurvePoint a, CurvePoint b, double ta, double tb, double t) {
    const double u = (t - ta) / (tb - ta);
    return CurvePoint{a.x + (b.x - a.x) * u, a.z + (b.z - a.z) * u};
  };
  const auto knot = [](CurvePoint a, CurvePoint b) {
    return std::sqrt(std::hypot(b.x - a.x, b.z - a.z));
  };
  out.clear();
  for (long s = 0; s + 1 < n; ++s) {
    const CurvePoint p0 = at(s - 1), p1 = at(s), p2 = at(s + 1), p3 = at(s + 2);
    const double t0 = 0, t1 = t0 + knot(p0, p1), t2 = t1 + knot(p1, p2), t3 = t2 + knot(p2, p3);
    for (uint32_t j = 0; j < per_span; ++j) {
      const double t = t1 + (t2 - t1) * double(j) / per_span;
      const CurvePoint a1 = mix(p0, p1, t0, t1, t), a2 = mix(p1, p2, t1, t2, t),
                       a3 = mix(p2, p3, t2, t3, t);
      out.push_back(mix(mix(a1, a2, t0, t2, t), mix(a2, a3, t1, t3, t), t1, t2, t));
    }
  }
  out.push_back(at(n - 1));
}

}  // namespace

void WaveInstance::Impl::init_placement() {
  const uint32_t n = settings.lines;
  line_world.assign(n, LineFrame{});
  for (uint32_t k = 0; k < n; ++k) line_world[k].oz = float(k) * z_step;
  placement = {};
  placed = false;
  straight = true;
  world_y = 0, heading_cos = 1, heading_sin = 0;
}

Status WaveInstance::set_placement(const WavePlacement& p) {
  Impl& m = *impl_;
  if (m.building) return bad("called during a build");
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(p.position[size_t(i)]))
      return bad("position[" + std::to_string(i) + "] is not finite");
  if (!std::isfinite(p.heading)) return bad("heading is not finite");
  if (!std::isfinite(p.taper.crest_ends) || p.taper.crest_ends < 0)
    return bad("taper.crest_ends must be finite and >= 0");
  if (!std::isfinite(p.taper.offshore) || p.taper.offshore < 0)
    return bad("taper.offshore must be finite and >= 0");
  const uint32_t n = m.settings.lines;
  const double span = double(n - 1) * m.z_step;  // arc length the lines need
  const double c = std::cos(double(p.heading)), s = std::sin(double(p.heading));
  std::vector<LineFrame> lines(n);
  try {
    if (p.coast.empty()) {
      for (uint32_t k = 0; k < n; ++k) {
        const double z = double(float(k) * m.z_step);
        lines[k] = {float(p.position[0] + s * z), float(p.position[2] + c * z), float(c), float(-s),
                    0.0f};
      }
    } else {
      const auto& q = p.coast;
      if (q.size() < 2)
        return bad("coast needs at least two points (it has " + std::to_string(q.size()) + ")");
      for (size_t i = 0; i < q.size(); ++i) {
        if (!std::isfinite(q[i][0]) || !std::isfinite(q[i][1]))
          return bad("coast[" + std::to_string(i) + "] is not finite");
        if (i > 0 && std::hypot(q[i][0] - q[i - 1][0], q[i][1] - q[i - 1][1]) <= 1e-6 * m.z_step)
          return bad("coast[" + std::to_string(i) + "] repeats coast[" + std::to_string(i - 1) +
                     "]");
      }
      std::vector<CurvePoint> curve;
      sample_spline(q, 64, curve);
      // Arc length, unit tangent and signed curvature (turning towards N = (tz, -tx) > 0) per
      // sample.
      const size_t S = curve.size();
      std::vector<double> len(S, 0.0), tx(S), tz(S), kappa(S, 0.0);
      std::vector<double> cx(S - 1), cz(S - 1);
      for (size_t i = 0; i + 1 < S; ++i) {
        const double dx = curve[i + 1].x - curve[i].x, dz = curve[i + 1].z - curve[i].z,
                     d = std::hypot(dx, dz);
        len[i + 1] = len[i] + d;
        cx[i] = d > 0 ? dx / d : 0.0, cz[i] = d > 0 ? dz / d : 0.0;
      }
      for (size_t i = 0; i < S; ++i) {
        const size_t a = i > 0 ? i - 1 : 0, b = std::min(i, S - 2);
        const double ux = cx[a] + cx[b], uz = cz[a] + cz[b], u = std::hypot(ux, uz);
        tx[i] = u > 0 ? ux / u : cx[b], tz[i] = u > 0 ? uz / u : cz[b];
        if (i > 0 && i + 1 < S) {
          const double turn =
              std::atan2(cx[a] * cz[b] - cz[a] * cx[b], cx[a] * cx[b] + cz[a] * cz[b]);
          const double ds = 0.5 * (len[i + 1] - len[i - 1]);
          kappa[i] = ds > 0 ? -turn / ds : 0.0;
        }
      }
      if (len[S - 1] < span * (1 - 1e-6))
        return bad("coast is " + std::to_string(len[S - 1]) + " m long; the " + std::to_string(n) +
                   " lines need " + std::to_string(span) + " m");
      for (size_t i = 1; i + 1 < S && len[i - 1] <= span; ++i)
        if (std::abs(kappa[i]) * m.offshore_extent >= 1.0)
          return bad("coast's radius of curvature " + std::to_string(1.0 / std::abs(kappa[i])) +
                     " m at arc length " + std::to_string(len[i]) +
                     " m is smaller than the wave's offshore extent " +
                     std::to_string(m.offshore_extent) + " m (the surface would fold over itself)");
      size_t i = 0;
      for (uint32_t k = 0; k < n; ++k) {
        const double z = double(float(k) * m.z_step);
        while (i + 2 < S && len[i + 1] <= z) ++i;
        const double u = std::clamp((z - len[i]) / std::max(len[i + 1] - len[i], 1e-30), 0.0, 1.0);
        const double px = curve[i].x + (curve[i + 1].x - curve[i].x) * u;
        const double pz = curve[i].z + (curve[i + 1].z - curve[i].z) * u;
        double ux = tx[i] + (tx[i + 1] - tx[i]) * u, uz = tz[i] + (tz[i + 1] - tz[i]) * u;
        const double ul = std::hypot(ux, uz);
        ux /= ul, uz /= ul;
        const double wx = uz, wz = -ux;  // N: the tangent turned towards +x for a coast along +z
        lines[k] = {float(p.position[0] + c * px + s * pz), float(p.position[2] - s * px + c * pz),
                    float(c * wx + s * wz), float(-s * wx + c * wz),
                    float(kappa[i] + (kappa[i + 1] - kappa[i]) * u)};
      }
    }
    m.placement = p;
  } catch (const std::bad_alloc&) {
    return Status(StatusCode::out_of_memory, "set_placement: out of memory");
  }
  m.line_world.swap(lines);
  m.straight = p.coast.empty();
  m.placed = !(m.straight && p.position == std::array<float, 3>{} && p.heading == 0);
  m.world_y = p.position[1];
  m.heading_cos = float(c), m.heading_sin = float(s);
  if (!m.placed) m.init_placement();
  m.placement = p;
  m.coast_cell.clear();
  if (!m.straight) m.index_coast_cells();
  m.stages.passes =
      std::max(m.settings.smoothing.passes, m.tapered() ? 1u : 0u);  // the taper rides a pass
  return {};
}

const WavePlacement& WaveInstance::placement() const { return impl_->placement; }
float WaveInstance::still_water_level() const { return impl_->world_y + impl_->still_water; }

void WaveInstance::Impl::index_coast_cells() {
  constexpr uint32_t kCells = 64;  // along the longer side of the wave's world box
  const WorldBox box = world_box(loop_box);
  const float size = std::max({box.hi[0] - box.lo[0], box.hi[2] - box.lo[2], 1e-6f});
  cell_inv = float(kCells) / size;
  cell_x0 = box.lo[0], cell_z0 = box.lo[2];
  cells_x = uint32_t((box.hi[0] - box.lo[0]) * cell_inv) + 1;
  cells_z = uint32_t((box.hi[2] - box.lo[2]) * cell_inv) + 1;
  const uint32_t n = settings.lines;
  coast_cell.assign(size_t(cells_x) * cells_z, {UINT32_MAX, 0});
  // Each line from loop_box.x0 to x1 in steps of a third of a cell.
  const uint32_t steps = uint32_t((loop_box.x1 - loop_box.x0) * cell_inv * 3) + 2;
  for (uint32_t k = 0; k < n; ++k)
    for (uint32_t i = 0; i <= steps; ++i) {
      const float x = loop_box.x0 + (loop_box.x1 - loop_box.x0) * float(i) / float(steps);
      const float cx = (line_world[k].world_x(x) - cell_x0) * cell_inv,
                  cz = (line_world[k].world_z(x) - cell_z0) * cell_inv;
      const uint32_t ix = std::min(uint32_t(std::max(cx, 0.0f)), cells_x - 1),
                     iz = std::min(uint32_t(std::max(cz, 0.0f)), cells_z - 1);
      auto& c = coast_cell[size_t(iz) * cells_x + ix];
      c = {std::min(c[0], k), std::max(c[1], k)};
    }
  for (auto& c : coast_cell)
    c = c[0] == UINT32_MAX
            ? std::array<uint32_t, 2>{0, n - 1}
            : std::array<uint32_t, 2>{c[0] > 0 ? c[0] - 1 : 0, std::min(c[1] + 1, n - 1)};
}

float WaveInstance::Impl::taper_z(uint32_t k) const {
  const float d = placement.taper.crest_ends;
  if (!(d > 0)) return 1.0f;
  const float edge = std::min(float(k), float(settings.lines - 1 - k)) * z_step;
  const float u = std::min(edge / d, 1.0f);
  return u * u * (3.0f - 2.0f * u);  // smoothstep
}

}  // namespace breakwave
