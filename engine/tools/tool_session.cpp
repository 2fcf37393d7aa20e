// The set-up breakwave-play and breakwave-bench share.
#include "tool_session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "tool_options.hpp"

namespace breakwave::tools {
namespace {

bool parse_vec3(const std::string& text, glm::vec3& out) {
  float x = 0, y = 0, z = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%f,%f,%f%c", &x, &y, &z, &tail) != 3) return false;
  out = {x, y, z};
  return std::isfinite(x) && std::isfinite(y) && std::isfinite(z);
}

// Builds every line once (no culling) and measures the whole wave.
Status measure(Session& s) {
  View all;
  all.cull = false;  // every line, so the box holds the whole wave and not just one view of it
  if (Status st = s.wave->build(all, s.geometry); !st.ok()) return st;
  glm::vec3 lo, hi;
  s.empty = !engine::geometry_bounds(s.geometry, lo, hi);
  s.landmarks = engine::wave_landmarks(s.wave->asset(), s.wave->world_scale(), s.geometry);
  return Status::Ok();
}

}  // namespace

void add_view_options(CLI::App& app, ViewOptions& o) {
  app.add_option("--camera", o.camera,
                 std::string("view: ") + engine::hero_view_names() + " (default overview)");
  app.add_option("--yaw", o.yaw,
                 "camera yaw [rad] around +y (0 looks along -z); overrides the view's");
  app.add_option("--pitch", o.pitch, "camera pitch [rad] above the horizon; overrides the view's")
      ->check(CLI::Range(-1.5, 1.5));
  app.add_option("--distance", o.distance,
                 "camera distance [m] from the target; overrides the view's")
      ->check(CLI::PositiveNumber);
  app.add_option("--target", o.target, "camera target X,Y,Z [m] world; overrides the view's");
  app.add_option("--time", o.time,
                 "start at this playback time [s], or 'overturn': when the crest overturns most")
      ->capture_default_str();
}

Result<std::unique_ptr<Session>> open_session(const SourceOptions& source,
                                              const ViewOptions& view) {
  const std::optional<engine::HeroView> hero = engine::parse_hero_view(view.camera);
  if (!hero)
    return Status(StatusCode::invalid_argument,
                  "--camera '" + view.camera + "' is not one of " + engine::hero_view_names());
  glm::vec3 target{0.0f};
  if (!view.target.empty() && !parse_vec3(view.target, target))
    return Status(StatusCode::invalid_argument, "--target '" + view.target + "' is not X,Y,Z");
  Result<std::unique_ptr<WaveSource>> wave = WaveSource::open(source);
  if (!wave) return wave.status();
  auto s = std::make_unique<Session>();
  s->wave = std::move(wave.value());
  if (Status st = measure(*s); !st.ok()) return st;
  // The default LOD follows the opening (overview) view whatever the camera, so every
  // view of one asset builds the same surface for the same time.
  const engine::OrbitCamera overview =
      engine::hero_camera(engine::HeroView::overview, s->landmarks);
  if (!s->wave->thinning_resolved()) {
    if (Status st = s->wave->set_lod(s->wave->decimation_tolerance(),
                                     kAutoThinningPerDistance * overview.distance);
        !st.ok())
      return st;
  }
  s->camera = engine::hero_camera(*hero, s->landmarks);
  if (view.yaw) s->camera.yaw = *view.yaw;
  if (view.pitch) s->camera.pitch = *view.pitch;
  if (view.distance) {
    s->camera.distance = *view.distance;
    s->camera.near_plane = std::max(0.01f * *view.distance, 0.01f);
    s->camera.far_plane = 400.0f * *view.distance;
  }
  if (!view.target.empty()) s->camera.target = target;

  if (view.time == "overturn") {
    s->start_time = overturn_time(*s->wave);
  } else if (!view.time.empty()) {
    try {
      size_t used = 0;
      s->start_time = std::stod(view.time, &used);
      if (used != view.time.size() || !(s->start_time >= 0.0) || !std::isfinite(s->start_time))
        throw std::exception();
    } catch (const std::exception&) {
      return Status(StatusCode::invalid_argument,
                    "--time '" + view.time + "' is not seconds >= 0 or 'overturn'");
    }
  }
  if (Status st = seek(*s->wave, s->start_time); !st.ok()) return st;
  return s;
}

Status reframe(Session& session) { return measure(session); }

Status place_world(engine::Renderer& renderer, const Session& s, bool surroundings) {
  engine::GroundDesc ground =
      engine::world_ground(s.wave->asset(), s.wave->world_scale(), s.landmarks);
  ground.surroundings = surroundings;
  return renderer.set_ground(ground);
}

Status seek(WaveSource& wave, double seconds) {
  while (seconds > 0.0) {
    const double step = std::min(seconds, 600.0);
    if (Status s = wave.advance(step); !s.ok()) return s;
    seconds -= step;
  }
  return Status::Ok();
}

double overturn_time(const WaveSource& wave) {
  const Asset& asset = wave.asset();
  return static_cast<double>(engine::overturn_moment(asset).frame) *
         asset.metadata().frame_interval * std::sqrt(static_cast<double>(wave.world_scale()));
}

}  // namespace breakwave::tools
