// The image comparison and PNG round trip the image tests rely on.
#include <gtest/gtest.h>

#include <filesystem>

#include "breakwave/engine/image.hpp"

namespace breakwave::engine {
namespace {

Image gradient(int w, int h) {
  Image im;
  im.width = w;
  im.height = h;
  im.rgba.resize(static_cast<size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = &im.rgba[(static_cast<size_t>(y) * w + x) * 4];
      p[0] = static_cast<uint8_t>(x * 7);
      p[1] = static_cast<uint8_t>(y * 11);
      p[2] = static_cast<uint8_t>(x + y);
      p[3] = 255;
    }
  return im;
}

TEST(ImageCompare, IdenticalImagesHaveNoDifference) {
  const Image a = gradient(16, 9);
  Result<ImageComparison> c = compare_images(a, a, 0);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->fraction_over, 0.0);
  EXPECT_EQ(c->max_difference, 0);
}

TEST(ImageCompare, CountsPixelsBeyondTheThreshold) {
  const Image a = gradient(10, 10);
  Image b = a;
  b.rgba[0] = static_cast<uint8_t>(b.rgba[0] + 20);           // pixel 0: 20 over
  b.rgba[4 * 5 + 1] = static_cast<uint8_t>(b.rgba[4 * 5 + 1] + 5);  // pixel 5: 5 over
  Result<ImageComparison> c = compare_images(a, b, 10);
  ASSERT_TRUE(c.ok());
  EXPECT_DOUBLE_EQ(c->fraction_over, 0.01);
  EXPECT_EQ(c->max_difference, 20);
  EXPECT_EQ(c->diff.rgba[0], 255);  // marked red
  EXPECT_EQ(c->diff.rgba[1], 0);
}

TEST(ImageCompare, RefusesDifferentSizes) {
  Result<ImageComparison> c = compare_images(gradient(4, 4), gradient(4, 5), 0);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.status().message().find("4x4 vs 4x5"), std::string::npos);
}

TEST(ImagePng, RoundTripsExactly) {
  const Image a = gradient(33, 17);
  const std::string path = (std::filesystem::temp_directory_path() / "breakwave_png_roundtrip.png").string();
  ASSERT_TRUE(write_png(a, path).ok());
  Result<Image> b = read_png(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(b.ok()) << b.status().message();
  EXPECT_EQ(b->width, 33);
  EXPECT_EQ(b->height, 17);
  EXPECT_EQ(b->rgba, a.rgba);
}

TEST(ImagePng, MissingFileIsAClearError) {
  Result<Image> b = read_png("/nonexistent/dir/x.png");
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.status().code(), StatusCode::io_error);
  EXPECT_NE(b.status().message().find("/nonexistent/dir/x.png"), std::string::npos);
}

TEST(ImagePng, RefusesAnEmptyImage) {
  EXPECT_EQ(write_png(Image{}, "/tmp/never.png").code(), StatusCode::invalid_argument);
}

}  // namespace
}  // namespace breakwave::engine
