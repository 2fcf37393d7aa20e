// Links the installed runtime: builds an in-memory asset and checks it validates.
#include <breakwave/asset.hpp>
#include <cstdio>
#ifdef CONSUMER_HAS_ENGINE
#include <breakwave/engine/version.hpp>
#endif

int main() {
  breakwave::AssetData data;
  data.meta.frame_interval = 1.0 / 120.0;
  data.frames.resize(2);
  data.meta.loop_end = 2;  // the stored frames are [loop_start, loop_end) of the recording
  data.frames[0].outline = {{0, 0.2f}, {1, 0.2f}};
  data.frames[1].outline = {{0, 0.21f}, {1, 0.19f}};
  auto asset = breakwave::Asset::from_data(data);
  if (!asset.ok()) {
    std::fprintf(stderr, "consumer: %s\n", asset.status().message().c_str());
    return 1;
  }
#ifdef CONSUMER_HAS_ENGINE
  std::printf("consumer: %s\n", breakwave::engine::version());
#endif
  std::printf("consumer: asset with %zu frames\n", asset.value()->frame_count());
  return asset.value()->frame_count() == 2 ? 0 : 1;
}
