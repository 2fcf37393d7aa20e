// seam_report: the loop seam of baked scenes before and after the seam blend, on the stored
// outlines (the loop finder's D(sa, sb) and the metadata's seam error after the blend) and on
// the runtime's output surface (seam_jump.hpp: a line's step at the wrap against its mean step,
// per stored frame; vertices matched to the nearest point of the line before, and by arc
// length). Each scene is baked once, without the blend; the blend is then applied
// to a copy as run_bake would (same frames as `breakwave-bake bake --seam-blend N`).
//
//   OMP_WAIT_POLICY=passive nice -n 5 build/tests/bake/seam_report [--seam-blend N] [SCENE.toml
//   ...] (default: data/scenes/beach.toml data/scenes/wharf.toml, N = the bake's default)
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "breakwave/bake/bake_job.hpp"
#include "seam_jump.hpp"

namespace breakwave::bake {
namespace {

void print_jump(const char* what, const testing::SeamJump& j) {
  std::printf(
      "  %-44s wrap RMS %.5f m = %.2fx the mean step (%.5f m; largest other step %.2fx), max "
      "%.5f m = %.2fx (%.5f m; %.2fx); %llu wraps\n",
      what, j.wrap_rms, j.ratio_rms(), j.step_rms, j.worst_step_rms / j.step_rms, j.wrap_max,
      j.ratio_max(), j.step_max, j.worst_step_max / j.step_max,
      static_cast<unsigned long long>(j.wraps));
}

int report(const std::string& path, uint32_t blend_frames) {
  BakeSettings settings;
  settings.seam_blend_frames = 0;
  auto scene = load_baked_scene(path, Preset::standard, {}, &settings.bake_settings);
  if (!scene.ok()) return std::fprintf(stderr, "%s\n", scene.status().message().c_str()), 1;
  auto baked = run_bake(scene.value(), settings);
  if (!baked.ok())
    return std::fprintf(stderr, "%s: %s\n", path.c_str(), baked.status().message().c_str()), 1;
  const BakeOutput& out = baked.value();
  AssetData blended = out.asset;
  auto blend = blend_seam(out.recording, out.report.loop, settings.loop, blend_frames, blended);
  if (!blend.ok()) return std::fprintf(stderr, "%s\n", blend.status().message().c_str()), 1;
  const AssetMetadata& m = out.asset.meta;
  std::printf("%s: loop <%u, %u>, %zu frames, H = %.3f m, frame-to-frame motion RMS %.4f m\n",
              m.scene_name.c_str(), m.loop_start, m.loop_end, out.asset.frames.size(),
              m.wave_height, m.frame_motion_rms);
  std::printf(
      "  stored outlines: seam error max %.4f m (%.1f%% of H), RMS %.4f m -> after a %u-frame "
      "blend "
      "max %.4f m (%.1f%%), RMS %.4f m\n",
      m.seam_error_max, 100 * m.seam_error_max / m.wave_height, m.seam_error_rms,
      blend.value().frames, blended.meta.seam_error_max,
      100 * blended.meta.seam_error_max / m.wave_height, blended.meta.seam_error_rms);
  for (const int variant : {0, 1, 2}) {
    testing::SeamJumpSettings js;
    js.in_phase = variant != 1;
    js.lines = variant == 1 ? 8 : 2;
    js.match = variant == 2 ? testing::SeamMatch::arc_length : testing::SeamMatch::nearest;
    const char* label = variant == 0   ? "2 lines in phase, nearest"
                        : variant == 1 ? "8 lines, default pace, nearest"
                                       : "2 lines in phase, arc length";
    for (const AssetData* data : {&out.asset, static_cast<const AssetData*>(&blended)}) {
      auto jump = testing::measure_seam_jump(*data, js);
      if (!jump.ok()) return std::fprintf(stderr, "%s\n", jump.status().message().c_str()), 1;
      const std::string what =
          std::string(label) + (data == &out.asset ? ", no blend:" : ", blended:");
      print_jump(what.c_str(), jump.value());
    }
  }
  std::fflush(stdout);
  return 0;
}

}  // namespace
}  // namespace breakwave::bake

int main(int argc, char** argv) {
  uint32_t blend = breakwave::bake::BakeSettings{}.seam_blend_frames;
  std::vector<std::string> scenes;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seam-blend" && i + 1 < argc)
      blend = uint32_t(std::strtoul(argv[++i], nullptr, 10));
    else
      scenes.push_back(a);
  }
  if (scenes.empty())
    for (const char* s : {"/data/scenes/beach.toml", "/data/scenes/wharf.toml"})
      scenes.push_back(std::string(BREAKWAVE_SOURCE_DIR) + s);
  int rc = 0;
  for (const std::string& s : scenes) rc |= breakwave::bake::report(s, blend);
  return rc;
}
