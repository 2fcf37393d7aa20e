// The static ground of a scene as one polyline (bake_job.hpp): bed, slopes, grounded boxes.
#include <algorithm>
#include <cmath>

#include "breakwave/bake/bake_job.hpp"

namespace breakwave::bake {
namespace {

// Height of the solid under the water at x: the bed (0), the slopes, and obstacle boxes
// that stand on the bed (a wharf block); floating boxes are not ground.
double ground_height(const Scene& scene, double x) {
  double h = 0.0;
  for (const Slope& s : scene.slopes) {
    if (x < s.x.front() || x > s.x.back()) continue;
    for (size_t i = 1; i < s.x.size(); ++i) {
      if (x <= s.x[i]) {
        const double t = (x - s.x[i - 1]) / (s.x[i] - s.x[i - 1]);
        h = std::max(h, s.y[i - 1] + t * (s.y[i] - s.y[i - 1]));
        break;
      }
    }
  }
  for (const Box& b : scene.obstacles)
    if (b.y_min <= 1e-9 && x >= b.x_min && x <= b.x_max) h = std::max(h, b.y_max);
  return h;
}

}  // namespace

std::vector<Vec2f> scene_ground_profile(const Scene& scene) {
  const double width = scene.tank.width;
  std::vector<double> xs = {0.0, width};
  for (const Slope& s : scene.slopes) xs.insert(xs.end(), s.x.begin(), s.x.end());
  for (const Box& b : scene.obstacles) {
    xs.push_back(b.x_min);
    xs.push_back(b.x_max);
  }
  std::erase_if(xs, [&](double x) { return x < 0.0 || x > width; });
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  // Between breakpoints the height is linear, so the profile is exact at the breakpoints,
  // taking the limits from the left and the right where a box or slope end jumps: each
  // limit extrapolates two samples inside the neighbouring piece back to the breakpoint.
  double gap = width;
  for (size_t i = 1; i < xs.size(); ++i) gap = std::min(gap, xs[i] - xs[i - 1]);
  const double eps = 0.25 * gap;
  auto limit = [&](double x, double side) {
    return 2.0 * ground_height(scene, x + side * eps) - ground_height(scene, x + side * 2.0 * eps);
  };
  std::vector<Vec2f> out;
  for (size_t i = 0; i < xs.size(); ++i) {
    const double x = xs[i];
    const double left = i == 0 ? limit(x, +1.0) : limit(x, -1.0);
    const double right = i + 1 == xs.size() ? left : limit(x, +1.0);
    out.push_back({float(x), float(left)});
    if (std::abs(right - left) > 1e-6) out.push_back({float(x), float(right)});
  }
  return out;
}

}  // namespace breakwave::bake
