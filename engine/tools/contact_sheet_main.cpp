// breakwave-contact-sheet: tiles PNGs of one size into a grid at half size (2x2 box
// filter), a few pixels apart, for scripts/contact-sheet.sh.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "breakwave/engine/image.hpp"

int main(int argc, char** argv) {
  using namespace breakwave::engine;
  CLI::App app{"Tiles PNGs of one size into a grid at half size.", "breakwave-contact-sheet"};
  std::string out_path;
  int columns = 2;
  std::vector<std::string> inputs;
  app.add_option("output", out_path, "the sheet (PNG)")->required();
  app.add_option("--columns", columns, "pictures per row")->check(CLI::Range(1, 16));
  app.add_option("inputs", inputs, "the pictures (PNG), row by row")->required();
  CLI11_PARSE(app, argc, argv);

  std::vector<Image> images;
  for (const std::string& path : inputs) {
    breakwave::Result<Image> image = read_png(path);
    if (!image) {
      std::fprintf(stderr, "breakwave-contact-sheet: %s\n", image.status().message().c_str());
      return 1;
    }
    if (!images.empty() && (image->width != images[0].width || image->height != images[0].height)) {
      std::fprintf(stderr, "breakwave-contact-sheet: %s: %dx%d, the first picture is %dx%d\n",
                   path.c_str(), image->width, image->height, images[0].width, images[0].height);
      return 1;
    }
    images.push_back(std::move(image.value()));
  }
  constexpr int kGap = 4;
  const int w = images[0].width / 2, h = images[0].height / 2;
  const int n = static_cast<int>(images.size()), rows = (n + columns - 1) / columns;
  const int cols = n < columns ? n : columns;
  Image sheet;
  sheet.width = cols * w + (cols - 1) * kGap;
  sheet.height = rows * h + (rows - 1) * kGap;
  sheet.rgba.assign(static_cast<size_t>(sheet.width) * sheet.height * 4, 255);
  for (int i = 0; i < n; ++i) {
    const int x0 = (i % columns) * (w + kGap), y0 = (i / columns) * (h + kGap);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < 4; ++c) {
          int sum = 0;
          for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx) sum += images[i].pixel(2 * x + dx, 2 * y + dy)[c];
          sheet.rgba[(static_cast<size_t>(y0 + y) * sheet.width + x0 + x) * 4 + c] =
              static_cast<uint8_t>((sum + 2) / 4);
        }
  }
  if (breakwave::Status s = write_png(sheet, out_path); !s.ok()) {
    std::fprintf(stderr, "breakwave-contact-sheet: %s\n", s.message().c_str());
    return 1;
  }
  std::printf("breakwave-contact-sheet: %s (%dx%d, %d pictures)\n", out_path.c_str(), sheet.width,
              sheet.height, n);
  return 0;
}
