// breakwave-bench: headless playback of a wave asset with per-phase timings.
//
// Each frame: advance(dt), build(view) (the runtime's phases from FrameStats), then
// upload, draw and glFinish (timed here). Reports median, p95 and max of each phase after
// the warm-up frames, triangles and sprites per frame, fps, and peak memory, as a table
// on stdout and the same figures in JSON; optionally the PNG of one frame, each render
// pass's GPU time (--pass-times) and a hash of the built surfaces (--hash).
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "breakwave/engine/allocator_tuning.hpp"
#include "breakwave/engine/camera.hpp"
#include "breakwave/engine/context.hpp"
#include "breakwave/engine/renderer.hpp"
#include "surface_hash.hpp"
#include "tool_options.hpp"
#include "tool_session.hpp"

namespace {

using namespace breakwave;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// CPU time of every thread (llvmpipe's rasterizer threads included): steadier than wall
// time when other work shares the cores.
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Summary {
  double median = 0, p95 = 0, max = 0;
};

// Nearest-rank percentiles over the measured frames.
Summary summarise(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  auto rank = [&](double q) {
    return v[std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())))];
  };
  return {rank(0.5), rank(0.95), v.back()};
}

struct Phase {
  std::string name;
  std::vector<double> ms;
};

// A JSON string literal's body: quotes, backslashes and control characters escaped.
std::string json_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out;
}

struct Options {
  tools::SourceOptions source;
  tools::ViewOptions view;
  int frames = 300, warmup = 30, png_frame = -1;
  std::string size_text = "1280x720", png_path, json_path;
  double rate = 60.0;
  bool no_render = false, lean = false, no_spray = false, pass_times = false, hash = false,
       no_world = false;
  int width = 0, height = 0;
};

// What the measured frames gave.
struct Run {
  std::vector<Phase> phases;
  std::vector<double> triangles, sprites;
  double fps = 0, cpu_ms_per_frame = 0, measured_s = 0, peak_mib = 0;
  uint64_t hash = 0;
  engine::Image picture;
  int saved_frame = -1;
};

const char* const kCpuPhases[] = {"advance", "build",  "  tiling", "  smoothing", "  normals",
                                  "  spray", "upload", "draw",     "gpu finish",  "frame"};

Status play(const Options& o, tools::Session& s, engine::Renderer* renderer, Run& run) {
  for (const char* name : kCpuPhases) run.phases.push_back({name, {}});
  if (o.pass_times) {
    for (const char* name : engine::kRenderPassNames)
      run.phases.push_back({std::string("pass ") + name, {}});
    for (const char* name : engine::kRenderPassNames)
      run.phases.push_back({std::string("gpu ") + name, {}});
    for (const char* name : engine::kRenderPassNames)
      run.phases.push_back({std::string("cpu ") + name, {}});
  }
  const float aspect = static_cast<float>(o.width) / static_cast<float>(o.height);
  const View view = engine::make_view(s.camera, aspect, true);
  tools::SurfaceHash hash;
  const int save_at = o.png_frame < 0 ? o.frames - 1 : std::min(o.png_frame, o.frames - 1);
  Clock::time_point measured_start = Clock::now();
  double cpu_start = cpu_seconds();
  for (int f = 0; f < o.warmup + o.frames; ++f) {
    if (f == o.warmup) {
      measured_start = Clock::now();
      cpu_start = cpu_seconds();
    }
    const auto frame_start = Clock::now();
    auto t = Clock::now();
    if (Status st = tools::advance(s, 1.0 / o.rate); !st.ok())
      return Status(st.code(), "advance: " + st.message());
    const double advance_ms = ms_since(t);
    t = Clock::now();
    if (Status st = tools::build(s, view); !st.ok())
      return Status(st.code(), "build: " + st.message());
    const double build_ms = ms_since(t);
    engine::RenderTimings rt;
    if (renderer) {
      renderer->upload(s.geometry, s.camera.eye());
      renderer->draw(s.camera);
      renderer->finish();
      rt = renderer->timings();
    }
    const double frame_ms = ms_since(frame_start);
    if (f < o.warmup) continue;
    if (o.hash) hash.add(s.geometry);
    const FrameStats& st = s.geometry.stats;
    const double values[] = {advance_ms,    build_ms,    st.tiling_ms, st.smoothing_ms,
                             st.normals_ms, st.spray_ms, rt.upload_ms, rt.draw_ms,
                             rt.finish_ms,  frame_ms};
    size_t i = 0;
    for (double v : values) run.phases[i++].ms.push_back(v);
    if (o.pass_times) {
      for (double v : rt.pass_wall_ms) run.phases[i++].ms.push_back(v);
      for (double v : rt.pass_gpu_ms) run.phases[i++].ms.push_back(v);
      for (double v : rt.pass_cpu_ms) run.phases[i++].ms.push_back(v);
    }
    run.triangles.push_back(static_cast<double>(s.geometry.indices.size() / 3));
    run.sprites.push_back(static_cast<double>(s.geometry.sprites.size()));
    if (renderer && !o.png_path.empty() && f - o.warmup == save_at) {
      if (Status st2 = renderer->read_pixels(run.picture); !st2.ok()) return st2;
      run.saved_frame = save_at;
    }
  }
  run.measured_s = std::chrono::duration<double>(Clock::now() - measured_start).count();
  run.fps = static_cast<double>(o.frames) / run.measured_s;
  run.cpu_ms_per_frame = 1000.0 * (cpu_seconds() - cpu_start) / static_cast<double>(o.frames);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  run.peak_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
  run.hash = hash.value();
  return Status::Ok();
}

