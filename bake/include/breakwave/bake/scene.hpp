// A flume scene: geometry (tank, water boxes, solid boxes, slopes as polylines, an optional
// piston wavemaker), physics, time and solver settings, read from TOML. Overrides
// "key=value" (dotted keys, e.g. "solver.tolerance=1e-8") apply before validation, so a
// preset file plus `--set` gives every variant. Every scene key is checked: an unknown key
// or an out-of-range value is an error naming the key and its line.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "breakwave/bake/mps/particles.hpp"
#include "breakwave/bake/mps/solver.hpp"
#include "breakwave/bake/mps/solver_settings.hpp"
#include "breakwave/bake/mps/wall_motion.hpp"
#include "breakwave/status.hpp"

namespace breakwave::bake {

struct Box {
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
};

// Lattice cells [begin, end) along one axis. Cell i spans [i l0, (i + 1) l0], its particle
// at the centre (i + 1/2) l0. A box [min, max) holds the cells whose centres lie in it (to
// 1e-9 of a cell), so each edge snaps to the nearest multiple of l0, a tie (an edge on a
// centre) downward: a box whose edges are multiples of l0 fills exactly its own area, and
// boxes that share an edge share no cell.
struct CellSpan {
  long begin = 0, end = 0;
  long count() const { return end > begin ? end - begin : 0; }
  bool holds(long i) const { return i >= begin && i < end; }
};
CellSpan cells_across(double min, double max, double l0);

// Solid below a polyline (x strictly increasing), over the polyline's x range: a beach
// slope, a step, a reef.
struct Slope {
  std::vector<double> x, y;
  bool below(double px, double py) const;
};

// The tank interior is [0, width] x [0, height]; walls and floor lie outside it.
struct Tank {
  double width = 1.0, height = 1.0;
  int wall_layers = 2, dummy_layers = 3;  // 3 dummy layers complete a 3.1 l0 Laplacian stencil
};

// A piston paddle replacing the tank's left wall, its face at x at rest.
struct Wavemaker {
  double x = 0.0;
  mps::PistonMotion motion;
};

struct Scene {
  std::string name;
  std::string source;  // file the scene came from
  mps::SolverSettings solver;
  double end_time = 1.0;          // [s]
  double output_interval = 0.05;  // [s] between snapshots
  double spin_up = 0.0;           // [s] simulated before the first snapshot
  Tank tank;
  std::vector<Box> fluid;      // water boxes (minus solids)
  std::vector<Box> obstacles;  // solid boxes inside the tank
  std::vector<Slope> slopes;
  std::optional<Wavemaker> wavemaker;
  // What the tools print before a run ("FILE:LINE: note: ..."): e.g. a box edge that
  // snapped to the lattice.
  std::vector<std::string> notes;
};

// A scene file is at most this large (1 MiB; the shipped ones are 1-4 KiB).
inline constexpr std::uint64_t kMaxSceneBytes = std::uint64_t(1) << 20;

// The text of a scene file: io_error naming the path for a file that is not a regular file
// (a FIFO, a device, a directory: refused before any read could block), invalid_argument
// for one over kMaxSceneBytes.
Result<std::string> read_scene_text(const std::string& path);
// Reads a scene file; `overrides` are "dotted.key=value" with a TOML value (a bare word
// is taken as a string).
Result<Scene> load_scene(const std::string& path, const std::vector<std::string>& overrides = {});
Result<Scene> parse_scene(std::string_view text, const std::string& source_name,
                          const std::vector<std::string>& overrides = {});

struct SceneParticles {
  mps::Particles particles;
  std::vector<mps::PistonMotion> motions;
};

// What a scene will cost before any particle is placed: an upper estimate of the particle
// count from the boxes, the tank's walls and the solids' surfaces at l0 (no lattice walk, so
// it is instant for any l0), and the memory of the run at kBytesPerParticle each.
struct SceneCost {
  std::uint64_t fluid = 0, boundary = 0;  // boundary: wall and dummy particles
  std::uint64_t bytes = 0;
  std::uint64_t particles() const { return fluid + boundary; }
};
// Peak memory of a run per particle: 2.2-2.9 KiB measured (maximum resident size of
// `simulate`, the wavemaker at l0 = 0.005 and 0.0025, 37k and 138k particles, 1-2 threads:
// particles, neighbour lists, Poisson matrix and preconditioner), rounded up.
inline constexpr std::uint64_t kBytesPerParticle = 3072;
inline constexpr std::uint64_t kDefaultMaxMemory = std::uint64_t(4) << 30;  // 4 GiB
SceneCost estimate_cost(const Scene& scene);
// invalid_argument naming the scene, the particle count and both sizes when the estimate is
// over max_bytes.
Status check_cost(const Scene& scene, std::uint64_t max_bytes);

// Places fluid, wall and dummy particles on the lattice of spacing l0.
Result<SceneParticles> build_particles(const Scene& scene);
// build_particles + Solver::create, with the domain box set around the tank.
Result<std::unique_ptr<mps::Solver>> make_solver(const Scene& scene);

}  // namespace breakwave::bake
