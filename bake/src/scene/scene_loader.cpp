// TOML scene reader. Each table lists the keys it knows; anything else is an error with
// the key's line. Values are range-checked where they are read.
#include <fcntl.h>
#include <sys/stat.h>
#include <toml++/toml.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <functional>
#include <set>
#include <sstream>

#include "asset_file_io.hpp"  // the runtime's file_kind (runtime/src, not installed)
#include "breakwave/bake/output/printable.hpp"
#include "breakwave/bake/scene.hpp"

namespace breakwave::bake {
namespace {

constexpr std::string_view kOverrideSource = "--set";
constexpr std::size_t kMaxNameLength = 64;

// [scene] name becomes NAME_000000.csv, NAME.pvd in `simulate --out`: no '/', no '..', no
// control or shell-special characters, nothing hidden.
bool is_file_stem(const std::string& name) {
  if (name.empty() || name.size() > kMaxNameLength || name.front() == '.') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
           c == '_' || c == '-';
  });
}

struct SceneError {
  std::string message;
};

// Reads keys of one table, remembering which it saw so the rest can be reported.
class TableReader {
 public:
  TableReader(const toml::table* table, std::string prefix, const std::string& file)
      : table_(table), prefix_(std::move(prefix)), file_(file) {}

  std::string where(const toml::node* node) const {
    if (node == nullptr || node->source().begin.line == 0 ||
        (node->source().path && *node->source().path == kOverrideSource))
      return file_ + " (set on the command line)";
    return file_ + ":" + std::to_string(node->source().begin.line);
  }
  [[noreturn]] void fail(const std::string& key, const toml::node* node,
                         const std::string& what) const {
    throw SceneError{where(node) + ": " + prefix_ + key + " " + what};
  }
  const toml::node* get(const std::string& key) {
    seen_.insert(key);
    return table_ ? table_->get(key) : nullptr;
  }
  double number(const std::string& key, double fallback, double lo, double hi,
                bool lo_open = false) {
    const toml::node* node = get(key);
    if (node == nullptr) return fallback;
    if (!node->is_number()) fail(key, node, "must be a number");
    const double v = node->value<double>().value_or(0.0);
    if (!std::isfinite(v) || v < lo || v > hi || (lo_open && v == lo)) {
      std::ostringstream range;
      range << "= " << v << " is out of range " << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
      fail(key, node, range.str());
    }
    return v;
  }
  int integer(const std::string& key, int fallback, int lo, int hi) {
    const toml::node* node = get(key);
    if (node == nullptr) return fallback;
    if (!node->is_integer()) fail(key, node, "must be an integer");
    const auto v = node->value<std::int64_t>().value_or(0);
    if (v < lo || v > hi)
      fail(key, node,
           "= " + std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " +
               std::to_string(hi) + "]");
    return static_cast<int>(v);
  }
  std::string text(const std::string& key, const std::string& fallback,
                   const std::vector<std::string>& allowed = {}) {
    const toml::node* node = get(key);
    if (node == nullptr) return fallback;
    if (!node->is_string()) fail(key, node, "must be a string");
    std::string v = *node->value<std::string>();
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(key, node, "= \"" + v + "\" is not one of: " + list);
    }
    return v;
  }
  // [lo, hi] pair with lo < hi.
  std::pair<double, double> range(const std::string& key) {
    const toml::node* node = get(key);
    if (node == nullptr) fail(key, table_, "is required");
    const toml::array* a = node->as_array();
    if (a == nullptr || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number())
      fail(key, node, "must be [min, max]");
    const double lo = (*a)[0].value<double>().value_or(0.0),
                 hi = (*a)[1].value<double>().value_or(0.0);
    if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi))
      fail(key, node, "must be [min, max] with min < max");
    return {lo, hi};
  }
  const std::string& prefix() const { return prefix_; }
  void check_unknown() const {
    if (table_ == nullptr) return;
    for (auto&& [k, v] : *table_) {
      const std::string key(k.str());
      if (!seen_.count(key)) throw SceneError{where(&v) + ": unknown key " + prefix_ + key};
    }
  }

 private:
  const toml::table* table_;
  std::string prefix_;
  const std::string& file_;
  std::set<std::string> seen_;
};