void print_table(const Options& o, const tools::Session& s, const Run& run, const std::string& gl) {
  const tools::WaveSource& wave = *s.wave;
  const Summary tri = summarise(run.triangles), spr = summarise(run.sprites);
  std::printf("breakwave-bench %s: %s\n", BREAKWAVE_VERSION, wave.description().c_str());
  std::printf("  %u lines, %s, %d frames measured after %d warm-up, %s%s\n", wave.lines(),
              o.no_render ? "no rendering" : o.size_text.c_str(), o.frames, o.warmup, gl.c_str(),
              o.lean ? ", lean water" : "");
  std::printf("  world scale %g, camera %s, start time %.3f s\n", wave.world_scale(),
              o.view.camera.c_str(), s.start_time);
  if (s.coast) {  // the last frame's build of each wave, and where the buoy rides
    const tools::CoastScene& c = *s.coast;
    std::printf(
        "  scene coast: %zu waves, %zu + %zu triangles, buoy at (%.2f, %.2f, %.2f) m, "
        "still water %.2f m, tilt %.1f deg\n",
        c.waves.size(), c.parts[0].indices.size() / 3, c.parts[1].indices.size() / 3, c.buoy_x,
        c.buoy_y, c.buoy_z, c.still_water, std::acos(std::min(1.0f, c.buoy_up[1])) * 57.29578f);
  }
  std::printf("  LOD: decimation %g m, thinning from %g m%s\n", wave.decimation_tolerance(),
              wave.thinning_distance(),
              wave.decimation_tolerance() == 0.0f && wave.thinning_distance() == 0.0f
                  ? " (full quality)"
                  : "");
  std::printf("  %-16s %10s %10s %10s\n", "phase [ms]", "median", "p95", "max");
  for (const Phase& p : run.phases) {
    const Summary m = summarise(p.ms);
    std::printf("  %-16s %10.3f %10.3f %10.3f\n", p.name.c_str(), m.median, m.p95, m.max);
  }
  std::printf("  triangles/frame  median %.0f  max %.0f\n", tri.median, tri.max);
  std::printf("  sprites/frame    median %.0f  max %.0f\n", spr.median, spr.max);
  std::printf("  fps %.1f (sustained: %d frames in %.2f s)\n", run.fps, o.frames, run.measured_s);
  std::printf("  cpu time %.2f ms/frame (all threads)\n", run.cpu_ms_per_frame);
  std::printf("  peak memory %.1f MiB (max resident set)\n", run.peak_mib);
  if (o.hash) std::printf("  surface hash %016" PRIx64 " (%d frames)\n", run.hash, o.frames);
}

Status write_json(const Options& o, const tools::Session& s, const Run& run) {
  const tools::WaveSource& wave = *s.wave;
  std::ofstream out(o.json_path);
  out << "{\n  \"tool\": \"breakwave-bench\",\n  \"version\": \"" << BREAKWAVE_VERSION << "\",\n";
  out << "  \"source\": \""
      << json_escape(o.source.synthetic ? std::string("synthetic") : o.source.asset_path)
      << "\",\n";
  out << "  \"lines\": " << wave.lines() << ",\n  \"render\": " << (o.no_render ? "false" : "true")
      << ",\n";
  out << "  \"width\": " << o.width << ",\n  \"height\": " << o.height
      << ",\n  \"lean\": " << (o.lean ? "true" : "false") << ",\n";
  out << "  \"world_scale\": " << wave.world_scale() << ",\n  \"camera\": \""
      << json_escape(o.view.camera) << "\",\n";
  out << "  \"start_time_s\": " << s.start_time << ",\n  \"scene\": \""
      << json_escape(o.source.scene) << "\",\n";
  out << "  \"decimation_m\": " << wave.decimation_tolerance()
      << ",\n  \"thinning_m\": " << wave.thinning_distance() << ",\n";
  out << "  \"frames\": " << o.frames << ",\n  \"warmup\": " << o.warmup << ",\n";
  out << "  \"phases_ms\": {\n";
  for (size_t i = 0; i < run.phases.size(); ++i) {
    std::string name = run.phases[i].name;
    name.erase(0, name.find_first_not_of(' '));
    std::replace(name.begin(), name.end(), ' ', '_');
    const Summary m = summarise(run.phases[i].ms);
    out << "    \"" << name << "\": {\"median\": " << m.median << ", \"p95\": " << m.p95
        << ", \"max\": " << m.max << "}" << (i + 1 < run.phases.size() ? "," : "") << "\n";
  }
  const Summary tri = summarise(run.triangles), spr = summarise(run.sprites);
  out << "  },\n  \"triangles_per_frame\": {\"median\": " << tri.median << ", \"max\": " << tri.max
      << "},\n";
  out << "  \"sprites_per_frame\": {\"median\": " << spr.median << ", \"max\": " << spr.max
      << "},\n";
  if (o.hash) {
    char text[24];
    std::snprintf(text, sizeof text, "%016" PRIx64, run.hash);
    out << "  \"surface_hash\": \"" << text << "\",\n";
  }
  out << "  \"fps\": " << run.fps << ",\n  \"cpu_ms_per_frame\": " << run.cpu_ms_per_frame
      << ",\n  \"peak_memory_mib\": " << run.peak_mib << "\n}\n";
  out.close();
  if (!out) return Status(StatusCode::io_error, o.json_path + ": cannot write JSON");
  return Status::Ok();
}

