// Where the tools get their frames: a baked asset or the synthetic stand-in.
#include "wave_source.hpp"

#include "breakwave/engine/synthetic_wave.hpp"

namespace breakwave::tools {
namespace {

engine::SyntheticWave synthetic_for(uint32_t lines) {
  engine::SyntheticWave w;
  w.lines = lines;
  w.samples = 256;  // about the outline length of a baked beach frame
  w.z_max = 0.02f * static_cast<float>(lines);  // the runtime's default line spacing
  w.sprites = 4 * lines;
  return w;
}

}  // namespace

struct WaveSource::Playback {
#if BREAKWAVE_TOOLS_HAVE_WAVE_INSTANCE
  WaveInstancePtr instance;
#endif
};

WaveSource::WaveSource() : playback_(std::make_unique<Playback>()) {}
WaveSource::~WaveSource() = default;

Result<std::unique_ptr<WaveSource>> WaveSource::open(const SourceOptions& options) {
  std::unique_ptr<WaveSource> s(new WaveSource());
  s->options_ = options;
  if (options.lines < 1) return Status(StatusCode::invalid_argument, "--lines must be at least 1");
  if (options.synthetic) {
    s->ground_ = engine::synthetic_ground_profile(synthetic_for(options.lines));
    s->description_ = "synthetic wave";
    return s;
  }
  Result<std::shared_ptr<const Asset>> asset = Asset::load_file(options.asset_path);
  if (!asset) return asset.status();
  s->asset_ = asset.value();
  const std::span<const Vec2f> ground = s->asset_->ground_profile();
  s->ground_.assign(ground.begin(), ground.end());
  s->description_ = options.asset_path + " (" + s->asset_->metadata().scene_name + ", " +
                    std::to_string(s->asset_->frame_count()) + " frames)";
  if (Status st = s->set_lines(options.lines); !st.ok()) return st;
  return s;
}

Status WaveSource::set_lines(uint32_t lines) {
  if (lines < 1) return Status(StatusCode::invalid_argument, "lines must be at least 1");
  options_.lines = lines;
  time_ = 0;
  if (options_.synthetic) return Status::Ok();
#if BREAKWAVE_TOOLS_HAVE_WAVE_INSTANCE
  WaveSettings settings = default_wave_settings();
  settings.seed = options_.seed;
  settings.lines = lines;
  settings.world_scale = options_.world_scale;
  Result<WaveInstancePtr> instance = WaveInstance::create(asset_, settings);
  if (!instance) return instance.status();
  playback_->instance = std::move(instance.value());
  return Status::Ok();
#else
  return Status(StatusCode::unsupported, "playing an asset needs the runtime's WaveInstance, not built yet; use --synthetic");
#endif
}

Status WaveSource::advance(double seconds) {
  if (options_.synthetic) {
    time_ += seconds;
    return Status::Ok();
  }
#if BREAKWAVE_TOOLS_HAVE_WAVE_INSTANCE
  return playback_->instance->advance(seconds);
#else
  return Status(StatusCode::unsupported, "no WaveInstance");
#endif
}

Status WaveSource::build(const View& view, FrameGeometry& out) {
  if (options_.synthetic) {
    engine::make_synthetic_frame(synthetic_for(options_.lines), time_, out);
    return Status::Ok();
  }
#if BREAKWAVE_TOOLS_HAVE_WAVE_INSTANCE
  return playback_->instance->build(view, out);
#else
  (void)view;
  return Status(StatusCode::unsupported, "no WaveInstance");
#endif
}

}  // namespace breakwave::tools
