// lod_error: the surface error each quality knob introduces (distance from the full-quality
// surface's vertices to the knob's surface, in millimetres and in pixels for a stated camera)
// next to the build time it saves (median thread-CPU time of build() over many frames). Prints
// a Markdown table; --json writes the same rows for scripts/trade/analyse.py.
//
//   build-*/tests/runtime/lod_error [frames] [smoothing passes]       the synthetic asset
//   build-*/tests/runtime/lod_error --asset WAVE.bwave [--frames N] [--json FILE]
//       [--eye X,Y,Z] [--fov DEG] [--height PX]                          a baked asset
//
// Knobs against full quality (256 lines, one smoothing pass, no LOD): outline decimation,
// distance thinning, smoothing passes, the spray cap and, with an asset, the line stride
// (every s-th line everywhere, which is the surface of 256/s lines at s times the spacing)
// and the line count's cost (16 .. 1024 lines at full quality; no error column).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

#include "breakwave/wave_instance.hpp"
#include "surface_error.hpp"
#include "synthetic_asset.hpp"

namespace breakwave {
namespace {

double thread_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

struct Knob {
  std::string group, name;
  double value = 0;  // the knob's setting, for the curves (mm, m, passes, sprites, lines)
  WaveSettings settings;
  bool measure_error = true;
};

struct Options {
  std::string asset, json;
  int frames = 60;
  int passes = 1;
  testing::ErrorCamera camera;
  bool legacy = true;
};

bool parse(int argc, char** argv, Options& o) {
  o.camera.eye = {3.0f, 1.5f, -1.0f};  // the synthetic asset: 1 m before line 0
  if (argc > 1 && std::strncmp(argv[1], "--", 2) != 0) {
    o.frames = std::max(10, std::atoi(argv[1]));
    if (argc > 2) o.passes = std::clamp(std::atoi(argv[2]), 0, 16);
    return true;
  }
  o.legacy = false;
  o.camera.eye = {
      2.5f, 1.0f,
      -1.0f};  // the beach: over the break zone, 1 m before line 0, 0.7 m above still water
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    if (v == nullptr) return false;
    ++i;
    if (a == "--asset")
      o.asset = v;
    else if (a == "--json")
      o.json = v;
    else if (a == "--frames")
      o.frames = std::max(10, std::atoi(v));
    else if (a == "--fov")
      o.camera.fov_y_degrees = float(std::atof(v));
    else if (a == "--height")
      o.camera.height_px = uint32_t(std::max(1, std::atoi(v)));
    else if (a == "--eye") {
      if (std::sscanf(v, "%f,%f,%f", &o.camera.eye[0], &o.camera.eye[1], &o.camera.eye[2]) != 3)
        return false;
    } else
      return false;
  }
  return true;
}

std::vector<Knob> make_knobs(const WaveSettings& base, bool with_lines) {
  std::vector<Knob> knobs;
  knobs.push_back(
      {"full",
       "full quality (256 lines, smoothing passes " + std::to_string(base.smoothing.passes) + ")",
       0, base, true});
  for (float tol : {0.0005f, 0.001f, 0.002f, 0.005f, 0.01f}) {
    Knob k{"decimation", "decimation " + std::to_string(tol * 1000).substr(0, 3) + " mm",
           tol * 1000, base, true};
    k.settings.lod.decimation_tolerance = tol;
    knobs.push_back(k);
  }
  for (float d : {4.0f, 2.0f, 1.0f}) {
    Knob k{"thinning", "thinning from " + std::to_string(d).substr(0, 3) + " m", d, base, true};
    k.settings.lod.thinning_distance = d;
    knobs.push_back(k);
  }
  for (uint32_t p : {0u, 1u, 2u, 3u}) {
    if (p == base.smoothing.passes) continue;
    Knob k{"smoothing", "smoothing passes " + std::to_string(p), double(p), base, true};
    k.settings.smoothing.passes = p;
    knobs.push_back(k);
  }
  for (uint32_t cap : {1024u, 256u, 64u, 0u}) {
    Knob k{"spray",
           cap ? "spray cap " + std::to_string(cap) + " sprites" : std::string("spray off"),
           double(cap), base, true};
    k.settings.spray.max_sprites = cap;
    k.settings.spray.enabled = cap > 0;
    knobs.push_back(k);
  }
  if (!with_lines) return knobs;
  for (uint32_t s : {2u, 4u, 8u, 16u}) {
    // Thinning from (almost) zero distance with a fixed stride: every s-th line everywhere.
    Knob k{"stride",
           "every " + std::to_string(s) + " lines (" + std::to_string(base.lines / s) + " lines)",
           double(s), base, true};
    k.settings.lod.thinning_distance = 1e-4f;
    k.settings.lod.max_thinning = s;
    knobs.push_back(k);
  }
  for (uint32_t n : {16u, 32u, 64u, 128u, 512u, 1024u}) {
    Knob k{"lines", std::to_string(n) + " lines (cost only)", double(n), base, false};
    k.settings.lines = n;
    knobs.push_back(k);
  }
  return knobs;
}

}  // namespace
}  // namespace breakwave

