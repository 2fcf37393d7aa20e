// CSV and VTK writers for particle snapshots, and the staged series writer.
#include "breakwave/bake/output/snapshot_writer.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <system_error>

namespace breakwave::bake {
namespace fs = std::filesystem;
namespace {

std::vector<std::size_t> id_order(const mps::Particles& p) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  return order;
}

Status io_error(const fs::path& path, const char* what) {
  return {StatusCode::io_error, path.string() + ": " + what};
}

}  // namespace

Status write_snapshot_csv(const fs::path& path, const mps::Solver& solver) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return io_error(path, "cannot open for writing");
  const mps::Particles& p = solver.particles();
  std::fprintf(f, "time,id,type,x,y,vx,vy,p,n_ratio\n");
  for (std::size_t i : id_order(p))
    std::fprintf(f, "%.9g,%d,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.6g\n", solver.time(), p.id[i],
                 int(p.type[i]), p.x[i], p.y[i], p.vx[i], p.vy[i], p.p[i], solver.density_ratio(i));
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok) return io_error(path, "write failed");
  return Status::Ok();
}

Status write_snapshot_vtu(const fs::path& path, const mps::Solver& solver) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return io_error(path, "cannot open for writing");
  const mps::Particles& p = solver.particles();
  const std::vector<std::size_t> order = id_order(p);
  const std::size_t n = p.size();
  std::fprintf(f,
               "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
               "byte_order=\"LittleEndian\">\n");
  std::fprintf(f,
               "<UnstructuredGrid>\n<FieldData>\n<DataArray type=\"Float64\" Name=\"TimeValue\" "
               "NumberOfTuples=\"1\" format=\"ascii\">%.9g</DataArray>\n</FieldData>\n",
               solver.time());
  std::fprintf(f, "<Piece NumberOfPoints=\"%zu\" NumberOfCells=\"%zu\">\n", n, n);
  std::fprintf(
      f, "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (std::size_t i : order) std::fprintf(f, "%.9g %.9g 0\n", p.x[i], p.y[i]);
  std::fprintf(f,
               "</DataArray>\n</Points>\n<PointData Scalars=\"pressure\" Vectors=\"velocity\">\n");
  std::fprintf(f, "<DataArray type=\"Int32\" Name=\"id\" format=\"ascii\">\n");
  for (std::size_t i : order) std::fprintf(f, "%d\n", p.id[i]);
  std::fprintf(f, "</DataArray>\n<DataArray type=\"Int32\" Name=\"type\" format=\"ascii\">\n");
  for (std::size_t i : order) std::fprintf(f, "%d\n", int(p.type[i]));
  std::fprintf(f,
               "</DataArray>\n<DataArray type=\"Float64\" Name=\"velocity\" "
               "NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (std::size_t i : order) std::fprintf(f, "%.9g %.9g 0\n", p.vx[i], p.vy[i]);
  std::fprintf(f,
               "</DataArray>\n<DataArray type=\"Float64\" Name=\"pressure\" format=\"ascii\">\n");
  for (std::size_t i : order) std::fprintf(f, "%.9g\n", p.p[i]);
  std::fprintf(f, "</DataArray>\n<DataArray type=\"Float64\" Name=\"n_ratio\" format=\"ascii\">\n");
  for (std::size_t i : order) std::fprintf(f, "%.6g\n", solver.density_ratio(i));
  std::fprintf(f,
               "</DataArray>\n</PointData>\n<Cells>\n<DataArray type=\"Int64\" "
               "Name=\"connectivity\" format=\"ascii\">\n");
  for (std::size_t i = 0; i < n; ++i) std::fprintf(f, "%zu\n", i);
  std::fprintf(f, "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
  for (std::size_t i = 0; i < n; ++i) std::fprintf(f, "%zu\n", i + 1);
  std::fprintf(f, "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
  for (std::size_t i = 0; i < n; ++i) std::fprintf(f, "1\n");  // VTK_VERTEX
  std::fprintf(f, "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok) return io_error(path, "write failed");
  return Status::Ok();
}

SeriesWriter::SeriesWriter(fs::path dir, std::string name, bool csv, bool vtu)
    : dir_(std::move(dir)),
      staging_(dir_ / ("." + name + ".partial")),
      name_(std::move(name)),
      csv_(csv),
      vtu_(vtu) {}

SeriesWriter::~SeriesWriter() {
  if (finished_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  // The folders this series made, innermost first, while they are empty (fs::remove does
  // not remove a folder that holds anything).
  for (fs::path d = dir_; !created_.empty(); d = d.parent_path()) {
    if (!fs::remove(d, ec) || d == created_) break;
  }
}

Status SeriesWriter::add(const mps::Solver& solver) {
  std::error_code ec;
  if (times_.empty()) {
    // The name is a file stem (the scene loader checks it): nothing may land outside dir_.
    if (name_.empty() || name_ == "." || name_ == ".." || name_.find('/') != std::string::npos)
      return {StatusCode::invalid_argument, "series name \"" + name_ + "\" is not a file name"};
    for (fs::path d = dir_; !d.empty() && !fs::exists(d, ec); d = d.parent_path()) created_ = d;
    fs::create_directories(staging_, ec);
    if (ec) return io_error(staging_, "cannot create the output folder");
  }
  char stem[64];
  std::snprintf(stem, sizeof stem, "_%06zu", times_.size());
  const std::string base = name_ + stem;
  if (vtu_) {
    if (Status s = write_snapshot_vtu(staging_ / (base + ".vtu"), solver); !s.ok()) return s;
    files_.push_back(base + ".vtu");
  }
  if (csv_) {
    if (Status s = write_snapshot_csv(staging_ / (base + ".csv"), solver); !s.ok()) return s;
    files_.push_back(base + ".csv");
  }
  times_.push_back(solver.time());
  return Status::Ok();
}

Status SeriesWriter::finish() {
  if (vtu_ && !times_.empty()) {
    const fs::path pvd = staging_ / (name_ + ".pvd");
    std::FILE* f = std::fopen(pvd.c_str(), "wb");
    if (f == nullptr) return io_error(pvd, "cannot open for writing");
    std::fprintf(f,
                 "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
                 "byte_order=\"LittleEndian\">\n<Collection>\n");
    for (std::size_t k = 0; k < times_.size(); ++k)
      std::fprintf(f, "<DataSet timestep=\"%.9g\" group=\"\" part=\"0\" file=\"%s_%06zu.vtu\"/>\n",
                   times_[k], name_.c_str(), k);
    std::fprintf(f, "</Collection>\n</VTKFile>\n");
    if (std::fclose(f) != 0) return io_error(pvd, "write failed");
    files_.push_back(name_ + ".pvd");
  }
  std::error_code ec;
  // All or nothing: a target that a file cannot replace (a folder) fails before any move,
  // and a move that fails takes back the ones before it.
  for (const std::string& file : files_)
    if (fs::is_directory(dir_ / file, ec))
      return io_error(dir_ / file, "is a folder; cannot move the series into place");
  for (std::size_t k = 0; k < files_.size(); ++k) {
    fs::rename(staging_ / files_[k], dir_ / files_[k], ec);
    if (ec) {
      for (std::size_t back = 0; back < k; ++back) fs::remove(dir_ / files_[back], ec);
      return io_error(dir_ / files_[k], "cannot move into place");
    }
  }
  fs::remove_all(staging_, ec);
  finished_ = true;
  return Status::Ok();
}

}  // namespace breakwave::bake
