// Uniform cell grid (counting sort) and a CSR neighbour list in a fixed order (cells row
// by row, particles in cell order), so the list does not depend on any thread count.
#include "breakwave/bake/mps/neighbour_grid.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <new>

#ifdef _OPENMP
#include <omp.h>
#endif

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
  ny_ = std::isfinite(span_y)
            ? static_cast<int>(std::min<double>(span_y, double(kMaxCells / nx_))) + 1
            : 1;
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
  sorted_x_.resize(n);
  sorted_y_.resize(n);
  cursor_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(cursor_[static_cast<std::size_t>(cell_of_[i])]++);
    sorted_[k] = static_cast<std::int32_t>(i);
    sorted_x_[k] = x[i];
    sorted_y_[k] = y[i];
  }
}

// Neighbours of particles [begin, end) into index/dx/dy from their start; offset[i + 1] gets
// the count up to particle i, relative to begin. The buffers keep their length from the last
// build as room to write into (only their growth is value-initialised); returns the pair
// count. dx, dy are stored so that the pair geometry later reads contiguous arrays instead
// of gathering positions; they are the same doubles as x[j] - x[i]. With `listed`, only the
// particles flagged there get a row; null lists all.
std::size_t NeighbourGrid::collect(const std::vector<double>& x, const std::vector<double>& y,
                                   double r2, std::size_t begin, std::size_t end,
                                   std::vector<std::int32_t>& index, std::vector<double>& dx,
                                   std::vector<double>& dy, std::int32_t* offset,
                                   const std::uint8_t* listed) const {
  std::size_t count = 0;
  for (std::size_t i = begin; i < end; ++i) {
    if (listed != nullptr && listed[i] == 0) {
      offset[i + 1] = static_cast<std::int32_t>(count);
      continue;
    }
    const int c = cell_of_[i];
    const int cx = c % nx_, cy = c / nx_;
    const int x_lo = std::max(cx - 1, 0), x_hi = std::min(cx + 1, nx_ - 1);
    const double xi = x[i], yi = y[i];
    const auto self = static_cast<std::int32_t>(i);
    for (int jy = std::max(cy - 1, 0); jy <= std::min(cy + 1, ny_ - 1); ++jy) {
      // The three cells of one grid row are consecutive in the sorted arrays, so a row of
      // candidates is one contiguous run, visited in the fixed cell-then-sorted order.
      const auto k0 =
          static_cast<std::size_t>(cell_start_[static_cast<std::size_t>(jy * nx_ + x_lo)]);
      const auto k1 =
          static_cast<std::size_t>(cell_start_[static_cast<std::size_t>(jy * nx_ + x_hi) + 1]);
      if (index.size() < count + (k1 - k0)) {
        // Growth is value-initialised, and the buffers were cut to the last pair count: grow
        // by a sixteenth, not by doubling, so a build zeroes a little tail, not a whole list.
        const std::size_t room = (count + (k1 - k0)) + (count + (k1 - k0)) / 16 + 64;
        index.resize(room);
        dx.resize(room);
        dy.resize(room);
      }
      std::int32_t* dst = index.data() + count;
      double* dst_x = dx.data() + count;
      double* dst_y = dy.data() + count;
      std::size_t kept = 0;
      for (std::size_t k = k0; k < k1; ++k) {
        const double ex = sorted_x_[k] - xi, ey = sorted_y_[k] - yi;
        const std::int32_t j = sorted_[k];
        dst[kept] = j;  // written always, kept only if close: no branch to mispredict
        dst_x[kept] = ex;
        dst_y[kept] = ey;
        kept += static_cast<std::size_t>((ex * ex + ey * ey < r2) & (j != self));
      }
      count += kept;
    }
    offset[i + 1] = static_cast<std::int32_t>(count);
  }
  return count;
}

void NeighbourGrid::build(const std::vector<double>& x, const std::vector<double>& y, double radius,
                          NeighbourList& out) {
  build_rows(x, y, radius, nullptr, out);
}

void NeighbourGrid::build(const std::vector<double>& x, const std::vector<double>& y, double radius,
                          const std::vector<std::uint8_t>& listed, NeighbourList& out) {
  assert(listed.size() == x.size());
  build_rows(x, y, radius, listed.data(), out);
}

