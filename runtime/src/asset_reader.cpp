// Asset::load_memory / load_file and describe_asset_file: container -> sections -> AssetData
// -> Asset::from_data (which validates the values). No exception leaves these functions.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <new>

#include "asset_file_io.hpp"
#include "asset_format.hpp"

namespace breakwave {

namespace {

using asset_format::Container;
using asset_format::Section;

bool known_kind(uint32_t kind) {
  using namespace asset_format;
  return kind == kKindMetadata || kind == kKindGround || kind == kKindFrameIndex ||
         kind == kKindFrameData;
}

// The four sections every version-1 asset has, each exactly once. Unknown sections are
// skipped when optional and refused when flagged required.
struct KnownSections {
  const Section* meta = nullptr;
  const Section* ground = nullptr;
  const Section* index = nullptr;
  const Section* data = nullptr;
};

Result<KnownSections> find_sections(const Container& c, const std::string& name) {
  using namespace asset_format;
  KnownSections k;
  for (const Section& s : c.sections) {
    const Section** slot = s.kind == kKindMetadata     ? &k.meta
                           : s.kind == kKindGround     ? &k.ground
                           : s.kind == kKindFrameIndex ? &k.index
                           : s.kind == kKindFrameData  ? &k.data
                                                       : nullptr;
    if (!slot) {
      if (s.flags & kSectionRequired)
        return Status(StatusCode::unsupported,
                      name + ": section '" + kind_name(s.kind) + "' at byte " +
                          std::to_string(s.offset) +
                          " is marked required but this reader does not know it");
      continue;
    }
    if (*slot)
      return Status(StatusCode::corrupt_data, name + ": section '" + kind_name(s.kind) +
                                                  "' at byte " + std::to_string(s.offset) +
                                                  " appears twice");
    *slot = &s;
  }
  const std::pair<const Section*, uint32_t> need[] = {{k.meta, kKindMetadata},
                                                      {k.ground, kKindGround},
                                                      {k.index, kKindFrameIndex},
                                                      {k.data, kKindFrameData}};
  for (auto [s, kind] : need)
    if (!s)
      return Status(StatusCode::corrupt_data,
                    name + ": required section '" + kind_name(kind) + "' is missing");
  return k;
}

Result<std::shared_ptr<const Asset>> load(std::span<const std::byte> bytes,
                                          const std::string& name) {
  Result<Container> c = asset_format::parse_container(bytes, name);
  if (!c) return c.status();
  Result<KnownSections> k = find_sections(c.value(), name);
  if (!k) return k.status();
  AssetData data;
  if (Status s = asset_format::decode_metadata(*k->meta, c->minor, name, data.meta); !s.ok())
    return s;
  if (Status s = asset_format::decode_ground(*k->ground, name, data.ground_profile); !s.ok())
    return s;
  if (Status s = asset_format::decode_frames(*k->index, *k->data, name, data.frames); !s.ok())
    return s;
  Result<std::shared_ptr<const Asset>> asset = Asset::from_data(std::move(data));
  if (!asset) return Status(asset.status().code(), name + ": " + asset.status().message());
  return asset;
}

}  // namespace

Result<std::shared_ptr<const Asset>> Asset::load_memory(std::span<const std::byte> bytes,
                                                        const std::string& name) {
  try {
    return load(bytes, name);
  } catch (const std::bad_alloc&) {
    return Status(StatusCode::out_of_memory, name + ": out of memory while loading");
  } catch (const std::exception& e) {
    return Status(StatusCode::internal, name + ": " + e.what());
  }
}

Result<std::shared_ptr<const Asset>> Asset::load_file(const std::string& path) {
  try {
    std::vector<std::byte> bytes;
    if (Status s = asset_format::read_whole_file(path, bytes); !s.ok()) return s;
    return load(bytes, path);
  } catch (const std::bad_alloc&) {
    return Status(StatusCode::out_of_memory, path + ": out of memory while loading");
  } catch (const std::exception& e) {
    return Status(StatusCode::internal, path + ": " + e.what());
  }
}

Result<AssetFileLayout> describe_asset_file(std::span<const std::byte> bytes,
                                            const std::string& name) {
  try {
    Result<Container> c = asset_format::parse_container(bytes, name);
    if (!c) return c.status();
    Result<KnownSections> k = find_sections(c.value(), name);
    if (!k) return k.status();
    Result<asset_format::FrameIndexInfo> fi =
        asset_format::read_frame_index(*k->index, *k->data, name);
    if (!fi) return fi.status();
    AssetFileLayout l;
    l.version_major = c->major;
    l.version_minor = c->minor;
    l.file_size = bytes.size();
    for (const Section& s : c->sections)
      l.sections.push_back({asset_format::kind_name(s.kind), s.offset, s.bytes.size(),
                            (s.flags & asset_format::kSectionRequired) != 0, known_kind(s.kind)});
    l.frames_per_chunk = fi->frames_per_chunk;
    l.chunk_count = fi->chunk_count;
    l.quantization_step = fi->quantizer.step;
    l.frame_data_raw_bytes = fi->raw_bytes;
    l.frame_data_stored_bytes = fi->stored_bytes;
    return l;
  } catch (const std::bad_alloc&) {
    return Status(StatusCode::out_of_memory, name + ": out of memory");
  }
}

}  // namespace breakwave
