// libFuzzer harness for the .bwave reader. Each input is tried three ways:
//  1. as a file, unchanged;
//  2. as a file with its file size and CRC-32s repaired, so that mutations get past the
//     checksums into the section decoders;
//  3. as the decompressed bytes of one frame chunk (after a first byte that picks the frame
//     count), wrapped in an otherwise valid asset, to reach the chunk decoder past zstd.
// Any crash, sanitizer report or leak is a finding; error returns are expected.
#include <cstdint>
#include <vector>

#include "breakwave/asset.hpp"
#include "fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto* bytes = reinterpret_cast<const std::byte*>(data);
  (void)breakwave::Asset::load_memory({bytes, size}, "fuzz");
  (void)breakwave::describe_asset_file({bytes, size}, "fuzz");
  std::vector<std::byte> fixed(bytes, bytes + size);
  breakwave::fuzz::repair(fixed);
  (void)breakwave::Asset::load_memory(fixed, "fuzz-repaired");
  (void)breakwave::describe_asset_file(fixed, "fuzz-repaired");
  if (size >= 1) {
    const std::vector<std::byte> wrapped =
        breakwave::fuzz::wrap_chunk(data + 1, size - 1, 1 + data[0] % 32);
    if (!wrapped.empty()) (void)breakwave::Asset::load_memory(wrapped, "fuzz-chunk");
  }
  return 0;
}
