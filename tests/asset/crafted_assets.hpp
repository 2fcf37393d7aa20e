// Hostile .bwave files from the outside probe of issue 15: files a reader must refuse naming
// the field at fault, and small files whose contents make WaveInstance::create expensive.
// Used by the asset and runtime tests, the fuzz corpus (bwave-make-test-files --corpus) and
// bench_create.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "breakwave/asset.hpp"

namespace breakwave::test {

// Encodes `d` as .bwave 1.0 without validate_asset_data (encode_asset refuses what the
// reader would), so that the reader's own checks can be tested. A non-zero `step` replaces
// the quantization step written into the frame index after the frames are encoded.
std::vector<std::byte> encode_unchecked(const AssetData& d, double step = 0);

// A one-frame asset whose outline zigzags: `vertices` points 1 mm apart in x alternating
// between two heights 2 cm apart: Douglas-Peucker's worst case (each split peels one vertex).
AssetData zigzag_asset(uint32_t vertices);

// A one-frame asset where every outline vertex and every splash particle lies within the
// foam radius (4 cm) of each other: `vertices` x `splash` kernel evaluations for an exact
// foam sum.
AssetData dense_splash_asset(uint32_t vertices, uint32_t splash);

// The crafted files, by name, with a fragment the reader's refusal must contain (empty when
// the file must load, and then WaveInstance::create decides).
struct CraftedFile {
  std::string name;
  std::vector<std::byte> bytes;
  std::string refusal;
  bool seed = true;  // small enough decoded (< 4 MiB) for the fuzz corpus
};
std::vector<CraftedFile> crafted_files();

}  // namespace breakwave::test
