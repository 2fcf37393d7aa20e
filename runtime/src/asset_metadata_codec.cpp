// META and GRND sections: the metadata fields in a fixed order, and the ground polyline.
// Both are stored exactly (no quantization): float32 / float64 bit patterns, u32-length
// strings.
#include "asset_bytes.hpp"
#include "asset_format.hpp"

namespace breakwave::asset_format {

namespace {

std::string section_where(const std::string& name, const char* kind) {
  return name + ": section '" + kind + "'";
}

}  // namespace

std::vector<std::byte> encode_metadata(const AssetMetadata& m) {
  std::vector<std::byte> out;
  // Sized up front: one allocation (and it keeps GCC 12's -Wstringop-overread false
  // positive on a first push_back into an empty vector quiet).
  out.reserve(128 + m.scene_name.size() + m.units.size() + m.bake_settings.size() +
              m.tool_version.size());
  ByteWriter w(out);
  w.str(m.scene_name);
  w.str(m.units);
  w.f64(m.particle_spacing);
  w.f64(m.frame_interval);
  w.f32(m.domain_min.x);
  w.f32(m.domain_min.y);
  w.f32(m.domain_max.x);
  w.f32(m.domain_max.y);
  w.f64(m.wavemaker_period);
  w.f64(m.wave_height);
  w.f64(m.still_water_level);
  w.u32(m.loop_start);
  w.u32(m.loop_end);
  w.f64(m.seam_error_max);
  w.f64(m.seam_error_rms);
  w.f64(m.frame_motion_rms);
  w.str(m.bake_settings);
  w.str(m.tool_version);
  return out;
}

Status decode_metadata(const Section& s, uint16_t minor, const std::string& name,
                       AssetMetadata& m) {
  ByteReader r(s.bytes, s.offset, section_where(name, "META"));
  r.str(m.scene_name, "scene_name");
  r.str(m.units, "units");
  r.f64(m.particle_spacing, "particle_spacing");
  r.f64(m.frame_interval, "frame_interval");
  r.f32(m.domain_min.x, "domain_min.x");
  r.f32(m.domain_min.y, "domain_min.y");
  r.f32(m.domain_max.x, "domain_max.x");
  r.f32(m.domain_max.y, "domain_max.y");
  r.f64(m.wavemaker_period, "wavemaker_period");
  r.f64(m.wave_height, "wave_height");
  r.f64(m.still_water_level, "still_water_level");
  r.u32(m.loop_start, "loop_start");
  r.u32(m.loop_end, "loop_end");
  r.f64(m.seam_error_max, "seam_error_max");
  r.f64(m.seam_error_rms, "seam_error_rms");
  r.f64(m.frame_motion_rms, "frame_motion_rms");
  r.str(m.bake_settings, "bake_settings");
  r.str(m.tool_version, "tool_version");
  if (!r.ok()) return r.status();
  // A later minor version may append fields; version 2.0 itself has none after these.
  if (r.remaining() != 0 && minor <= kVersionMinor)
    return Status(StatusCode::corrupt_data,
                  section_where(name, "META") + " at byte " + std::to_string(r.absolute()) + ": " +
                      std::to_string(r.remaining()) + " unexpected trailing bytes");
  return {};
}

std::vector<std::byte> encode_ground(std::span<const Vec2f> profile) {
  std::vector<std::byte> out;
  ByteWriter w(out);
  w.u32(static_cast<uint32_t>(profile.size()));
  for (Vec2f p : profile) {
    w.f32(p.x);
    w.f32(p.y);
  }
  return out;
}

Status decode_ground(const Section& s, const std::string& name, std::vector<Vec2f>& out) {
  ByteReader r(s.bytes, s.offset, section_where(name, "GRND"));
  uint32_t n = 0;
  if (!r.u32(n, "point_count")) return r.status();
  if (uint64_t(n) * 8 != r.remaining())
    return Status(StatusCode::corrupt_data,
                  section_where(name, "GRND") + " at byte " + std::to_string(s.offset) + ": " +
                      std::to_string(n) + " points need " + std::to_string(uint64_t(n) * 8) +
                      " bytes, the section has " + std::to_string(r.remaining()));
  out.resize(n);
  for (Vec2f& p : out) {
    r.f32(p.x, "x");
    r.f32(p.y, "y");
  }
  return r.status();
}

}  // namespace breakwave::asset_format
