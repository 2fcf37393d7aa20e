// A runtime-only game: an in-memory asset, a wave placed along a curved coast, a water query.
#include <breakwave/wave_instance.hpp>
#include <cmath>
#include <cstdio>

#ifdef BREAKWAVE_VERSION
#error "the version macro leaked into a consumer"
#endif

int main() {
  breakwave::AssetData data;
  data.meta.frame_interval = 1.0 / 120.0;
  data.meta.still_water_level = 0.2;
  data.meta.domain_max = {2.0f, 0.5f};  // the flume the frames lie in
  data.meta.loop_end = 8;               // the 8 stored frames are the loop [0, 8)
  for (int f = 0; f < 8; ++f) {
    breakwave::AssetFrame frame;
    for (int i = 0; i <= 20; ++i)  // a small swell moving along a 2 m flume
      frame.outline.push_back(
          {0.1f * float(i), 0.2f + 0.02f * std::sin(float(i) * 0.6f - float(f) * 0.8f)});
    data.frames.push_back(frame);
  }
  auto asset = breakwave::Asset::from_data(data);
  if (!asset.ok())
    return std::fprintf(stderr, "consumer: %s\n", asset.status().message().c_str()), 1;
  breakwave::WaveSettings settings = breakwave::default_wave_settings();
  settings.lines = 32;
  auto wave = breakwave::WaveInstance::create(asset.value(), settings);
  if (!wave.ok()) return std::fprintf(stderr, "consumer: %s\n", wave.status().message().c_str()), 1;
  breakwave::WavePlacement place;
  place.position = {100.0f, 0.0f, 50.0f};
  place.coast = {{0.0f, 0.0f}, {0.05f, 1.0f}, {0.2f, 1.99f}};  // an arc of radius 10 m
  if (auto s = wave.value()->set_placement(place); !s.ok())
    return std::fprintf(stderr, "consumer: %s\n", s.message().c_str()), 1;
  wave.value()->advance(0.5);
  bool on = false;
  const auto h = wave.value()->water_height(101.0f, 50.2f, &on);
  breakwave::FrameGeometry g;
  if (!h.ok() || !wave.value()->build(breakwave::View{}, g).ok()) return 1;
  std::printf("consumer: water at %.3f m (on the wave: %d), %zu vertices\n", h.value(), int(on),
              g.vertices.size());
  return on && !g.vertices.empty() ? 0 : 1;
}
