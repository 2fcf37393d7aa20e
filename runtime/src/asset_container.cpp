// The .bwave container: fixed header, section table, sections back to back.
// Parsing checks everything it can before a section's contents are looked at, so the
// section codecs only ever see spans that lie inside the file and passed their CRC.
#include <algorithm>
#include <cstdio>

#include "asset_bytes.hpp"
#include "asset_format.hpp"

namespace breakwave::asset_format {

std::string kind_name(uint32_t kind) {
  std::string s;
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((kind >> (8 * i)) & 0xff);
    if (c < 0x20 || c > 0x7e) {
      char hex[16];
      std::snprintf(hex, sizeof hex, "0x%08x", kind);
      return hex;
    }
    s += c;
  }
  return s;
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::vector<std::byte> encode_container(std::span<const SectionBlob> sections) {
  std::vector<std::byte> out;
  ByteWriter w(out);
  const uint64_t table_end = kHeaderSize + uint64_t(kSectionEntrySize) * sections.size();
  uint64_t file_size = table_end;
  for (const SectionBlob& s : sections) file_size += s.bytes.size();

  for (uint8_t b : kMagic) w.u8(b);
  w.u16(kVersionMajor);
  w.u16(kVersionMinor);
  w.u32(kEndianMarker);
  w.u32(kHeaderSize);
  w.u32(static_cast<uint32_t>(sections.size()));
  w.u64(file_size);
  w.u32(0);  // header flags, none defined
  w.u32(0);  // header checksum, patched below
  uint64_t offset = table_end;
  for (const SectionBlob& s : sections) {
    w.u32(s.kind);
    w.u32(s.flags);
    w.u64(offset);
    w.u64(s.bytes.size());
    w.u32(crc32(s.bytes));
    w.u32(0);  // reserved
    offset += s.bytes.size();
  }
  const std::span<const std::byte> all(out);
  uint32_t crc = crc32(all.subspan(0, kHeaderChecksumAt));
  crc = crc32(all.subspan(kHeaderSize), crc);
  w.patch_u32(kHeaderChecksumAt, crc);
  for (const SectionBlob& s : sections) w.bytes(s.bytes);
  return out;
}

namespace {

Status corrupt(const std::string& name, const std::string& what) {
  return Status(StatusCode::corrupt_data, name + ": " + what);
}

bool has_magic_prefix(std::span<const std::byte> file) {
  const size_t n = std::min(file.size(), kMagic.size());
  for (size_t i = 0; i < n; ++i)
    if (std::to_integer<uint8_t>(file[i]) != kMagic[i]) return false;
  return true;
}

}  // namespace

Result<Container> parse_container(std::span<const std::byte> file, const std::string& name) {
  if (file.empty()) return corrupt(name, "empty file (0 bytes), not a .bwave asset");
  if (!has_magic_prefix(file)) return corrupt(name, "not a .bwave asset (bad magic at byte 0)");
  if (file.size() < kHeaderSize)
    return corrupt(name, "truncated: " + std::to_string(file.size()) + " bytes, shorter than the " +
                             std::to_string(kHeaderSize) + "-byte header");

  ByteReader r(file.subspan(0, kHeaderSize), 0, name + ": header");
  Container c;
  uint32_t endian = 0, section_count = 0, header_flags = 0, header_crc = 0;
  uint64_t file_size = 0;
  std::span<const std::byte> magic;
  r.take(magic, kMagic.size(), "magic");
  r.u16(c.major, "version_major");
  r.u16(c.minor, "version_minor");
  // The major version is checked before anything else: a later major may change the rest.
  if (c.major == 1)
    return Status(StatusCode::unsupported,
                  name + ": version 1 asset: rebake with this tool (format version " +
                      std::to_string(kVersionMajor) +
                      " adds the splash velocity and the still-water level)");
  if (c.major != kVersionMajor)
    return Status(StatusCode::unsupported, name + ": format version " + std::to_string(c.major) +
                                               "." + std::to_string(c.minor) +
                                               " is not supported (this reader reads " +
                                               std::to_string(kVersionMajor) + ".x)");
  r.u32(endian, "endian_marker");
  if (endian != kEndianMarker)
    return corrupt(name, "header at byte 12: byte-order marker is wrong (expected 04 03 02 01)");
  r.u32(c.header_size, "header_size");
  r.u32(section_count, "section_count");
  r.u64(file_size, "file_size");
  r.u32(header_flags, "header_flags");
  r.u32(header_crc, "header_checksum");
  if (!r.ok()) return r.status();
  if (c.header_size < kHeaderSize || c.header_size > kMaxHeaderSize)
    return corrupt(name, "header at byte 16: header size " + std::to_string(c.header_size) +
                             " is outside [" + std::to_string(kHeaderSize) + ", " +
                             std::to_string(kMaxHeaderSize) + "]");
  if (file_size != file.size())
    return corrupt(name, (file.size() < file_size ? "truncated: " : "trailing data: ") +
                             std::string("file has ") + std::to_string(file.size()) +
                             " bytes, its header (byte 24) says " + std::to_string(file_size));
  if (section_count > kMaxSections)
    return corrupt(name, "header at byte 20: " + std::to_string(section_count) +
                             " sections, more than the limit of " + std::to_string(kMaxSections));
  const uint64_t table_end = c.header_size + uint64_t(section_count) * kSectionEntrySize;
  if (table_end > file.size())
    return corrupt(name, "section table (" + std::to_string(section_count) + " entries from byte " +
                             std::to_string(c.header_size) + ") runs past the end of the " +
                             std::to_string(file.size()) + "-byte file");
  uint32_t crc = crc32(file.subspan(0, kHeaderChecksumAt));
  crc = crc32(file.subspan(kHeaderSize, static_cast<size_t>(table_end - kHeaderSize)), crc);
  if (crc != header_crc)
    return corrupt(name, "header checksum mismatch (header and section table, bytes 0.." +
                             std::to_string(table_end) + ")");

  ByteReader t(file.subspan(c.header_size, static_cast<size_t>(table_end - c.header_size)),
               c.header_size, name + ": section table");
  uint64_t next = table_end;  // sections follow the table back to back, in table order
  c.sections.reserve(section_count);
  for (uint32_t i = 0; i < section_count; ++i) {
    const uint64_t entry_at = t.absolute();
    Section s;
    uint64_t size = 0;
    uint32_t section_crc = 0, reserved = 0;
    t.u32(s.kind, "kind");
    t.u32(s.flags, "flags");
    t.u64(s.offset, "offset");
    t.u64(size, "size");
    t.u32(section_crc, "checksum");
    t.u32(reserved, "reserved");
    if (!t.ok()) return t.status();
    const std::string what = "section " + std::to_string(i) + " '" + kind_name(s.kind) +
                             "' (table entry at byte " + std::to_string(entry_at) + ")";
    if (s.offset != next)
      return corrupt(name, what + ": offset " + std::to_string(s.offset) + ", expected " +
                               std::to_string(next) + " (sections are contiguous)");
    if (size > file.size() - s.offset)
      return corrupt(name, what + ": " + std::to_string(size) + " bytes from byte " +
                               std::to_string(s.offset) + " run past the end of the file");
    s.bytes = file.subspan(static_cast<size_t>(s.offset), static_cast<size_t>(size));
    if (crc32(s.bytes) != section_crc)
      return corrupt(name, what + ": checksum mismatch over bytes " + std::to_string(s.offset) +
                               ".." + std::to_string(s.offset + size));
    next = s.offset + size;
    c.sections.push_back(s);
  }
  if (next != file.size())
    return corrupt(name, "bytes " + std::to_string(next) + ".." + std::to_string(file.size()) +
                             " after the last section belong to no section");
  return c;
}

}  // namespace breakwave::asset_format
