// The planner (trade_plan.hpp): reads the study's curves and picks, knob by knob, the
// cheapest setting whose error in pixels stays under the tolerance.
#include "breakwave/bake/trade_plan.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace breakwave::bake {
namespace {

struct CurvesError {
  std::string message;
};

// Reads one key of a table; a missing or mistyped key names the file, the line and the key.
class Keys {
 public:
  Keys(const toml::table& t, std::string file, std::string where)
      : t_(t), file_(std::move(file)), where_(std::move(where)) {}
  double number(const char* key) const {
    const toml::node* n = t_.get(key);
    if (n == nullptr || !n->is_number()) fail(key, "must be a number");
    return n->value<double>().value_or(0.0);
  }
  std::string text(const char* key) const {
    const toml::node* n = t_.get(key);
    if (n == nullptr || !n->is_string()) fail(key, "must be a string");
    return n->value<std::string>().value_or("");
  }
  bool has(const char* key) const { return t_.get(key) != nullptr; }
  bool flag(const char* key) const {
    const toml::node* n = t_.get(key);
    if (n == nullptr || !n->is_boolean()) fail(key, "must be true or false");
    return n->value<bool>().value_or(false);
  }

 private:
  [[noreturn]] void fail(const char* key, const char* what) const {
    std::ostringstream m;
    m << file_;
    if (t_.source().begin.line) m << ':' << t_.source().begin.line;
    m << ": " << where_ << key << ' ' << what;
    throw CurvesError{m.str()};
  }
  const toml::table& t_;
  std::string file_, where_;
};

const toml::array* array_of_tables(const toml::table& t, const char* key, const std::string& file,
                                   const std::string& where) {
  const toml::node* n = t.get(key);
  if (n == nullptr) return nullptr;
  if (!n->is_array_of_tables())
    throw CurvesError{file + ": " + where + key + " must be an array of tables ([[" + where + key +
                      "]])"};
  return n->as_array();
}

double metric_metres(const TradeCurves::Knob& k, ErrorMetric m) {
  const double mm = m == ErrorMetric::rms ? k.rms_mm : m == ErrorMetric::p99 ? k.p99_mm : k.max_mm;
  return mm * 1e-3;
}

const TradeCurves::Knob* find_knob(const TradeCurves& c, const std::string& group, double value) {
  for (const TradeCurves::Knob& k : c.knobs)
    if (k.group == group && std::abs(k.value - value) < 1e-9) return &k;
  return nullptr;
}

// Knobs of one group in increasing value (a coarser setting each step).
std::vector<const TradeCurves::Knob*> group_of(const TradeCurves& c, const std::string& group) {
  std::vector<const TradeCurves::Knob*> g;
  for (const TradeCurves::Knob& k : c.knobs)
    if (k.group == group) g.push_back(&k);
  std::sort(g.begin(), g.end(), [](auto* a, auto* b) { return a->value < b->value; });
  return g;
}

}  // namespace

Result<TradeCurves> load_trade_curves(const std::string& path) {
  TradeCurves c;
  try {
    const toml::table root = toml::parse_file(path);
    if (const toml::table* scenes = root["scene"].as_table()) {
      for (const auto& [name, node] : *scenes) {
        const toml::table* scene = node.as_table();
        if (scene == nullptr)
          throw CurvesError{path + ": scene." + std::string(name.str()) + " must be a table"};
        const std::string where = "scene." + std::string(name.str()) + ".bake.";
        const toml::array* bakes =
            array_of_tables(*scene, "bake", path, "scene." + std::string(name.str()) + ".");
        if (bakes == nullptr || bakes->empty())
          throw CurvesError{path + ": scene." + std::string(name.str()) + " has no [[bake]]"};
        for (const toml::node& b : *bakes) {
          const Keys k(*b.as_table(), path, where);
          TradeCurves::Bake bake;
          bake.preset = k.text("preset");
          bake.label = k.text("label");
          bake.l0 = k.number("l0");
          bake.seconds = k.number("seconds");
          bake.seconds_over_default = k.number("seconds_over_default");
          bake.load = k.text("load");
          bake.envelope_error_rms = k.number("envelope_error_rms");
          bake.envelope_error_max = k.number("envelope_error_max");
          bake.is_reference = k.flag("is_reference");
          bake.breaker_type = k.text("breaker_type");
          if (!(bake.l0 > 0)) throw CurvesError{path + ": " + where + "l0 must be > 0"};
          c.scenes[std::string(name.str())].push_back(bake);
        }
      }
    }
    const toml::table* runtime = root["runtime"].as_table();
    if (runtime == nullptr) throw CurvesError{path + ": no [runtime] table"};
    c.line_spacing = Keys(*runtime, path, "runtime.").number("line_spacing");
    if (const toml::array* knobs = array_of_tables(*runtime, "knob", path, "runtime.")) {
      for (const toml::node& n : *knobs) {
        const Keys k(*n.as_table(), path, "runtime.knob.");
        TradeCurves::Knob knob;
        knob.group = k.text("group");
        knob.value = k.number("value");
        knob.build_ms = k.number("build_ms");
        knob.has_error = k.has("p99_mm");
        if (knob.has_error) {
          knob.rms_mm = k.number("rms_mm");
          knob.p99_mm = k.number("p99_mm");
          knob.max_mm = k.number("max_mm");
        }
        c.knobs.push_back(knob);
      }
    }
    if (const toml::array* fps = array_of_tables(*runtime, "fps", path, "runtime.")) {
      for (const toml::node& n : *fps) {
        const Keys k(*n.as_table(), path, "runtime.fps.");
        c.fps.push_back({static_cast<uint32_t>(k.number("lines")), k.number("full_quality"),
                         k.number("default_lod")});
      }
    }
    if (find_knob(c, "full", 0) == nullptr)
      throw CurvesError{path + ": runtime.knob has no group = \"full\" (the reference)"};
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << path << ":" << e.source().begin.line << ": " << e.description();
    return Status(StatusCode::invalid_argument, m.str());
  } catch (const CurvesError& e) {
    return Status(StatusCode::invalid_argument, e.message);
  }
  return c;
}

