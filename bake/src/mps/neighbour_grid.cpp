// Uniform cell grid (counting sort) and a CSR neighbour list in a fixed order (cells row
// by row, particles in cell order), so the list does not depend on any thread count.
#include "breakwave/bake/mps/neighbour_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace breakwave::bake::mps {
namespace {
constexpr long kMaxCells = 1L << 24;  // guards memory when a particle has run far away
}

void NeighbourGrid::bin(const std::vector<double>& x, const std::vector<double>& y, double radius) {
  const std::size_t n = x.size();
  double max_x = -1e300, max_y = -1e300;
  min_x_ = 1e300;
  min_y_ = 1e300;
  for (std::size_t i = 0; i < n; ++i) {
    min_x_ = std::min(min_x_, x[i]);
    min_y_ = std::min(min_y_, y[i]);
    max_x = std::max(max_x, x[i]);
    max_y = std::max(max_y, y[i]);
  }
  if (n == 0) min_x_ = min_y_ = max_x = max_y = 0.0;
  cell_ = radius;
  const double span_x = (max_x - min_x_) / cell_, span_y = (max_y - min_y_) / cell_;
  nx_ = std::isfinite(span_x) ? static_cast<int>(std::min<double>(span_x, 4096.0)) + 1 : 1;
  ny_ = std::isfinite(span_y) ? static_cast<int>(std::min<double>(span_y, double(kMaxCells / nx_))) + 1 : 1;
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  cell_of_.resize(n);
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    int cx = static_cast<int>((x[i] - min_x_) / cell_);
    int cy = static_cast<int>((y[i] - min_y_) / cell_);
    cx = std::clamp(cx, 0, nx_ - 1);  // also maps NaN-free far particles into the border
    cy = std::clamp(cy, 0, ny_ - 1);
    cell_of_[i] = cy * nx_ + cx;
    ++cell_start_[static_cast<std::size_t>(cell_of_[i]) + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  sorted_.resize(n);
  count_.assign(cells, 0);  // reused as the fill cursor per cell
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<std::size_t>(cell_of_[i]);
    sorted_[static_cast<std::size_t>(cell_start_[c] + count_[c]++)] = static_cast<std::int32_t>(i);
  }
}

void NeighbourGrid::build(const std::vector<double>& x, const std::vector<double>& y, double radius,
                          NeighbourList& out) {
  bin(x, y, radius);
  const auto n = static_cast<std::int64_t>(x.size());
  const double r2 = radius * radius;
  out.offset.resize(static_cast<std::size_t>(n) + 1);
  // Visits the neighbours of i in a fixed order (cells row by row, then cell order).
  auto visit = [&](std::int64_t i, auto&& fn) {
    const int c = cell_of_[static_cast<std::size_t>(i)];
    const int cx = c % nx_, cy = c / nx_;
    const double xi = x[static_cast<std::size_t>(i)], yi = y[static_cast<std::size_t>(i)];
    for (int jy = std::max(cy - 1, 0); jy <= std::min(cy + 1, ny_ - 1); ++jy) {
      for (int jx = std::max(cx - 1, 0); jx <= std::min(cx + 1, nx_ - 1); ++jx) {
        const auto cc = static_cast<std::size_t>(jy * nx_ + jx);
        for (std::int32_t k = cell_start_[cc]; k < cell_start_[cc + 1]; ++k) {
          const std::int32_t j = sorted_[static_cast<std::size_t>(k)];
          if (j == i) continue;
          const double dx = x[static_cast<std::size_t>(j)] - xi, dy = y[static_cast<std::size_t>(j)] - yi;
          if (dx * dx + dy * dy < r2) fn(j);
        }
      }
    }
  };
  // One serial pass: the index array keeps its capacity between steps, and a single
  // distance test per candidate pair beats two parallel passes on two cores.
  out.index.clear();
  out.offset[0] = 0;
  for (std::int64_t i = 0; i < n; ++i) {
    visit(i, [&](std::int32_t j) { out.index.push_back(j); });
    out.offset[static_cast<std::size_t>(i) + 1] = static_cast<std::int32_t>(out.index.size());
  }
}

void NeighbourGrid::cell_order(const std::vector<double>& x, const std::vector<double>& y, double radius,
                               std::vector<std::int32_t>& order) {
  bin(x, y, radius);
  order = sorted_;
}

}  // namespace breakwave::bake::mps
