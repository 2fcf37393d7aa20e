// libFuzzer harness for what a game runs on an asset: load -> WaveInstance::create -> a few
// advance + build calls, with bounded settings (3 lines, small limits, a small noise table and
// sprite buffer) so each input stays cheap. Inputs are tried as a file with repaired checksums
// and as one frame chunk wrapped in a valid asset (fuzz_inputs.hpp), the form that most often
// decodes to an asset that validates. A build that returns OK with a non-finite vertex,
// normal, foam or sprite value is a finding (abort), as is any crash or sanitizer report.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "breakwave/wave_instance.hpp"
#include "fuzz_inputs.hpp"

namespace {

using namespace breakwave;

bool finite_geometry(const FrameGeometry& g) {
  for (const SurfaceVertex& v : g.vertices)
    if (!std::isfinite(v.px) || !std::isfinite(v.py) || !std::isfinite(v.pz) ||
        !std::isfinite(v.nx) || !std::isfinite(v.ny) || !std::isfinite(v.nz) ||
        !(v.foam >= 0 && v.foam <= 1))
      return false;
  for (uint32_t i : g.indices)
    if (i >= g.vertices.size()) return false;
  for (const SpraySprite& s : g.sprites)
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.z) || !std::isfinite(s.size))
      return false;
  return true;
}

void play(std::span<const std::byte> bytes, uint8_t knobs) {
  // Skip what decompresses to more than 4 MiB before loading it: the reader fuzzer covers big
  // inputs; here they would only slow every execution down.
  Result<AssetFileLayout> layout = describe_asset_file(bytes, "fuzz");
  if (!layout || layout->frame_data_raw_bytes > (4u << 20)) return;
  Result<std::shared_ptr<const Asset>> asset = Asset::load_memory(bytes, "fuzz");
  if (!asset) return;
  WaveSettings s;
  s.lines = 3;
  s.noise.table_length = 64;
  s.spray.max_sprites = 4096;
  s.limits.max_outline_vertices = 1u << 14;
  s.limits.max_splash_particles = 1u << 14;
  s.limits.max_line_vertices = 1u << 15;
  s.limits.max_create_bytes = 64u << 20;
  // A few settings the input picks: decimation, smoothing, world scale, foam.
  s.lod.decimation_tolerance = knobs & 1 ? 0.002f : 0.0f;
  s.smoothing.passes = (knobs >> 1) & 3;
  s.world_scale = knobs & 8 ? 250.0f : 1.0f;
  s.foam.enabled = !(knobs & 16);
  Result<WaveInstancePtr> w = WaveInstance::create(asset.value(), s);
  if (!w) return;
  FrameGeometry g;
  for (int i = 0; i < 3; ++i) {
    if (!w.value()->advance(0.25).ok()) std::abort();  // a valid duration is never refused
    if (w.value()->build(View{}, g).ok() && !finite_geometry(g)) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  // The whole input is the file (so the corpus's files load as they are); its last byte also
  // picks the settings. For the wrapped chunk the first byte picks the frame count.
  std::vector<std::byte> fixed(reinterpret_cast<const std::byte*>(data),
                               reinterpret_cast<const std::byte*>(data + size));
  breakwave::fuzz::repair(fixed);
  play(fixed, data[size - 1]);
  const std::vector<std::byte> wrapped =
      breakwave::fuzz::wrap_chunk(data + 1, size - 1, 1 + data[0] % 32);
  if (!wrapped.empty()) play(wrapped, data[size - 1]);
  return 0;
}
