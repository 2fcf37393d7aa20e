// Splash-candidate selection: fluid outside the water body, below the n/n0 limit, clear of
// the body and the walls.
#include "breakwave/bake/pipeline/splash.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace breakwave::bake {
namespace {

// Drops the candidates (indices into `frame`) that lie closer than `reach` to a blocker: a
// wall or dummy particle, or a fluid particle of the body. The candidates are binned into
// cells, so each blocker looks at the 3 x 3 cells around it.
void keep_airborne(const ParticleFrame& frame, std::span<const uint8_t> in_body, float reach,
                   std::vector<size_t>& candidates) {
  if (candidates.empty() || reach == 0) return;
  float x0 = frame.x[candidates[0]], y0 = frame.y[candidates[0]], x1 = x0, y1 = y0;
  for (size_t c : candidates) {
    x0 = std::min(x0, frame.x[c]);
    y0 = std::min(y0, frame.y[c]);
    x1 = std::max(x1, frame.x[c]);
    y1 = std::max(y1, frame.y[c]);
  }
  // Cells no smaller than reach (so 3 x 3 of them hold every candidate within reach of a
  // blocker), and at most 1024 a side, however far apart the candidates are.
  const float size = std::max({reach, (x1 - x0) / 1024.0f, (y1 - y0) / 1024.0f});
  const int nx = static_cast<int>((x1 - x0) / size) + 1,
            ny = static_cast<int>((y1 - y0) / size) + 1;
  std::vector<int> head(static_cast<size_t>(nx) * static_cast<size_t>(ny), -1),
      next(candidates.size(), -1);
  std::vector<uint8_t> blocked(candidates.size(), 0);
  const auto cell = [&](float v, float lo, int n) {
    return std::clamp(static_cast<int>((v - lo) / size), 0, n - 1);
  };
  for (size_t m = 0; m < candidates.size(); ++m) {
    const size_t h = static_cast<size_t>(cell(frame.y[candidates[m]], y0, ny) * nx +
                                         cell(frame.x[candidates[m]], x0, nx));
    next[m] = head[h];
    head[h] = static_cast<int>(m);
  }
  for (size_t k = 0; k < frame.size(); ++k) {
    if (frame.type[k] == ParticleType::fluid && in_body[k] == 0) continue;
    const float x = frame.x[k], y = frame.y[k];
    // Written so that a blocker at NaN (walls are not checked for finite values) is skipped.
    if (!(x >= x0 - reach && x <= x1 + reach && y >= y0 - reach && y <= y1 + reach)) continue;
    const int cx = static_cast<int>(std::floor((x - x0) / size)),
              cy = static_cast<int>(std::floor((y - y0) / size));
    for (int jy = std::max(cy - 1, 0); jy <= std::min(cy + 1, ny - 1); ++jy)
      for (int jx = std::max(cx - 1, 0); jx <= std::min(cx + 1, nx - 1); ++jx)
        for (int m = head[static_cast<size_t>(jy * nx + jx)]; m >= 0;
             m = next[static_cast<size_t>(m)]) {
          const float dx = frame.x[candidates[static_cast<size_t>(m)]] - x,
                      dy = frame.y[candidates[static_cast<size_t>(m)]] - y;
          if (dx * dx + dy * dy < reach * reach) blocked[static_cast<size_t>(m)] = 1;
        }
  }
  size_t kept = 0;
  for (size_t m = 0; m < candidates.size(); ++m)
    if (blocked[m] == 0) candidates[kept++] = candidates[m];
  candidates.resize(kept);
}

}  // namespace

Status select_splash(const ParticleFrame& frame, const SplashSettings& settings,
                     std::span<const uint8_t> in_body, std::vector<SplashParticle>& out) {
  out.clear();
  const auto bad = [&](std::string what) {
    out.clear();
    return Status(StatusCode::invalid_argument, "splash: " + std::move(what));
  };
  if (!frame.consistent()) return bad("particle arrays have different lengths");
  if (in_body.size() != frame.size())
    return bad("the water-body mask does not match the particles");
  if (!(settings.max_density_ratio > 0 && settings.max_density_ratio <= 1))
    return bad("max_density_ratio must be in (0, 1]");
  if (!(settings.clearance >= 0 && std::isfinite(settings.clearance)))
    return bad("clearance must be 0 or more");
  if (settings.clearance > 0 && !(frame.l0 > 0 && std::isfinite(frame.l0)))
    return bad("the frame's l0 must be positive for the clearance");
  std::vector<size_t> candidates;
  for (size_t k = 0; k < frame.size(); ++k) {
    if (frame.type[k] != ParticleType::fluid) continue;
    const float n = frame.density_ratio[k];
    if (!std::isfinite(n) || !std::isfinite(frame.x[k]) || !std::isfinite(frame.y[k]) ||
        !std::isfinite(frame.vx[k]) || !std::isfinite(frame.vy[k]))
      return bad("particle " + std::to_string(frame.id[k]) + " has a non-finite value");
    if (!in_body[k] && n < settings.max_density_ratio) candidates.push_back(k);
  }
  keep_airborne(frame, in_body, settings.clearance * static_cast<float>(frame.l0), candidates);
  for (size_t k : candidates)
    out.push_back(
        {frame.id[k], frame.x[k], frame.y[k], frame.density_ratio[k], frame.vx[k], frame.vy[k]});
  const auto by_id = [](const SplashParticle& a, const SplashParticle& b) { return a.id < b.id; };
  if (!std::is_sorted(out.begin(), out.end(), by_id)) std::sort(out.begin(), out.end(), by_id);
  for (size_t k = 1; k < out.size(); ++k)
    if (out[k].id == out[k - 1].id)
      return bad("particle id " + std::to_string(out[k].id) + " appears twice");
  return {};
}

}  // namespace breakwave::bake
