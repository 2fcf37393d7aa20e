// Resampling a polyline at equal steps of normalised arc length.
#include "breakwave/bake/pipeline/arc_length.hpp"

#include <cmath>

namespace breakwave::bake {

void resample_by_arc_length(std::span<const Vec2f> in, size_t count, std::vector<Vec2f>& out) {
  out.clear();
  if (in.empty() || count == 0) return;
  double total = 0;
  for (size_t k = 1; k < in.size(); ++k)
    total += std::hypot(double(in[k].x - in[k - 1].x), double(in[k].y - in[k - 1].y));
  out.reserve(count);
  if (!(total > 0) || count < 2) {
    out.assign(count, in.front());
    return;
  }
  // Walk the segments once: segment k spans arc length [at, at + len).
  size_t k = 1;
  double at = 0, len = std::hypot(double(in[1].x - in[0].x), double(in[1].y - in[0].y));
  for (size_t m = 0; m < count; ++m) {
    const double s = total * double(m) / double(count - 1);
    while (k + 1 < in.size() && s > at + len) {
      at += len;
      ++k;
      len = std::hypot(double(in[k].x - in[k - 1].x), double(in[k].y - in[k - 1].y));
    }
    const double t = len > 0 ? std::min(1.0, std::max(0.0, (s - at) / len)) : 1.0;
    out.push_back({float(in[k - 1].x + t * (in[k].x - in[k - 1].x)),
                   float(in[k - 1].y + t * (in[k].y - in[k - 1].y))});
  }
  out.back() = in.back();
}

}  // namespace breakwave::bake
