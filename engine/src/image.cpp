// RGBA8 images: PNG write/read (stb) and the tolerance comparison the image tests use.
#include "breakwave/engine/image.hpp"

#include <algorithm>
#include <cstdlib>

// The stb implementations live in this one file, static so they cannot clash with a
// game's own copy of stb.
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wshadow"
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

namespace breakwave::engine {

Status write_png(const Image& image, const std::string& path) {
  if (image.width < 1 || image.height < 1 ||
      image.rgba.size() != static_cast<size_t>(image.width) * image.height * 4)
    return Status(StatusCode::invalid_argument, path + ": image has no pixels or a wrong buffer size");
  if (!stbi_write_png(path.c_str(), image.width, image.height, 4, image.rgba.data(), image.width * 4))
    return Status(StatusCode::io_error, path + ": cannot write PNG");
  return Status::Ok();
}

Result<Image> read_png(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) return Status(StatusCode::io_error, path + ": cannot read PNG (" + stbi_failure_reason() + ")");
  Image image;
  image.width = w;
  image.height = h;
  image.rgba.assign(data, data + static_cast<size_t>(w) * h * 4);
  stbi_image_free(data);
  return image;
}

Result<ImageComparison> compare_images(const Image& a, const Image& b, int threshold) {
  if (a.width != b.width || a.height != b.height || a.rgba.size() != b.rgba.size())
    return Status(StatusCode::invalid_argument, "images differ in size: " + std::to_string(a.width) + "x" +
                                                    std::to_string(a.height) + " vs " + std::to_string(b.width) +
                                                    "x" + std::to_string(b.height));
  ImageComparison result;
  result.diff.width = a.width;
  result.diff.height = a.height;
  result.diff.rgba.resize(a.rgba.size());
  size_t over = 0;
  for (size_t p = 0; p < a.rgba.size(); p += 4) {
    int largest = 0;
    for (size_t c = 0; c < 4; ++c) largest = std::max(largest, std::abs(int(a.rgba[p + c]) - int(b.rgba[p + c])));
    result.max_difference = std::max(result.max_difference, largest);
    const bool beyond = largest > threshold;
    over += beyond ? 1 : 0;
    const auto shade = static_cast<uint8_t>(std::min(255, largest * 8));
    result.diff.rgba[p + 0] = beyond ? 255 : shade;
    result.diff.rgba[p + 1] = beyond ? 0 : shade;
    result.diff.rgba[p + 2] = beyond ? 0 : shade;
    result.diff.rgba[p + 3] = 255;
  }
  result.fraction_over = a.rgba.empty() ? 0.0 : static_cast<double>(over) / static_cast<double>(a.rgba.size() / 4);
  return result;
}

}  // namespace breakwave::engine
