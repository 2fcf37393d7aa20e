// Snapshot files: CSV columns and values, VTK structure, and the staged series that
// leaves nothing behind unless finished.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "breakwave/bake/output/snapshot_writer.hpp"
#include "breakwave/bake/scene.hpp"

using namespace breakwave::bake;
namespace fs = std::filesystem;

namespace {

std::unique_ptr<mps::Solver> small_solver() {
  auto s = parse_scene("[physics]\nl0 = 0.02\n[time]\nend = 0.1\n[tank]\nwidth = 0.1\nheight = 0.1\n[[fluid]]\nx = [0.0, 0.06]\ny = [0.0, 0.04]\n",
                       "small.toml");
  EXPECT_TRUE(s.ok());
  auto solver = make_solver(s.value());
  EXPECT_TRUE(solver.ok()) << solver.status().message();
  return std::move(solver.value());
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("breakwave_mps_" + name + "_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(d);
  return d;
}

}  // namespace

TEST(MpsSnapshot, CsvHasHeaderAndOneRowPerParticle) {
  auto solver = small_solver();
  ASSERT_TRUE(solver->step().ok());
  const fs::path dir = fresh_dir("csv");
  fs::create_directories(dir);
  ASSERT_TRUE(write_snapshot_csv(dir / "a.csv", *solver).ok());
  std::istringstream text(read(dir / "a.csv"));
  std::string line;
  std::getline(text, line);
  EXPECT_EQ(line, "time,id,type,x,y,vx,vy,p,n_ratio");
  std::size_t rows = 0;
  int last_id = -1;
  while (std::getline(text, line)) {
    ++rows;
    std::istringstream row(line);
    std::string field;
    std::getline(row, field, ',');
    EXPECT_NEAR(std::stod(field), solver->time(), 1e-9);
    std::getline(row, field, ',');
    EXPECT_GT(std::stoi(field), last_id);  // sorted by id
    last_id = std::stoi(field);
  }
  EXPECT_EQ(rows, solver->particles().size());
  fs::remove_all(dir);
}

TEST(MpsSnapshot, SeriesAppearsOnlyWhenFinished) {
  auto solver = small_solver();
  const fs::path dir = fresh_dir("series");
  {
    SeriesWriter series(dir, "case");
    ASSERT_TRUE(series.add(*solver).ok());
    ASSERT_TRUE(solver->step().ok());
    ASSERT_TRUE(series.add(*solver).ok());
    EXPECT_FALSE(fs::exists(dir / "case_000000.vtu"));
    // Destroyed without finish(): a failed run leaves no output.
  }
  EXPECT_TRUE(!fs::exists(dir) || fs::is_empty(dir));
  {
    SeriesWriter series(dir, "case");
    ASSERT_TRUE(series.add(*solver).ok());
    ASSERT_TRUE(series.finish().ok());
  }
  EXPECT_TRUE(fs::exists(dir / "case_000000.vtu"));
  EXPECT_TRUE(fs::exists(dir / "case_000000.csv"));
  const std::string pvd = read(dir / "case.pvd");
  EXPECT_NE(pvd.find("file=\"case_000000.vtu\""), std::string::npos);
  const std::string vtu = read(dir / "case_000000.vtu");
  EXPECT_NE(vtu.find("NumberOfPoints=\"" + std::to_string(solver->particles().size()) + "\""), std::string::npos);
  EXPECT_NE(vtu.find("Name=\"pressure\""), std::string::npos);
  EXPECT_NE(vtu.find("Name=\"n_ratio\""), std::string::npos);
  EXPECT_NE(vtu.find("</VTKFile>"), std::string::npos);
  fs::remove_all(dir);
}

TEST(MpsSnapshot, UnwritableFolderIsIoError) {
  auto solver = small_solver();
  SeriesWriter series("/proc/breakwave_no_such_dir", "x");
  const breakwave::Status s = series.add(*solver);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.code(), breakwave::StatusCode::io_error);
}