// No exception may leave an OpenMP construct (the runtime would abort), so a bad_alloc is
// caught where it happens and every thread learns of it after the next barrier, from a flag
// that only that phase writes (and the next build's first phase resets). On failure the list is
// left empty (every row, no pairs; the offsets keep their length, which only the first build,
// outside a step, has to grow) and out_of_memory() says so from then on; opened outside a parallel
// region, build() then throws std::bad_alloc once the region has closed.
void NeighbourGrid::build_rows(const std::vector<double>& x, const std::vector<double>& y,
                               double radius, const std::uint8_t* listed, NeighbourList& out) {
  std::size_t t = 0, parts = 1;
#ifdef _OPENMP
  if (omp_get_level() == 0) {  // called outside a parallel region: open one
#pragma omp parallel
    build_rows(x, y, radius, listed, out);
    if (out_of_memory()) throw std::bad_alloc();
    return;
  }
  t = static_cast<std::size_t>(omp_get_thread_num());
  parts = static_cast<std::size_t>(omp_get_num_threads());
#endif
  const std::size_t n = x.size();
  const double r2 = radius * radius;
  const bool split = parts > 1 && n >= 1024;
  const auto empty_list = [&] {
    ran_out_ = true;
    out.clear_pairs();
  };
#pragma omp single
  {
    failed_collect_ = failed_join_ = false;
    try {
      bin(x, y, radius);
      out.order.assign(sorted_.begin(), sorted_.end());
      out.offset.resize(n + 1);
      out.offset[0] = 0;
      if (!split) {
        const std::size_t pairs =
            collect(x, y, r2, 0, n, out.index, out.dx, out.dy, out.offset.data(), listed);
        out.index.resize(pairs);
        out.dx.resize(pairs);
        out.dy.resize(pairs);
      } else {
        if (chunks_.size() < parts) chunks_.resize(parts);
        chunk_base_.resize(parts + 1);
      }
      failed_bin_ = false;
    } catch (const std::bad_alloc&) {
      failed_bin_ = true;
      empty_list();
    }
  }
  if (!split) return;
  // A thread that returns may start the next build, whose first phase resets the flags:
  // every thread reads its flag before a barrier that the returning ones pass too.
  if (failed_bin_) {
#pragma omp barrier
    return;
  }
  // Each thread lists a contiguous range of particles into its own buffer, the same range
  // as its share of the step's static loops (so the pairs it writes stay in its cache); the
  // buffers are then joined in range order, so the list is the serial one for any thread
  // count.
  const std::size_t begin = n * t / parts, end = n * (t + 1) / parts;
  Pairs& mine = chunks_[t];
  std::size_t count = 0;
  try {
    count = collect(x, y, r2, begin, end, mine.index, mine.dx, mine.dy, out.offset.data(), listed);
  } catch (const std::bad_alloc&) {
    failed_collect_ = true;  // std::atomic: several threads may fail
  }
  chunk_base_[t + 1] = count;
#pragma omp barrier
  if (failed_collect_) {
#pragma omp single
    empty_list();
    return;
  }
#pragma omp single
  {
    chunk_base_[0] = 0;
    for (std::size_t c = 0; c < parts; ++c) chunk_base_[c + 1] += chunk_base_[c];
    try {
      out.index.resize(chunk_base_[parts]);
      out.dx.resize(chunk_base_[parts]);
      out.dy.resize(chunk_base_[parts]);
    } catch (const std::bad_alloc&) {
      failed_join_ = true;
      empty_list();
    }
  }
  if (failed_join_) {
#pragma omp barrier
    return;
  }
  const std::size_t base = chunk_base_[t];
  for (std::size_t i = begin; i < end; ++i) out.offset[i + 1] += static_cast<std::int32_t>(base);
  const auto len = static_cast<std::ptrdiff_t>(count), at = static_cast<std::ptrdiff_t>(base);
  std::copy(mine.index.begin(), mine.index.begin() + len, out.index.begin() + at);
  std::copy(mine.dx.begin(), mine.dx.begin() + len, out.dx.begin() + at);
  std::copy(mine.dy.begin(), mine.dy.begin() + len, out.dy.begin() + at);
#pragma omp barrier
}

void NeighbourGrid::cell_order(const std::vector<double>& x, const std::vector<double>& y,
                               double radius, std::vector<std::int32_t>& order) {
  bin(x, y, radius);
  order = sorted_;
}

}  // namespace breakwave::bake::mps