const toml::table* subtable(TableReader& top, const std::string& key) {
  const toml::node* node = top.get(key);
  if (node == nullptr) return nullptr;
  if (!node->is_table()) top.fail(key, node, "must be a table");
  return node->as_table();
}

// Applies "a.b.c=value": parses value as TOML, else takes it as a string.
void apply_override(toml::table& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError{"--set " + assignment + ": expected key=value"};
  const std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  toml::table* table = &root;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    const std::string part =
        key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw SceneError{"--set " + assignment + ": empty key part"};
    if (dot == std::string::npos) {
      bool inserted = false;
      try {
        toml::table parsed = toml::parse("v = " + value, kOverrideSource);
        if (toml::node* v = parsed.get("v")) {
          table->insert_or_assign(part, std::move(*v));
          inserted = true;
        }
      } catch (const toml::parse_error&) {
        // not a TOML value: a bare word, taken as a string below
      }
      if (!inserted) table->insert_or_assign(part, value);
      return;
    }
    toml::node* next = table->get(part);
    if (next == nullptr) {
      table->insert(part, toml::table{});
      next = table->get(part);
    }
    if (!next->is_table())
      throw SceneError{"--set " + assignment + ": " + part + " is not a table"};
    table = next->as_table();
    start = dot + 1;
  }
}

// A fluid block should have this many particles across: MPS's kernels reach 2.1 l0 (number
// density) and 3.1 l0 (Laplacian), so in a thinner block no particle has fluid all round:
// it is all free surface, where the pressure is zero, and nothing resolves its pressure.
// A warning, not an error: such a block is valid solver input (a lone falling particle is a
// unit test), and a draft preset of a small scene may come close.
constexpr long kFewFluidCells = 4;

// The lattice cells of box `b` (cells_across), clipped to the tank interior: a warning in
// `s.notes` for a fluid block too thin to simulate, a note when an edge snapped to the lattice.
void check_box_cells(TableReader& r, const toml::table* t, const Box& b, bool fluid, Scene& s) {
  const double l0 = s.solver.l0;
  const auto axis = [&](const std::string& key, double lo, double hi, double tank) {
    lo = std::max(lo, 0.0);
    hi = std::min(hi, tank);
    if (hi <= lo) return;  // outside the tank: build_particles says so for fluid
    const CellSpan cells = cells_across(lo, hi, l0);
    const std::string at = r.where(t->get(key)) + ": ";
    std::ostringstream stated;
    stated << r.prefix() << key << " = [" << lo << ", " << hi << "] fills ";
    if (fluid && cells.count() < kFewFluidCells) {
      std::ostringstream why;
      why << at << "warning: " << stated.str() << cells.count()
          << " particle(s) across at physics.l0 = " << l0 << ", fewer than " << kFewFluidCells
          << ": the block is all free surface, no pressure holds it up";
      s.notes.push_back(why.str());
    }
    const double filled_lo = double(cells.begin) * l0, filled_hi = double(cells.end) * l0;
    if (std::abs(filled_lo - lo) > 1e-9 * l0 || std::abs(filled_hi - hi) > 1e-9 * l0) {
      std::ostringstream note;
      note << at << "note: " << stated.str() << "[" << filled_lo << ", " << filled_hi
           << "] at physics.l0 = " << l0 << " (box edges snap to multiples of l0)";
      s.notes.push_back(note.str());
    }
  };
  axis("x", b.x_min, b.x_max, s.tank.width);
  axis("y", b.y_min, b.y_max, s.tank.height);
}

