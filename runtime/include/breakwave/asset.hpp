// The wave asset: what the bake stores and playback reads. See docs/asset-format.md.
//
// AssetData is the plain, mutable description the bake fills in and the writer
// serialises. Asset is the immutable, loaded form that any number of WaveInstances
// share read-only on any threads.
#pragma once

#include <cassert>
#include <cmath>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "breakwave/status.hpp"

namespace breakwave {

struct Vec2f {
  float x = 0, y = 0;
  friend bool operator==(const Vec2f&, const Vec2f&) = default;
};

// A particle that may become spray (its n/n0 is below the largest threshold the runtime uses).
struct SplashParticle {
  uint32_t id = 0;                                    // stable across frames of the segment
  float x = 0, y = 0;                                 // position [m]
  float density_ratio = 0;                            // n / n0
  float vx = 0, vy = 0;                               // velocity [m/s] (format version 2)
  float speed() const { return std::hypot(vx, vy); }  // |v| [m/s]
  friend bool operator==(const SplashParticle&, const SplashParticle&) = default;
};

struct AssetMetadata {
  std::string scene_name;
  std::string units = "m";       // lengths in metres, times in seconds
  double particle_spacing = 0;   // l0 [m]
  double frame_interval = 0;     // time between stored frames [s]
  Vec2f domain_min, domain_max;  // extents of the simulated flume [m]
  double wavemaker_period = 0;   // [s]; 0 when the scene has no wavemaker
  double wave_height = 0;        // representative wave height [m], for relative errors
  // Height [m] of the still water surface in the asset's y (the top of the initial water at
  // the paddle side of the flume; format version 2). A game's ocean around the wave sits here.
  double still_water_level = 0;
  uint32_t loop_start = 0;      // sa: index of the first stored frame in the recording
  uint32_t loop_end = 0;        // sb: index one past the segment in the recording
  double seam_error_max = 0;    // max outline jump at the wrap [m]
  double seam_error_rms = 0;    // RMS outline jump at the wrap [m]
  double frame_motion_rms = 0;  // typical RMS outline motion between stored frames [m]
  std::string bake_settings;    // the scene and settings as TOML text
  std::string tool_version;     // breakwave version that baked it
  friend bool operator==(const AssetMetadata&, const AssetMetadata&) = default;
};

// One stored frame of the loop segment.
struct AssetFrame {
  std::vector<Vec2f> outline;          // top outline, paddle to shore; may overturn
  std::vector<SplashParticle> splash;  // splash candidates, sorted by id
  friend bool operator==(const AssetFrame&, const AssetFrame&) = default;
};

struct AssetData {
  AssetMetadata meta;
  std::vector<Vec2f> ground_profile;  // static ground / wall polyline
  std::vector<AssetFrame> frames;     // frames of the loop segment, in order
  friend bool operator==(const AssetData&, const AssetData&) = default;
};

// A view of one loaded frame; valid while the Asset lives.
struct FrameView {
  std::span<const Vec2f> outline;
  std::span<const SplashParticle> splash;
};

class Asset {
 public:
  // Validates `data` (validate_asset_data) and wraps it.
  static Result<std::shared_ptr<const Asset>> from_data(AssetData data);
  // Parses and validates a .bwave image. `name` appears in error messages.
  static Result<std::shared_ptr<const Asset>> load_memory(std::span<const std::byte> bytes,
                                                          const std::string& name = "<memory>");
  static Result<std::shared_ptr<const Asset>> load_file(const std::string& path);

  const AssetMetadata& metadata() const { return data_.meta; }
  std::span<const Vec2f> ground_profile() const { return data_.ground_profile; }
  size_t frame_count() const { return data_.frames.size(); }
  FrameView frame(size_t i) const {
    assert(i < data_.frames.size());
    const AssetFrame& f = data_.frames[i];
    return {f.outline, f.splash};
  }
  // Largest outline / splash count of any frame, for sizing buffers once.
  size_t max_outline_vertices() const { return max_outline_; }
  size_t max_splash_particles() const { return max_splash_; }
  // Outline vertices / splash particles of all frames together, for bounding create's cost.
  size_t total_outline_vertices() const { return total_outline_; }
  size_t total_splash_particles() const { return total_splash_; }
  const AssetData& data() const { return data_; }

 private:
  explicit Asset(AssetData data);
  AssetData data_;
  size_t max_outline_ = 0;
  size_t max_splash_ = 0;
  size_t total_outline_ = 0;
  size_t total_splash_ = 0;
};

// No stored coordinate or domain bound may exceed this magnitude [m] (docs/asset-format.md).
inline constexpr double kMaxAssetCoordinate = 1e6;

// How far outside the domain a stored point may lie [m]: max(1 m, domain width, domain height).
double asset_point_margin(const AssetMetadata& meta);

// Checks the in-memory form, naming the field at fault: frames present; a positive, finite
// frame interval; finite, non-negative particle spacing, wavemaker period, wave height, seam
// errors and frame motion; loop_end - loop_start equal to the number of frames; a finite
// domain within +-kMaxAssetCoordinate with domain_min <= domain_max; every ground, outline and
// splash point finite and inside the domain grown by asset_point_margin. Asset::from_data and
// the writer use it.
Status validate_asset_data(const AssetData& data);

// Serialises `data` as .bwave version 2. Identical input gives identical bytes.
Result<std::vector<std::byte>> encode_asset(const AssetData& data);
// Writes atomically: a temp file beside `path`, fsync, then rename. On any failure the
// old file at `path` is untouched and no temp file is left behind.
Status write_asset_file(const AssetData& data, const std::string& path);

// How a .bwave image is laid out, for tools such as `breakwave-bake info`. Checks the
// container and the frame index (not the frame contents; load_memory does that).
struct AssetSectionInfo {
  std::string kind;       // "META", "GRND", "FIDX", "FDAT", or an unknown kind
  uint64_t offset = 0;    // [bytes] from the start of the file
  uint64_t size = 0;      // [bytes]
  bool required = false;  // a reader that does not know it must refuse the file
  bool known = false;     // this reader understands it
};
struct AssetFileLayout {
  uint16_t version_major = 0, version_minor = 0;
  uint64_t file_size = 0;
  std::vector<AssetSectionInfo> sections;
  uint32_t frames_per_chunk = 0, chunk_count = 0;
  double quantization_step = 0;          // [m]; coordinates are within half of it
  uint64_t frame_data_raw_bytes = 0;     // delta-coded frame data before zstd
  uint64_t frame_data_stored_bytes = 0;  // after zstd
};
Result<AssetFileLayout> describe_asset_file(std::span<const std::byte> bytes,
                                            const std::string& name = "<memory>");

}  // namespace breakwave