int fail(const std::string& message, int code = 1) {
  std::fprintf(stderr, "breakwave-bench: %s\n", message.c_str());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Headless playback benchmark: per-phase times, fps, triangles, sprites, peak memory.",
      "breakwave-bench"};
  app.set_version_flag("--version", BREAKWAVE_VERSION);
  Options o;
  app.add_option("--frames", o.frames, "frames to measure (after the warm-up)")
      ->check(CLI::Range(1, 10000000));
  app.add_option("--warmup", o.warmup, "frames played before measuring")
      ->check(CLI::Range(0, 1000000));
  app.add_option("--size", o.size_text, "render size WxH");
  app.add_option("--rate", o.rate, "playback rate: advance() steps 1/RATE seconds")
      ->check(CLI::PositiveNumber);
  app.add_option("--png", o.png_path, "write this frame's picture (see --png-frame)");
  app.add_option("--png-frame", o.png_frame, "measured frame to save (default: the last)");
  app.add_option("--json", o.json_path, "write the figures as JSON");
  app.add_flag("--no-render", o.no_render, "runtime only: no GL context, no upload or draw");
  app.add_flag("--lean", o.lean, "lean water shader (no refraction, no texture reads)");
  app.add_flag("--no-spray", o.no_spray, "do not draw spray sprites");
  app.add_flag("--no-world", o.no_world,
               "the slab only: no ocean, no ground beyond the slab (what each costs)");
  app.add_flag("--pass-times", o.pass_times,
               "time each render pass: 'pass' rows between glFinish calls (wall), 'gpu' rows from "
               "GL timer queries, 'cpu' rows the process's CPU time between the glFinish calls");
  app.add_flag("--hash", o.hash, "print a hash of the built surfaces of the measured frames");
  tools::add_source_options(app, o.source, 65536);
  tools::add_view_options(app, o.view);
  CLI11_PARSE(app, argc, argv);
  engine::keep_freed_memory_for_reuse();  // llvmpipe allocates per draw; see the header

  if (!tools::parse_size(o.size_text, o.width, o.height))
    return fail("--size '" + o.size_text + "' is not WxH with positive W and H", 2);
  if (!tools::check_source_options("breakwave-bench", o.source)) return 2;
  if (o.no_render && !o.png_path.empty())
    return fail("--png needs rendering (drop --no-render)", 2);
  if (o.no_render && o.pass_times)
    return fail("--pass-times needs rendering (drop --no-render)", 2);

  Result<std::unique_ptr<tools::Session>> session = tools::open_session(o.source, o.view);
  if (!session) return fail(session.status().message());
  tools::Session& s = *session.value();
  if (s.empty) std::fprintf(stderr, "breakwave-bench: warning: empty first frame\n");

  std::unique_ptr<engine::HeadlessContext> context;
  std::unique_ptr<engine::Renderer> renderer;
  std::string gl = "none (--no-render)";
  if (!o.no_render) {
    Result<std::unique_ptr<engine::HeadlessContext>> c = engine::HeadlessContext::create();
    if (!c) return fail(c.status().message());
    context = std::move(c.value());
    engine::RendererSettings settings;
    settings.width = o.width;
    settings.height = o.height;
    Result<std::unique_ptr<engine::Renderer>> r = engine::Renderer::create(settings);
    if (!r) return fail("renderer: " + r.status().message());
    renderer = std::move(r.value());
    renderer->toggles().refraction = !o.lean;
    renderer->toggles().spray = !o.no_spray;
    renderer->toggles().pass_times = o.pass_times;
    if (Status st = tools::place_world(*renderer, s, !o.no_world); !st.ok())
      return fail("ground: " + st.message());
    gl = engine::gl_description();
  }

  Run run;
  if (Status st = play(o, s, renderer.get(), run); !st.ok()) return fail(st.message());
  print_table(o, s, run, gl);
  if (!o.json_path.empty())
    if (Status st = write_json(o, s, run); !st.ok()) return fail(st.message());
  if (!o.png_path.empty()) {
    if (Status st = engine::write_png(run.picture, o.png_path); !st.ok()) return fail(st.message());
    std::printf("  picture of measured frame %d: %s\n", run.saved_frame, o.png_path.c_str());
  }
  return 0;
}