Box read_box(const toml::table* t, const std::string& prefix, bool fluid, Scene& s) {
  TableReader r(t, prefix, s.source);
  Box b;
  std::tie(b.x_min, b.x_max) = r.range("x");
  std::tie(b.y_min, b.y_max) = r.range("y");
  r.check_unknown();
  check_box_cells(r, t, b, fluid, s);
  return b;
}

Slope read_slope(const toml::table* t, const std::string& prefix, const std::string& file) {
  TableReader r(t, prefix, file);
  const toml::node* node = r.get("points");
  if (node == nullptr) r.fail("points", t, "is required");
  const toml::array* a = node->as_array();
  if (a == nullptr || a->size() < 2)
    r.fail("points", node, "must be an array of at least two [x, y] points");
  Slope s;
  for (const toml::node& pt : *a) {
    const toml::array* xy = pt.as_array();
    if (xy == nullptr || xy->size() != 2 || !(*xy)[0].is_number() || !(*xy)[1].is_number())
      r.fail("points", &pt, "entries must be [x, y]");
    s.x.push_back((*xy)[0].value<double>().value_or(0.0));
    s.y.push_back((*xy)[1].value<double>().value_or(0.0));
    if (!std::isfinite(s.x.back()) || !std::isfinite(s.y.back()))
      r.fail("points", &pt, "entries must be finite [x, y]");
    if (s.x.size() > 1 && !(s.x.back() > s.x[s.x.size() - 2]))
      r.fail("points", &pt, "x must increase along the polyline");
  }
  r.check_unknown();
  return s;
}

template <typename Fn>
void for_each_table(TableReader& top, const std::string& key, Fn&& fn) {
  const toml::node* node = top.get(key);
  if (node == nullptr) return;
  const toml::array* a = node->as_array();
  if (a == nullptr) top.fail(key, node, "must be an array of tables ([[" + key + "]])");
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::table* t = (*a)[i].as_table();
    if (t == nullptr) top.fail(key, &(*a)[i], "entries must be tables");
    fn(t, key + "[" + std::to_string(i) + "].");
  }
}

