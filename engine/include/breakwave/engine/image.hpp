// RGBA8 images: PNG write/read and the tolerance comparison the image tests use.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "breakwave/status.hpp"

namespace breakwave::engine {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;  // row-major, top row first, 4 bytes per pixel

  const uint8_t* pixel(int x, int y) const { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
};

Status write_png(const Image& image, const std::string& path);
Result<Image> read_png(const std::string& path);

struct ImageComparison {
  double fraction_over = 0;  // share of pixels whose largest channel difference > threshold
  int max_difference = 0;    // largest channel difference anywhere [0, 255]
  Image diff;                // per-pixel |a - b| amplified, pixels over threshold in red
};

// Compares two images of the same size (an error otherwise).
Result<ImageComparison> compare_images(const Image& a, const Image& b, int threshold);

}  // namespace breakwave::engine
