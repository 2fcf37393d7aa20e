// Places particles on the square lattice x = (i + 1/2) l0, y = (j + 1/2) l0, so that walls,
// floor and fluid share one lattice and the initial number density is the lattice n0.
// A lattice cell is "open" inside the tank and outside every solid; a solid cell becomes
// a wall particle when its centre is within wall_layers l0 of an open cell centre, a dummy
// particle within (wall_layers + dummy_layers) l0, and nothing further in. Fluid and
// obstacle boxes cover whole cells (cells_across, scene.hpp).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "breakwave/bake/scene.hpp"

namespace breakwave::bake {
namespace {

struct CellBox {
  CellSpan x, y;
  bool holds(long i, long j) const { return x.holds(i) && y.holds(j); }
};

CellBox cells_of(const Box& b, double l0) {
  return {cells_across(b.x_min, b.x_max, l0), cells_across(b.y_min, b.y_max, l0)};
}

struct Lattice {
  const Scene& scene;
  double l0;
  double left;  // left end of the open region (the tank wall, or behind the paddle's stroke)
  std::vector<CellBox> obstacles;

  double centre(long i) const { return (double(i) + 0.5) * l0; }
  bool in_solid_body(long i, long j) const {
    for (const CellBox& b : obstacles)
      if (b.holds(i, j)) return true;
    for (const Slope& s : scene.slopes)
      if (s.below(centre(i), centre(j))) return true;
    return false;
  }
  bool open(long i, long j) const {
    const double x = centre(i), y = centre(j);
    return x > left && x < scene.tank.width && y > 0.0 && !in_solid_body(i, j);
  }
  // Distance in l0 from cell (i, j) to the nearest open cell centre, searching `reach` cells.
  double depth(long i, long j, int reach) const {
    double best = 1e30;
    for (int dj = -reach; dj <= reach; ++dj)
      for (int di = -reach; di <= reach; ++di) {
        if (open(i + di, j + dj)) best = std::min(best, std::sqrt(double(di * di + dj * dj)));
      }
    return best;
  }
};

}  // namespace

CellSpan cells_across(double min, double max, double l0) {
  // Centre (i + 1/2) l0 in [min, max) <=> i in [min / l0 - 1/2, max / l0 - 1/2).
  constexpr double kTie = 1e-9;
  return {static_cast<long>(std::ceil(min / l0 - 0.5 - kTie)),
          static_cast<long>(std::ceil(max / l0 - 0.5 - kTie))};
}

SceneCost estimate_cost(const Scene& scene) {
  const double l0 = scene.solver.l0, width = scene.tank.width, height = scene.tank.height;
  const double layers = scene.tank.wall_layers + scene.tank.dummy_layers;
  SceneCost cost;
  double fluid = 0.0;
  // Each box's area in cells, clipped to the tank.
  const auto cells = [&](double lo, double hi, double tank) {
    return std::round(std::max(0.0, std::min(hi, tank) - std::max(lo, 0.0)) / l0);
  };
  for (const Box& b : scene.fluid)
    fluid += cells(b.x_min, b.x_max, width) * cells(b.y_min, b.y_max, height);
  // A band `layers` deep along every solid surface: the tank's floor and sides (a paddle is
  // a side), each obstacle's outline, each slope's polyline.
  double surface = width + 2.0 * height + 2.0 * layers * l0;
  for (const Box& b : scene.obstacles) surface += 2.0 * ((b.x_max - b.x_min) + (b.y_max - b.y_min));
  for (const Slope& sl : scene.slopes)
    for (std::size_t i = 1; i < sl.x.size(); ++i)
      surface += std::hypot(sl.x[i] - sl.x[i - 1], sl.y[i] - sl.y[i - 1]);
  const double boundary = (surface / l0 + 2.0 * layers) * layers;
  // Doubles, not integers, until here: l0 may make any count overflow a 64-bit integer.
  const double limit = 1e18;
  cost.fluid = static_cast<std::uint64_t>(std::min(fluid, limit));
  cost.boundary = static_cast<std::uint64_t>(std::min(boundary, limit));
  cost.bytes =
      static_cast<std::uint64_t>(std::min((fluid + boundary) * double(kBytesPerParticle), limit));
  return cost;
}

Status check_cost(const Scene& scene, std::uint64_t max_bytes) {
  const SceneCost cost = estimate_cost(scene);
  if (cost.bytes <= max_bytes) return Status::Ok();
  const auto mib = [](std::uint64_t bytes) {
    return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB";
  };
  std::ostringstream l0;
  l0 << scene.solver.l0;
  return Status(StatusCode::invalid_argument,
                scene.source + ": scene " + scene.name + " needs about " +
                    std::to_string(cost.particles()) + " particles (" + std::to_string(cost.fluid) +
                    " fluid, " + std::to_string(cost.boundary) +
                    " wall and dummy) at physics.l0 = " + l0.str() + ", about " + mib(cost.bytes) +
                    ", over the limit of " + mib(max_bytes) +
                    " (--max-memory); raise physics.l0 or the limit");
}

Result<SceneParticles> build_particles(const Scene& scene) {
  const double l0 = scene.solver.l0;
  const Tank& tank = scene.tank;
  const int layers = tank.wall_layers + tank.dummy_layers;
  const double eps = 1e-6;
  SceneParticles out;
  double left = 0.0;
  double paddle = 0.0;
  if (scene.wavemaker) {
    paddle = scene.wavemaker->x;
    // The floor must reach under the paddle at its backmost position.
    left = paddle - 0.5 * scene.wavemaker->motion.stroke - 2.0 * l0;
    out.motions.push_back(scene.wavemaker->motion);
  }
  Lattice lattice{scene, l0, left, {}};
  for (const Box& b : scene.obstacles) lattice.obstacles.push_back(cells_of(b, l0));
  std::vector<CellBox> fluid;
  for (const Box& b : scene.fluid) fluid.push_back(cells_of(b, l0));
  const long i_min = static_cast<long>(std::floor(left / l0)) - layers - 1;
  const long i_max = static_cast<long>(std::ceil(tank.width / l0)) + layers + 1;
  const long j_min = -layers - 1;
  const long j_max = static_cast<long>(std::ceil(tank.height / l0));
  const long cells = (i_max - i_min + 1) * (j_max - j_min + 1);
  if (cells > 50'000'000L)
    return Status(StatusCode::invalid_argument, scene.source + ": tank.width x tank.height needs " +
                                                    std::to_string(cells) +
                                                    " lattice cells at this l0 (limit 5e7)");
  out.particles.reserve(static_cast<std::size_t>(cells / 2));
  for (long j = j_min; j <= j_max; ++j) {
    const double y = lattice.centre(j);
    if (y > tank.height) continue;
    for (long i = i_min; i <= i_max; ++i) {
      const double x = lattice.centre(i);
      if (scene.wavemaker && x < paddle && y > 0.0) {
        // Paddle: layers counted from its face; behind it the tank is empty.
        const double k = (paddle - x) / l0;
        if (k < tank.wall_layers + eps)
          out.particles.push(mps::ParticleType::wall, x, y, 0);
        else if (k < layers + eps)
          out.particles.push(mps::ParticleType::dummy, x, y, 0);
        continue;
      }
      if (lattice.open(i, j)) {
        for (const CellBox& b : fluid)
          if (b.holds(i, j)) {
            out.particles.push(mps::ParticleType::fluid, x, y);
            break;
          }
        continue;
      }
      const double d = lattice.depth(i, j, layers);
      if (d < tank.wall_layers + eps)
        out.particles.push(mps::ParticleType::wall, x, y);
      else if (d < layers + eps)
        out.particles.push(mps::ParticleType::dummy, x, y);
    }
  }
  if (out.particles.count(mps::ParticleType::fluid) == 0)
    return Status(StatusCode::invalid_argument,
                  scene.source + ": the [[fluid]] boxes hold no fluid particle inside the tank");
  return out;
}

Result<std::unique_ptr<mps::Solver>> make_solver(const Scene& scene) {
  auto built = build_particles(scene);
  if (!built.ok()) return built.status();
  mps::SolverSettings settings = scene.solver;
  const double margin = (scene.tank.wall_layers + scene.tank.dummy_layers + 1) * settings.l0;
  const double left =
      scene.wavemaker ? scene.wavemaker->x - 0.5 * scene.wavemaker->motion.stroke : 0.0;
  settings.domain_min_x =
      std::min(0.0, left) - margin - (scene.wavemaker ? 2.0 * settings.l0 : 0.0);
  settings.domain_max_x = scene.tank.width + margin;
  settings.domain_min_y = -margin;
  settings.domain_max_y = 3.0 * scene.tank.height + 1.0;  // splashes may rise above the walls
  auto solver = mps::Solver::create(settings, std::move(built.value().particles),
                                    std::move(built.value().motions));
  if (!solver.ok())
    return Status(solver.status().code(), scene.source + ": " + solver.status().message());
  return solver;
}

}  // namespace breakwave::bake