Scene read_scene(const toml::table& root, const std::string& file) {
  Scene s;
  s.source = file;
  TableReader top(&root, "", file);

  TableReader scene(subtable(top, "scene"), "scene.", file);
  s.name = scene.text("name", "scene");
  if (!is_file_stem(s.name))
    scene.fail("name", scene.get("name"),
               "= \"" + printable(s.name) + "\" must be a file stem (it names the outputs): 1-" +
                   std::to_string(kMaxNameLength) +
                   " characters from A-Z a-z 0-9 . _ -, not starting with '.'");
  scene.text("description", "");
  scene.check_unknown();

  mps::SolverSettings& m = s.solver;
  TableReader phys(subtable(top, "physics"), "physics.", file);
  m.l0 = phys.number("l0", m.l0, 1e-4, 1.0);
  m.rho = phys.number("rho", m.rho, 1.0, 1e5);
  m.nu = phys.number("nu", m.nu, 0.0, 1.0);
  m.gx = phys.number("gx", m.gx, -100.0, 100.0);
  m.gy = phys.number("gy", m.gy, -100.0, 100.0);
  phys.check_unknown();

  TableReader time(subtable(top, "time"), "time.", file);
  s.end_time = time.number("end", s.end_time, 0.0, 1e5, true);
  s.output_interval = time.number("output_interval", s.output_interval, 0.0, 1e5, true);
  s.spin_up = time.number("spin_up", s.spin_up, 0.0, 1e5);
  m.dt = time.number("dt", m.dt, 0.0, 1.0);
  m.dt_max = time.number("dt_max", m.dt_max, 0.0, 1.0, true);
  m.courant = time.number("courant", m.courant, 0.0, 2.0, true);
  time.check_unknown();
  if (s.spin_up >= s.end_time) time.fail("spin_up", root.get("time"), "must be below time.end");
  // Snapshots closer than a step would all fall on every step (a tiny interval made
  // `simulate` count snapshots forever): the interval must be at least the step, dt, or
  // its upper bound dt_max when dt = 0 lets the Courant number choose.
  const double step = m.dt > 0.0 ? m.dt : m.dt_max;
  if (s.output_interval < step) {
    std::ostringstream why;
    why << "= " << s.output_interval << " is below the time step ("
        << (m.dt > 0.0 ? "time.dt" : "time.dt_max") << " = " << step << ")";
    const toml::node* given = time.get("output_interval");
    time.fail("output_interval", given != nullptr ? given : time.get(m.dt > 0.0 ? "dt" : "dt_max"),
              why.str());
  }

  TableReader sol(subtable(top, "solver"), "solver.", file);
  m.source = sol.text("source", "mixed", {"mixed", "standard"}) == "mixed"
                 ? mps::SourceTerm::mixed
                 : mps::SourceTerm::standard;
  m.relaxation =
      sol.number("relaxation", m.source == mps::SourceTerm::mixed ? 0.05 : 0.2, 0.0, 1.0);
  m.gradient = sol.text("gradient", "corrected", {"corrected", "pmin"}) == "pmin"
                   ? mps::GradientModel::pmin
                   : mps::GradientModel::corrected;
  m.divergence = sol.text("divergence", "plain", {"plain", "corrected"}) == "corrected"
                     ? mps::DivergenceModel::corrected
                     : mps::DivergenceModel::plain;
  m.tolerance = sol.number("tolerance", m.tolerance, 1e-15, 0.1);
  m.max_iterations = sol.integer("max_iterations", m.max_iterations, 1, 1000000);
  const std::string preconditioner =
      sol.text("preconditioner", "modified_incomplete_cholesky",
               {"incomplete_cholesky", "modified_incomplete_cholesky", "jacobi"});
  m.preconditioner = preconditioner == "jacobi" ? mps::Preconditioner::jacobi
                     : preconditioner == "modified_incomplete_cholesky"
                         ? mps::Preconditioner::modified_incomplete_cholesky
                         : mps::Preconditioner::incomplete_cholesky;
  m.re_density = sol.number("re_density", m.re_density, 1.5, 4.0);
  m.re_laplacian = sol.number("re_laplacian", m.re_laplacian, 1.5, 4.0);
  m.surface_beta = sol.number("surface_beta", m.surface_beta, 0.5, 0.999);
  m.surface_neighbours = sol.number("surface_neighbours", m.surface_neighbours, 0.0, 0.99);
  m.surface_sheet = sol.number("surface_sheet", m.surface_sheet, 0.0, 1.0);
  m.collision_distance = sol.number("collision_distance", m.collision_distance, 0.0, 0.99);
  m.restitution = sol.number("restitution", m.restitution, 0.0, 1.0);
  m.reorder_interval = sol.integer("reorder_interval", m.reorder_interval, 0, 1000000);
  m.max_escaped_fraction = sol.number("max_escaped_fraction", m.max_escaped_fraction, 0.0, 1.0);
  sol.check_unknown();

  const toml::table* tank_table = subtable(top, "tank");
  if (tank_table == nullptr) top.fail("tank", &root, "is required");
  TableReader tank(tank_table, "tank.", file);
  s.tank.width = tank.number("width", 0.0, 0.0, 1000.0, true);
  s.tank.height = tank.number("height", 0.0, 0.0, 1000.0, true);
  s.tank.wall_layers = tank.integer("wall_layers", s.tank.wall_layers, 1, 4);
  s.tank.dummy_layers = tank.integer("dummy_layers", s.tank.dummy_layers, 0, 4);
  tank.check_unknown();
  if (s.tank.width < 2 * m.l0)
    tank.fail("width", tank_table->get("width"), "must be at least 2 l0");
  if (s.tank.height < 2 * m.l0)
    tank.fail("height", tank_table->get("height"), "must be at least 2 l0");

  for_each_table(top, "fluid", [&](const toml::table* t, const std::string& p) {
    s.fluid.push_back(read_box(t, p, true, s));
  });
  for_each_table(top, "obstacle", [&](const toml::table* t, const std::string& p) {
    s.obstacles.push_back(read_box(t, p, false, s));
  });
  for_each_table(top, "slope", [&](const toml::table* t, const std::string& p) {
    s.slopes.push_back(read_slope(t, p, file));
  });
  if (s.fluid.empty()) top.fail("fluid", &root, "is required: at least one [[fluid]] box");

  if (const toml::table* wm = subtable(top, "wavemaker")) {
    TableReader w(wm, "wavemaker.", file);
    Wavemaker wave;
    wave.x = w.number("x", 0.0, 0.0, s.tank.width);
    wave.motion.stroke = w.number("stroke", 0.0, 0.0, s.tank.width);
    wave.motion.period = w.number("period", 1.0, 1e-3, 1e4, true);
    wave.motion.ramp_time = w.number("ramp", 0.0, 0.0, 1e4);
    wave.motion.start_time = w.number("start", 0.0, 0.0, 1e4);
    w.check_unknown();
    if (wave.x - 0.5 * wave.motion.stroke < 0.0)
      w.fail("x", wm->get("x"), "must leave room behind the paddle: x >= stroke / 2");
    s.wavemaker = wave;
  }
  top.check_unknown();
  return s;
}

}  // namespace

