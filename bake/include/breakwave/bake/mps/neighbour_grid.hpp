// Cell-grid neighbour search: a uniform grid of cells of size `radius`, and a flat
// (CSR) neighbour list built once per step phase.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace breakwave::bake::mps {

struct NeighbourList {
  std::vector<std::int32_t> offset;  // size N+1: neighbours of i are index[offset[i]..offset[i+1])
  std::vector<std::int32_t> index;   // neighbour j (never i itself), all with r < radius
  std::vector<double> dx, dy;        // per entry: x_j - x_i, y_j - y_i at the build positions
  std::vector<std::int32_t> order;   // the particles in cell order; every list runs in this order
  // Every row empty, no pairs (the offsets keep their length): frees nothing, allocates nothing.
  void clear_pairs() {
    std::fill(offset.begin(), offset.end(), 0);
    index.clear();
    dx.clear();
    dy.clear();
  }
};

class NeighbourGrid {
 public:
  // Builds the list of all pairs closer than `radius`. Buffers are reused between calls.
  // Inside an OpenMP parallel region every thread of the team must call it (the threads
  // share the work and all return with the list complete); outside one it opens its own.
  void build(const std::vector<double>& x, const std::vector<double>& y, double radius,
             NeighbourList& out);
  // The same with rows only for the particles whose `listed` flag is set; the others keep
  // an empty row, but appear as neighbours j in the listed rows.
  void build(const std::vector<double>& x, const std::vector<double>& y, double radius,
             const std::vector<std::uint8_t>& listed, NeighbourList& out);

  // Whether a build has run out of memory (it stays set). Inside a parallel region the list
  // is then empty (no pairs) and the caller must stop after the region; outside one,
  // build() throws std::bad_alloc after closing its own region.
  bool out_of_memory() const { return ran_out_; }
  // Order of the particles by cell (row-major), for reordering memory by locality.
  void cell_order(const std::vector<double>& x, const std::vector<double>& y, double radius,
                  std::vector<std::int32_t>& order);

 private:
  void bin(const std::vector<double>& x, const std::vector<double>& y, double radius);
  // One list (or one thread's part of it): index, dx, dy per entry.
  struct Pairs {
    std::vector<std::int32_t> index;
    std::vector<double> dx, dy;
  };
  std::size_t collect(const std::vector<double>& x, const std::vector<double>& y, double r2,
                      std::size_t begin, std::size_t end, std::vector<std::int32_t>& index,
                      std::vector<double>& dx, std::vector<double>& dy, std::int32_t* offset,
                      const std::uint8_t* listed) const;
  void build_rows(const std::vector<double>& x, const std::vector<double>& y, double radius,
                  const std::uint8_t* listed, NeighbourList& out);

  double min_x_ = 0.0, min_y_ = 0.0, cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::int32_t> cell_of_;        // cell of each particle
  std::vector<std::int32_t> cell_start_;     // size cells+1
  std::vector<std::int32_t> sorted_;         // particles grouped by cell
  std::vector<double> sorted_x_, sorted_y_;  // their positions, contiguous per grid row
  std::vector<std::int32_t> cursor_;         // fill position per cell during binning
  std::vector<Pairs> chunks_;                // per-thread lists (OpenMP build)
  std::vector<std::size_t> chunk_base_;      // where each thread's list starts
  // Out of memory in the build's phases: binning, the threads' lists, joining them. One
  // flag a phase, each read only after the barrier that ends its phase.
  bool failed_bin_ = false, failed_join_ = false;
  std::atomic<bool> failed_collect_{false};
  bool ran_out_ = false;  // written by one thread, in a single construct
};

}  // namespace breakwave::bake::mps
