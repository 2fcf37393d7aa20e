// Where the tools get their frames: a baked asset or the engine's synthetic one.
#include "wave_source.hpp"

#include "breakwave/engine/synthetic_wave.hpp"

namespace breakwave::tools {

Result<std::unique_ptr<WaveSource>> WaveSource::open(const SourceOptions& options) {
  std::unique_ptr<WaveSource> s(new WaveSource());
  s->options_ = options;
  Result<std::shared_ptr<const Asset>> asset =
      options.synthetic ? Asset::from_data(engine::synthetic_asset(engine::SyntheticWave{}))
                        : Asset::load_file(options.asset_path);
  if (!asset) return asset.status();
  s->asset_ = asset.value();
  if (!(s->options_.world_scale > 0.0f)) {
    const double h = s->asset_->metadata().wave_height;
    s->options_.world_scale = h > 0.0 ? static_cast<float>(kGameWaveHeight / h) : 1.0f;
  }
  s->description_ = (options.synthetic ? std::string("synthetic asset") : options.asset_path) +
                    " (" + s->asset_->metadata().scene_name + ", " +
                    std::to_string(s->asset_->frame_count()) + " frames)";
  if (Status st = s->set_lines(options.lines); !st.ok()) return st;
  return s;
}

Status WaveSource::set_lines(uint32_t lines) {
  WaveSettings settings = default_wave_settings();
  settings.seed = options_.seed;
  settings.lines = lines;
  settings.world_scale = options_.world_scale;
  settings.lod.decimation_tolerance = options_.decimation_tolerance;
  settings.lod.thinning_distance = thinning_distance();
  Result<WaveInstancePtr> instance = WaveInstance::create(asset_, settings);
  if (!instance) return instance.status();
  // The crest ends and the paddle side blend to still water, so the wave meets the engine's
  // ocean without a step: over a tenth of the crest and a twentieth of the flume.
  WavePlacement placement;
  const float scale = settings.world_scale, flume = asset_->metadata().domain_max.x * scale;
  placement.taper.crest_ends =
      0.1f * float(lines > 1 ? lines - 1 : 1) * settings.line_spacing * scale;
  placement.taper.offshore = 0.05f * flume;
  if (Status st = instance.value()->set_placement(placement); !st.ok()) return st;
  instance_ = std::move(instance.value());
  options_.lines = lines;
  return Status::Ok();
}

Status WaveSource::set_lod(float decimation_tolerance, float thinning_distance) {
  // Between frames, without re-creating the instance (playback time goes on).
  LodSettings lod = instance_->settings().lod;
  lod.decimation_tolerance = decimation_tolerance;
  lod.thinning_distance = thinning_distance;
  if (Status s = instance_->set_lod(lod); !s.ok()) return s;
  options_.decimation_tolerance = decimation_tolerance;
  options_.thinning_distance = thinning_distance;
  return Status::Ok();
}

}  // namespace breakwave::tools
