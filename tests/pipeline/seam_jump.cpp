// measure_seam_jump (seam_jump.hpp).
#include "seam_jump.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "breakwave/bake/pipeline/arc_length.hpp"
#include "breakwave/wave_instance.hpp"

namespace breakwave::testing {

namespace {

// Sum of squares and max of the point-to-point distances of two equally long lists.
void pointwise(std::span<const Vec2f> a, std::span<const Vec2f> b, double& sum, double& worst,
               size_t& count) {
  for (size_t m = 0; m < a.size(); ++m) {
    const double d = std::hypot(double(a[m].x - b[m].x), double(a[m].y - b[m].y));
    sum += d * d;
    worst = std::max(worst, d);
  }
  count += a.size();
}

// The same for every point of `a` and the nearest point on the polyline `b`.
void to_polyline(std::span<const Vec2f> a, std::span<const Vec2f> b, double& sum, double& worst,
                 size_t& count) {
  for (const Vec2f& p : a) {
    double best = INFINITY;
    for (size_t k = 0; k + 1 < b.size() || k == 0; ++k) {
      const Vec2f q = b[k], r = k + 1 < b.size() ? b[k + 1] : b[k];
      const double ex = r.x - q.x, ey = r.y - q.y, e2 = ex * ex + ey * ey;
      const double t =
          e2 > 0 ? std::clamp(((p.x - q.x) * ex + (p.y - q.y) * ey) / e2, 0.0, 1.0) : 0.0;
      const double dx = p.x - (q.x + t * ex), dy = p.y - (q.y + t * ey);
      best = std::min(best, dx * dx + dy * dy);
    }
    sum += best;
    worst = std::max(worst, std::sqrt(best));
  }
  count += a.size();
}

}  // namespace

Result<SeamJump> measure_seam_jump(std::shared_ptr<const Asset> asset,
                                   const SeamJumpSettings& settings) {
  if (!asset) return Status(StatusCode::invalid_argument, "seam jump: no asset");
  const uint32_t F = uint32_t(asset->frame_count());
  WaveSettings ws = default_wave_settings();
  ws.lines = settings.lines;
  ws.spray.enabled = false;
  ws.foam.enabled = false;
  if (settings.in_phase) ws.noise.amplitude = 0;
  auto made = WaveInstance::create(std::move(asset), ws);
  if (!made) return made.status();
  WaveInstance& wave = *made.value();
  const float z_step = ws.line_spacing * ws.world_scale;
  const auto ticks = uint64_t(std::ceil(settings.loops * F / wave.base_rate()));

  View view;
  view.cull = false;
  FrameGeometry geometry;
  std::vector<std::vector<Vec2f>> now(ws.lines), before(ws.lines);
  std::vector<Vec2f> resampled_now, resampled_before;
  std::vector<uint32_t> frame_before(ws.lines);
  SeamJump out;
  for (uint64_t t = 0; t <= ticks; ++t) {
    if (t > 0)
      if (Status s = wave.advance(1.0 / ws.tick_hz); !s.ok()) return s;
    if (Status s = wave.build(view, geometry); !s.ok()) return s;
    for (auto& l : now) l.clear();
    for (const SurfaceVertex& v : geometry.vertices) {  // line k lies at z = k z_step
      const long k = std::lround(v.pz / z_step);
      if (k >= 0 && k < long(ws.lines)) now[size_t(k)].push_back({v.px, v.py});
    }
    for (uint32_t k = 0; k < ws.lines; ++k) {
      const uint32_t frame = wave.line_frame(k);
      const uint32_t moved = (frame + F - frame_before[k]) % F;
      if (t > 0 && moved > 0 && !now[k].empty() && !before[k].empty()) {
        double sum = 0, worst = 0;
        size_t count = 0;
        if (settings.match == SeamMatch::nearest) {
          to_polyline(now[k], before[k], sum, worst, count);
          to_polyline(before[k], now[k], sum, worst, count);
        } else {
          bake::resample_by_arc_length(now[k], settings.samples, resampled_now);
          bake::resample_by_arc_length(before[k], settings.samples, resampled_before);
          pointwise(resampled_now, resampled_before, sum, worst, count);
        }
        const double rms = std::sqrt(sum / double(count)) / moved, max = worst / moved;
        if (frame < frame_before[k]) {
          ++out.wraps;
          out.wrap_rms = std::max(out.wrap_rms, rms);
          out.wrap_max = std::max(out.wrap_max, max);
        } else {
          ++out.steps;
          out.step_rms += rms;
          out.step_max += max;
          out.worst_step_rms = std::max(out.worst_step_rms, rms);
          out.worst_step_max = std::max(out.worst_step_max, max);
        }
      }
      std::swap(now[k], before[k]);
      frame_before[k] = frame;
    }
  }
  if (out.wraps == 0 || out.steps == 0)
    return Status(StatusCode::internal,
                  "seam jump: no step wrapped in " + std::to_string(ticks) + " ticks");
  out.step_rms /= double(out.steps);
  out.step_max /= double(out.steps);
  return out;
}

Result<SeamJump> measure_seam_jump(AssetData data, const SeamJumpSettings& settings) {
  auto asset = Asset::from_data(std::move(data));
  if (!asset) return asset.status();
  return measure_seam_jump(std::move(asset).value(), settings);
}

}  // namespace breakwave::testing