int main(int argc, char** argv) {
  using namespace breakwave;
  Options o;
  if (!parse(argc, argv, o) || (!o.legacy && o.asset.empty())) {
    std::fprintf(
        stderr,
        "usage: lod_error [frames] [smoothing passes]\n"
        "       lod_error --asset WAVE.bwave [--frames N] [--json FILE] [--eye X,Y,Z] [--fov DEG] "
        "[--height PX]\n");
    return 2;
  }
  std::shared_ptr<const Asset> asset;
  if (o.legacy) {
    asset = testing::make_synthetic_asset();
  } else {
    auto loaded = Asset::load_file(o.asset);
    if (!loaded.ok()) {
      std::fprintf(stderr, "lod_error: %s\n", loaded.status().message().c_str());
      return 1;
    }
    asset = loaded.value();
  }
  WaveSettings base;  // 256 lines, defaults
  base.smoothing.passes = uint32_t(o.passes);
  View view;
  view.eye = o.camera.eye;  // looking along the crest; no frustum: every line is built
  view.cull = false;
  const std::vector<Knob> knobs = make_knobs(base, !o.legacy);
  // All knobs run side by side, frame by frame (interleaved, so machine load hits them alike);
  // knob 0 is the full-quality reference and has the same state as every other instance.
  std::vector<WaveInstancePtr> inst;
  for (const Knob& k : knobs) {
    auto made = WaveInstance::create(asset, k.settings);
    if (!made.ok()) {
      std::fprintf(stderr, "lod_error: %s: %s\n", k.name.c_str(), made.status().message().c_str());
      return 1;
    }
    inst.push_back(std::move(made.value()));
  }
  std::vector<FrameGeometry> geo(knobs.size());
  std::vector<std::vector<double>> times(knobs.size());
  std::vector<testing::SurfaceErrorMeter> err(knobs.size(), testing::SurfaceErrorMeter(o.camera));
  for (int f = 0; f < 240 + o.frames; ++f) {
    for (size_t k = 0; k < knobs.size(); ++k) {
      inst[k]->advance(1.0 / 60);
      const double t0 = thread_ms();
      inst[k]->build(view, geo[k]);
      const double t1 = thread_ms();
      if (f >= 240) times[k].push_back(t1 - t0);  // after a warm-up with lips and spray present
    }
    if (f >= 240 && f % 10 == 0)
      for (size_t k = 1; k < knobs.size(); ++k)
        if (knobs[k].measure_error) err[k].add(geo[0], geo[k]);
  }
  const double focal = o.camera.focal_px();
  std::printf(
      "camera: eye (%.2f, %.2f, %.2f) m, vertical field of view %.0f deg, %u px high (%.0f px per "
      "radian)\n\n",
      double(o.camera.eye[0]), double(o.camera.eye[1]), double(o.camera.eye[2]),
      double(o.camera.fov_y_degrees), o.camera.height_px, focal);
  std::printf(
      "| knob | build ms (median) | saving | vertices | sprites | RMS mm | p99 mm | max mm | RMS "
      "px | max px |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  std::string rows;
  double base_ms = 0;
  for (size_t k = 0; k < knobs.size(); ++k) {
    std::vector<double>& t = times[k];
    std::nth_element(t.begin(), t.begin() + long(t.size() / 2), t.end());
    const double ms = t[t.size() / 2];
    if (k == 0) base_ms = ms;
    const testing::SurfaceError e = err[k].result();
    const FrameStats& st = geo[k].stats;
    if (knobs[k].measure_error)
      std::printf("| %s | %.3f | %+.0f%% | %u | %u | %.3f | %.3f | %.3f | %.3f | %.2f |\n",
                  knobs[k].name.c_str(), ms, 100.0 * (ms - base_ms) / base_ms, st.vertices,
                  st.sprites, e.rms_m * 1e3, e.p99_m * 1e3, e.max_m * 1e3, e.rms_px, e.max_px);
    else
      std::printf("| %s | %.3f | %+.0f%% | %u | %u | | | | | |\n", knobs[k].name.c_str(), ms,
                  100.0 * (ms - base_ms) / base_ms, st.vertices, st.sprites);
    char row[640];
    std::snprintf(row, sizeof row,
                  "%s    {\"group\": \"%s\", \"name\": \"%s\", \"value\": %g, \"build_ms\": %.4f, "
                  "\"vertices\": %u, "
                  "\"triangles\": %u, \"sprites\": %u, \"error\": %s",
                  k ? ",\n" : "", knobs[k].group.c_str(), knobs[k].name.c_str(), knobs[k].value, ms,
                  st.vertices, st.triangles, st.sprites, knobs[k].measure_error ? "{" : "null");
    rows += row;
    if (knobs[k].measure_error) {
      std::snprintf(row, sizeof row,
                    "\"rms_mm\": %.4f, \"p99_mm\": %.4f, \"max_mm\": %.4f, \"rms_px\": %.4f, "
                    "\"p99_px\": %.4f, "
                    "\"max_px\": %.4f}}",
                    e.rms_m * 1e3, e.p99_m * 1e3, e.max_m * 1e3, e.rms_px, e.p99_px, e.max_px);
      rows += row;
    } else {
      rows += "}";
    }
  }
  if (!o.json.empty()) {
    std::ofstream out(o.json + ".tmp", std::ios::trunc);
    out << "{\n  \"asset\": \"" << o.asset << "\",\n  \"frames\": " << o.frames
        << ",\n  \"line_spacing_m\": " << base.line_spacing << ",\n  \"camera\": {\"eye\": ["
        << o.camera.eye[0] << ", " << o.camera.eye[1] << ", " << o.camera.eye[2]
        << "], \"fov_y_degrees\": " << o.camera.fov_y_degrees
        << ", \"height_px\": " << o.camera.height_px << "},\n  \"knobs\": [\n"
        << rows << "\n  ]\n}\n";
    out.close();
    if (!out || std::rename((o.json + ".tmp").c_str(), o.json.c_str()) != 0) {
      std::fprintf(stderr, "lod_error: cannot write %s\n", o.json.c_str());
      return 1;
    }
  }
  return 0;
}
