// breakwave-bake info FILE.bwave: validates an asset (a full load) and prints its metadata
// and layout. Exit 0 for a valid asset; otherwise one line on stderr with the reason.
#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include "asset_file_io.hpp"  // the runtime's read_whole_file (runtime/src, not installed)
#include "breakwave/asset.hpp"
#include "breakwave/bake/output/printable.hpp"
#include "commands.hpp"

namespace breakwave::bake_cli {

namespace {

int fail(const std::string& why) {
  std::fprintf(stderr, "breakwave-bake info: %s\n", bake::printable(why).c_str());
  return 1;
}

void print_asset(const Asset& a, const AssetFileLayout& l) {
  const AssetMetadata& m = a.metadata();
  size_t min_v = SIZE_MAX, max_v = 0, min_s = SIZE_MAX, max_s = 0;
  uint64_t total_v = 0, total_s = 0;
  for (size_t i = 0; i < a.frame_count(); ++i) {
    const FrameView f = a.frame(i);
    min_v = std::min(min_v, f.outline.size());
    max_v = std::max(max_v, f.outline.size());
    min_s = std::min(min_s, f.splash.size());
    max_s = std::max(max_s, f.splash.size());
    total_v += f.outline.size();
    total_s += f.splash.size();
  }
  // What the frames would take as plain float32 records: 8 bytes a vertex, 24 a particle.
  const uint64_t plain = total_v * 8 + total_s * 24;
  const double n = double(a.frame_count());
  std::printf("format          %u.%u, %llu bytes\n", l.version_major, l.version_minor,
              static_cast<unsigned long long>(l.file_size));
  std::printf("scene           %s\n", bake::printable(m.scene_name).c_str());
  std::printf("units           %s\n", bake::printable(m.units).c_str());
  std::printf("l0              %.6g m\n", m.particle_spacing);
  std::printf("frame interval  %.6g s (%.3f frames/s)\n", m.frame_interval, 1.0 / m.frame_interval);
  std::printf("frames          %zu (%.3f s)\n", a.frame_count(), n * m.frame_interval);
  std::printf("loop            recorded frames [%u, %u)\n", m.loop_start, m.loop_end);
  std::printf("seam error      max %.6g m, rms %.6g m (frame motion rms %.6g m)\n",
              m.seam_error_max, m.seam_error_rms, m.frame_motion_rms);
  std::printf("domain          [%g, %g] x [%g, %g] m\n", m.domain_min.x, m.domain_max.x,
              m.domain_min.y, m.domain_max.y);
  std::printf("wave            period %.6g s, height %.6g m\n", m.wavemaker_period, m.wave_height);
  std::printf("still water     y = %.6g m\n", m.still_water_level);
  std::printf("ground profile  %zu points\n", a.ground_profile().size());
  std::printf("outline         %zu..%zu vertices per frame (mean %.1f)\n", min_v, max_v,
              double(total_v) / n);
  std::printf("splash          %zu..%zu particles per frame (mean %.1f)\n", min_s, max_s,
              double(total_s) / n);
  std::printf("quantization    step %.6g m (coordinate error <= %.6g m = l0/%.0f)\n",
              l.quantization_step, l.quantization_step / 2,
              m.particle_spacing > 0 ? m.particle_spacing / (l.quantization_step / 2) : 0.0);
  std::printf("sections\n");
  for (const AssetSectionInfo& s : l.sections)
    std::printf("  %-4s %10llu bytes at %llu%s%s\n", bake::printable(s.kind).c_str(),
                static_cast<unsigned long long>(s.size), static_cast<unsigned long long>(s.offset),
                s.required ? ", required" : "", s.known ? "" : ", unknown (skipped)");
  std::printf("frame data      %u chunks of %u frames; %llu bytes delta-coded, %llu stored\n",
              l.chunk_count, l.frames_per_chunk,
              static_cast<unsigned long long>(l.frame_data_raw_bytes),
              static_cast<unsigned long long>(l.frame_data_stored_bytes));
  std::printf("compression     %.2fx vs float32 records (%llu bytes)\n",
              l.frame_data_stored_bytes ? double(plain) / double(l.frame_data_stored_bytes) : 0.0,
              static_cast<unsigned long long>(plain));
  std::printf("tool version    %s\n", bake::printable(m.tool_version).c_str());
  std::printf("bake settings\n");
  std::string settings = m.bake_settings;
  if (!settings.empty() && settings.back() != '\n') settings += '\n';
  size_t start = 0;
  while (start < settings.size()) {
    const size_t end = settings.find('\n', start);
    std::printf("  | %s\n", bake::printable(settings.substr(start, end - start)).c_str());
    start = end + 1;
  }
}

int run_info(const std::string& path) {
  // Read once (as Asset::load_file does, with its checks: a regular file, the magic before a
  // large allocation), then parse and describe the same bytes.
  std::vector<std::byte> bytes;
  if (Status s = asset_format::read_whole_file(path, bytes); !s.ok()) return fail(s.message());
  Result<std::shared_ptr<const Asset>> asset = Asset::load_memory(bytes, path);
  if (!asset) return fail(asset.status().message());
  Result<AssetFileLayout> layout = describe_asset_file(bytes, path);
  if (!layout) return fail(layout.status().message());
  print_asset(*asset.value(), layout.value());
  return 0;
}

}  // namespace

void add_info_command(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("info", "Validate a .bwave asset and print its metadata");
  auto path = std::make_shared<std::string>();
  cmd->add_option("file", *path, "the .bwave asset")->required();
  cmd->callback([&exit_code, path] { exit_code = run_info(*path); });
}

}  // namespace breakwave::bake_cli
