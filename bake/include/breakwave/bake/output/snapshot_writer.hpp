// Particle snapshots of a simulation: VTK XML UnstructuredGrid (.vtu) files with a .pvd
// time series for ParaView, and CSV files with the same fields. A series is written into
// a hidden staging folder and moved into place only by finish(), so a failed run leaves
// no output: not the staging folder, not the output folders the series created.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "breakwave/bake/mps/solver.hpp"
#include "breakwave/status.hpp"

namespace breakwave::bake {

// CSV columns: time,id,type,x,y,vx,vy,p,n_ratio (type 0 fluid, 1 wall, 2 dummy), one row
// per particle in id order.
Status write_snapshot_csv(const std::filesystem::path& path, const mps::Solver& solver);
Status write_snapshot_vtu(const std::filesystem::path& path, const mps::Solver& solver);

class SeriesWriter {
 public:
  // Files will be DIR/NAME_000000.vtu, DIR/NAME_000000.csv, ... and DIR/NAME.pvd.
  SeriesWriter(std::filesystem::path dir, std::string name, bool csv = true, bool vtu = true);
  ~SeriesWriter();  // if finish() did not succeed: removes the staging folder and the folders it
                    // made
  SeriesWriter(const SeriesWriter&) = delete;
  SeriesWriter& operator=(const SeriesWriter&) = delete;

  Status add(const mps::Solver& solver);
  Status finish();
  std::size_t count() const { return times_.size(); }

 private:
  std::filesystem::path dir_, staging_;
  std::filesystem::path created_;  // the outermost folder add() had to create, if any
  std::string name_;
  bool csv_, vtu_, finished_ = false;
  std::vector<double> times_;
  std::vector<std::string> files_;
};

}  // namespace breakwave::bake
