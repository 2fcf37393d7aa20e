// measure_seam_jump (seam_jump.hpp).
#include "seam_jump.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "breakwave/bake/pipeline/arc_length.hpp"
#include "breakwave/wave_instance.hpp"

namespace breakwave::testing {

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
  std::vector<std::vector<Vec2f>> line(ws.lines), before(ws.lines), now(ws.lines);
  std::vector<uint32_t> frame_before(ws.lines);
  SeamJump out;
  for (uint64_t t = 0; t <= ticks; ++t) {
    if (t > 0)
      if (Status s = wave.advance(1.0 / ws.tick_hz); !s.ok()) return s;
    if (Status s = wave.build(view, geometry); !s.ok()) return s;
    for (auto& l : line) l.clear();
    for (const SurfaceVertex& v : geometry.vertices) {
      const long k = std::lround(v.pz / z_step);
      if (k >= 0 && k < long(ws.lines)) line[size_t(k)].push_back({v.px, v.py});
    }
    for (uint32_t k = 0; k < ws.lines; ++k) {
      bake::resample_by_arc_length(line[k], settings.samples, now[k]);
      const uint32_t frame = wave.line_frame(k);
      const uint32_t moved = (frame + F - frame_before[k]) % F;
      if (t > 0 && moved > 0 && !now[k].empty() && now[k].size() == before[k].size()) {
        double sum = 0, worst = 0;
        for (size_t m = 0; m < now[k].size(); ++m) {
          const double d = std::hypot(double(now[k][m].x - before[k][m].x),
                                      double(now[k][m].y - before[k][m].y));
          sum += d * d;
          worst = std::max(worst, d);
        }
        const double rms = std::sqrt(sum / double(now[k].size())) / moved, max = worst / moved;
        if (frame < frame_before[k]) {
          ++out.wraps;
          out.wrap_rms = std::max(out.wrap_rms, rms);
          out.wrap_max = std::max(out.wrap_max, max);
        } else {
          ++out.steps;
          out.step_rms += rms;
          out.step_max += max;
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

}  // namespace breakwave::testing
