// encode_asset / write_asset_file: AssetData -> sections -> container bytes -> file.
// Deterministic: no timestamps, fixed section order, fixed zstd level and parameters.
#include <new>

#include "asset_file_io.hpp"
#include "asset_format.hpp"

namespace breakwave {

namespace {

Status check_encodable(const AssetData& data) {
  // One definition of "valid": the same check the loader applies to what it read.
  if (Status valid = validate_asset_data(data); !valid.ok())
    return Status(StatusCode::invalid_argument, valid.message());
  const uint64_t kU32 = UINT32_MAX;
  if (data.ground_profile.size() > kU32)
    return Status(StatusCode::invalid_argument, "ground profile has too many points");
  for (const std::string* s :
       {&data.meta.scene_name, &data.meta.units, &data.meta.bake_settings, &data.meta.tool_version})
    if (s->size() > kU32)
      return Status(StatusCode::invalid_argument, "a metadata string is longer than 4 GiB");
  return {};
}

Result<std::vector<std::byte>> encode(const AssetData& data) {
  using namespace asset_format;
  if (Status s = check_encodable(data); !s.ok()) return s;
  Result<FrameSections> frames = encode_frames(data);
  if (!frames) return frames.status();
  const SectionBlob sections[] = {
      {kKindMetadata, kSectionRequired, encode_metadata(data.meta)},
      {kKindGround, kSectionRequired, encode_ground(data.ground_profile)},
      {kKindFrameIndex, kSectionRequired, std::move(frames->index)},
      {kKindFrameData, kSectionRequired, std::move(frames->data)},
  };
  return encode_container(sections);
}

}  // namespace

Result<std::vector<std::byte>> encode_asset(const AssetData& data) {
  try {
    return encode(data);
  } catch (const std::bad_alloc&) {
    return Status(StatusCode::out_of_memory, "out of memory encoding the asset");
  }
}

Status write_asset_file(const AssetData& data, const std::string& path) {
  Result<std::vector<std::byte>> bytes = encode_asset(data);
  if (!bytes) return Status(bytes.status().code(), path + ": " + bytes.status().message());
  try {
    return asset_format::write_file_atomic(path, bytes.value());
  } catch (const std::bad_alloc&) {
    return Status(StatusCode::out_of_memory, path + ": out of memory writing the asset");
  }
}

}  // namespace breakwave