double error_pixels(const PlanRequest& r, double metres) {
  const double focal =
      r.resolution_px / (2.0 * std::tan(0.5 * r.fov_degrees * std::numbers::pi / 180.0));
  return metres * r.scale / r.distance * focal;
}

Result<Plan> make_plan(const TradeCurves& c, const PlanRequest& r) {
  auto bad = [](const std::string& m) { return Status(StatusCode::invalid_argument, m); };
  if (!(r.scale > 0) || !std::isfinite(r.scale)) return bad("--scale must be > 0");
  if (!(r.distance > 0) || !std::isfinite(r.distance)) return bad("--distance must be > 0");
  if (!(r.resolution_px >= 1)) return bad("--resolution must be at least 1 pixel");
  if (!(r.fov_degrees > 0 && r.fov_degrees < 180)) return bad("--fov must be in (0, 180) degrees");
  if (!(r.tolerance_px > 0)) return bad("--tolerance must be > 0 pixels");
  const auto scene = c.scenes.find(r.scene);
  if (scene == c.scenes.end()) {
    std::string known;
    for (const auto& [name, _] : c.scenes) known += (known.empty() ? "" : ", ") + name;
    return bad("no measured curves for scene \"" + r.scene + "\" (measured: " + known +
               "); scripts/trade-report.sh measures a scene");
  }
  Plan p;
  // Three runtime knobs err at once (thinning, decimation, smoothing): each gets tol / sqrt(3),
  // so independent errors stay under the tolerance together.
  const double budget = r.tolerance_px / std::sqrt(3.0);
  auto ok = [&](double metres, double limit) { return error_pixels(r, metres) <= limit; };

  // Bake: the coarsest resolution whose surface envelope is within the tolerance of the finest.
  std::vector<TradeCurves::Bake> bakes = scene->second;
  std::sort(bakes.begin(), bakes.end(), [](const auto& a, const auto& b) { return a.l0 > b.l0; });
  const auto reference =
      std::find_if(bakes.begin(), bakes.end(), [](const auto& b) { return b.is_reference; });
  for (size_t i = 0; i < bakes.size(); ++i) {
    const TradeCurves::Bake& b = bakes[i];
    const double e = r.metric == ErrorMetric::rms ? b.envelope_error_rms : b.envelope_error_max;
    if (r.same_breaker && reference != bakes.end() && b.breaker_type != reference->breaker_type) {
      p.notes.push_back(b.label + " is not used: its breakers are " + b.breaker_type +
                        ", the finest bake's " + reference->breaker_type +
                        " (--any-breaker allows it)");
      continue;
    }
    if (b.is_reference || ok(e, r.tolerance_px) || i + 1 == bakes.size()) {
      p.bake = b;
      p.bake_error_px = b.is_reference ? 0.0 : error_pixels(r, e);
      break;
    }
  }
  if (p.bake.is_reference)
    p.notes.push_back("the bake is the study's finest (" + p.bake.label +
                      "): its own error is not measured against anything finer");

  // Lines: the crest at the measured spacing; distance thinning builds every s-th line from
  // s/2 thinning distances on (culling.cpp), so the distance must be at least
  // 2 e_s lambda f / (s budget) for every measured stride s (e_s: every s-th line everywhere).
  const double crest = r.crest_length > 0 ? r.crest_length : 256 * c.line_spacing * r.scale;
  p.lines = static_cast<uint32_t>(std::max(2.0, std::round(crest / (c.line_spacing * r.scale))));
  p.line_spacing = c.line_spacing;
  double thinning = 0;
  for (const TradeCurves::Knob* k : group_of(c, "stride")) {
    if (!k->has_error || k->value < 2) continue;
    const double pixel_metres =
        error_pixels(r, metric_metres(*k, r.metric)) * r.distance;  // pixels x metres
    thinning = std::max(thinning, 2.0 * pixel_metres / (k->value * budget));
    p.max_thinning = static_cast<uint32_t>(k->value);
  }
  if (p.max_thinning > 1) {
    p.thinning_distance = std::max(thinning, 1e-3);
    // The stride at the nearest distance (culling.cpp's rule): the fewest lines a view builds
    // there.
    if (r.distance >= thinning) {
      p.stride = 2;
      for (double q = r.distance / thinning; q >= 2.0 && p.stride < p.max_thinning; q *= 0.5)
        p.stride *= 2;
    }
    if (const TradeCurves::Knob* k = find_knob(c, "stride", p.stride))
      p.stride_error_px = error_pixels(r, metric_metres(*k, r.metric));
  }

  // Outline decimation: the largest tolerance whose error and every finer one's are within budget.
  for (const TradeCurves::Knob* k : group_of(c, "decimation")) {
    if (!k->has_error || !ok(metric_metres(*k, r.metric), budget)) break;
    p.decimation_tolerance = k->value * 1e-3;
    p.decimation_error_px = error_pixels(r, metric_metres(*k, r.metric));
  }
  if (const TradeCurves::Knob* k = find_knob(c, "smoothing", 0);
      k && k->has_error && ok(metric_metres(*k, r.metric), budget)) {
    p.smoothing_passes = 0;
    p.smoothing_error_px = error_pixels(r, metric_metres(*k, r.metric));
  }

  // Cost: the build time of the lines built at the nearest distance (full quality,
  // interpolated), scaled by the decimation's and the smoothing's measured savings; farther
  // lines thin more, which is not counted.
  const TradeCurves::Knob* full = find_knob(c, "full", 0);
  std::vector<std::pair<double, double>> cost{{256.0, full->build_ms}};
  for (const TradeCurves::Knob* k : group_of(c, "lines")) cost.emplace_back(k->value, k->build_ms);
  std::sort(cost.begin(), cost.end());
  auto interpolate = [](const std::vector<std::pair<double, double>>& xy, double x) {
    if (x <= xy.front().first) return xy.front().second * x / xy.front().first;
    for (size_t i = 1; i < xy.size(); ++i)
      if (x <= xy[i].first)
        return xy[i - 1].second + (xy[i].second - xy[i - 1].second) * (x - xy[i - 1].first) /
                                      (xy[i].first - xy[i - 1].first);
    return xy.back().second * x / xy.back().first;  // linear in lines beyond the last point
  };
  p.built_lines = std::max<uint32_t>(1, p.lines / p.stride);
  p.build_ms = interpolate(cost, double(p.built_lines));
  if (p.decimation_tolerance > 0)
    if (const TradeCurves::Knob* k = find_knob(c, "decimation", p.decimation_tolerance * 1e3))
      p.build_ms *= k->build_ms / full->build_ms;
  if (p.smoothing_passes == 0)
    if (const TradeCurves::Knob* k = find_knob(c, "smoothing", 0))
      p.build_ms *= k->build_ms / full->build_ms;
  if (!c.fps.empty()) {
    std::vector<std::pair<double, double>> fps;
    for (const TradeCurves::Fps& f : c.fps)
      fps.emplace_back(std::log2(double(f.lines)), f.full_quality);
    std::sort(fps.begin(), fps.end());
    const double x =
        std::clamp(std::log2(double(p.built_lines)), fps.front().first, fps.back().first);
    for (size_t i = 0; i < fps.size(); ++i)
      if (x <= fps[i].first) {
        p.fps_full_quality = i == 0 ? fps[0].second
                                    : fps[i - 1].second + (fps[i].second - fps[i - 1].second) *
                                                              (x - fps[i - 1].first) /
                                                              (fps[i].first - fps[i - 1].first);
        break;
      }
  }
  p.notes.push_back(
      "the runtime errors were measured on the default beach asset (lod_error --asset); another "
      "scene "
      "or preset is assumed to err alike");
  return p;
}

}  // namespace breakwave::bake