bool Slope::below(double px, double py) const {
  if (px < x.front() || px > x.back()) return false;
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (px <= x[i]) {
      const double t = (px - x[i - 1]) / (x[i] - x[i - 1]);
      return py < y[i - 1] + t * (y[i] - y[i - 1]);
    }
  }
  return false;
}

Result<Scene> parse_scene(std::string_view text, const std::string& source_name,
                          const std::vector<std::string>& overrides) {
  try {
    toml::table root = toml::parse(text, source_name);
    for (const std::string& o : overrides) apply_override(root, o);
    return read_scene(root, source_name);
  } catch (const toml::parse_error& e) {
    return Status(StatusCode::invalid_argument, source_name + ":" +
                                                    std::to_string(e.source().begin.line) + ": " +
                                                    std::string(e.description()));
  } catch (const SceneError& e) {
    return Status(StatusCode::invalid_argument, e.message);
  }
}

Result<std::string> read_scene_text(const std::string& path) {
  // O_NONBLOCK: opening a FIFO would otherwise wait for a writer before any check ran.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0)
    return Status(StatusCode::io_error,
                  path + ": cannot open the scene file: " + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0)
    return Status(StatusCode::io_error,
                  path + ": cannot stat the scene file: " + std::strerror(errno));
  if (!S_ISREG(st.st_mode))
    return Status(StatusCode::io_error, path + ": not a regular file (" +
                                            asset_format::file_kind(st.st_mode) +
                                            "); a scene is a TOML file");
  const auto too_large = [&](std::uint64_t bytes) {
    return Status(StatusCode::invalid_argument, path + ": " + std::to_string(bytes) +
                                                    " bytes, larger than a scene file may be (" +
                                                    std::to_string(kMaxSceneBytes) + ")");
  };
  if (std::uint64_t(st.st_size) > kMaxSceneBytes) return too_large(std::uint64_t(st.st_size));
  // Read to one byte past the limit, so a file that grows meanwhile is still caught.
  std::string text(kMaxSceneBytes + 1, '\0');
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::read(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return Status(StatusCode::io_error, path + ": read failed: " + std::strerror(errno));
    if (n == 0) break;
    done += std::size_t(n);
  }
  if (done > kMaxSceneBytes) return too_large(done);
  text.resize(done);
  return text;
}

Result<Scene> load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  Result<std::string> text = read_scene_text(path);
  if (!text.ok()) return text.status();
  return parse_scene(text.value(), path, overrides);
}

}  // namespace breakwave::bake
