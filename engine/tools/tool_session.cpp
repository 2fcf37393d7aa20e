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

// The coast scene from the session's wave (its asset, lines, seed, scale and resolved LOD)
// at playback time `seconds`.
Status make_coast(Session& s, double seconds) {
  const WaveSource& w = *s.wave;
  Result<CoastScene> coast =
      make_coast_scene(w.shared_asset(), w.settings(), coast_radius(w.asset(), w.world_scale()));
  if (!coast) return coast.status();
  s.coast = std::make_unique<CoastScene>(std::move(coast).value());
  return seek_coast_scene(*s.coast, seconds);
}

// Both waves of the coast scene from above the bay's shore side, a little nearer than the
// whole box's framing (which leaves two thirds of the picture empty around them).
engine::OrbitCamera coast_camera(const CoastScene& c) {
  engine::OrbitCamera camera =
      engine::frame_bounds({c.bounds.lo[0], c.bounds.lo[1], c.bounds.lo[2]},
                           {c.bounds.hi[0], c.bounds.hi[1], c.bounds.hi[2]});
  camera.distance *= 0.8f;
  return camera;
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
  const bool coast = source.scene == "coast";
  if (source.scene != "flume" && !coast)
    return Status(StatusCode::invalid_argument,
                  "--scene '" + source.scene + "' is not one of flume|coast");
  if (coast && *hero != engine::HeroView::overview)
    return Status(StatusCode::invalid_argument,
                  "--camera " + view.camera +
                      ": the hero views stand in the flume's frame; --scene coast has overview "
                      "only (both waves framed), with --yaw, --pitch, --distance, --target");
  glm::vec3 target{0.0f};
  if (!view.target.empty() && !parse_vec3(view.target, target))
    return Status(StatusCode::invalid_argument, "--target '" + view.target + "' is not X,Y,Z");
  Result<std::unique_ptr<WaveSource>> wave = WaveSource::open(source);
  if (!wave) return wave.status();
  auto s = std::make_unique<Session>();
  s->wave = std::move(wave.value());
  if (Status st = measure(*s); !st.ok()) return st;
  // The default LOD follows the opening (overview) view whatever the camera, so every
  // view of one asset builds the same surface for the same time; the coast's opening view
  // is its framing of both waves.
  engine::OrbitCamera overview = engine::hero_camera(engine::HeroView::overview, s->landmarks);
  if (coast) {
    if (Status st = make_coast(*s, 0.0); !st.ok()) return st;
    overview = coast_camera(*s->coast);
  }
  if (!s->wave->thinning_resolved()) {
    if (Status st = set_lod(*s, s->wave->decimation_tolerance(),
                            kAutoThinningPerDistance * overview.distance);
        !st.ok())
      return st;
  }
  s->camera = coast ? overview : engine::hero_camera(*hero, s->landmarks);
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
  if (s->coast) {
    if (Status st = seek_coast_scene(*s->coast, s->start_time); !st.ok()) return st;
  } else if (Status st = seek(*s->wave, s->start_time); !st.ok()) {
    return st;
  }
  return s;
}

Status advance(Session& s, double seconds) {
  return s.coast ? advance_coast_scene(*s.coast, seconds) : s.wave->advance(seconds);
}

Status build(Session& s, const View& view) {
  return s.coast ? build_coast_scene(*s.coast, view, s.geometry) : s.wave->build(view, s.geometry);
}

Status set_lod(Session& s, float decimation_tolerance, float thinning_distance) {
  if (Status st = s.wave->set_lod(decimation_tolerance, thinning_distance); !st.ok()) return st;
  return s.coast ? set_coast_lod(*s.coast, s.wave->settings().lod) : Status::Ok();
}

Status reframe(Session& s) {
  if (Status st = measure(s); !st.ok()) return st;
  return s.coast ? make_coast(s, s.coast->waves[0]->time_seconds()) : Status::Ok();
}

Status place_world(engine::Renderer& renderer, const Session& s, bool surroundings) {
  if (s.coast) {
    engine::GroundDesc none;  // no profile, no surroundings: nothing drawn but the water
    none.still_water_y = s.coast->still_water;
    none.wave_height = s.coast->wave_height;
    return renderer.set_ground(none);
  }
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
