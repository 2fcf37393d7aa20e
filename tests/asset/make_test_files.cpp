// Writes the files the `breakwave-bake info` tests read: one valid asset and files that
// are not one (empty, random bytes, text, a truncated asset; missing.bwave is removed).
// With --crafted, writes the crafted files of issue 15 instead (crafted_assets.hpp), one
// NAME.bwave each; with --corpus, those of them that seed the fuzzers (tests/fuzz/corpus).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "breakwave/asset.hpp"
#include "crafted_assets.hpp"
#include "synthetic_asset.hpp"

namespace {

bool write(const std::filesystem::path& p, const void* data, size_t n) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char*>(data), std::streamsize(n));
  return bool(out);
}

}  // namespace

int main(int argc, char** argv) {
  const bool corpus = argc == 3 && std::string(argv[1]) == "--corpus";
  const bool crafted = corpus || (argc == 3 && std::string(argv[1]) == "--crafted");
  if (argc != 2 && !crafted) {
    std::fprintf(stderr, "usage: bwave-make-test-files [--crafted | --corpus] DIR\n");
    return 2;
  }
  namespace fs = std::filesystem;
  const fs::path dir = argv[argc - 1];
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (crafted) {
    for (const breakwave::test::CraftedFile& f : breakwave::test::crafted_files())
      if ((f.seed || !corpus) &&
          !write(dir / (f.name + ".bwave"), f.bytes.data(), f.bytes.size())) {
        std::fprintf(stderr, "cannot write %s in %s\n", f.name.c_str(), dir.c_str());
        return 1;
      }
    return 0;
  }
  fs::remove(dir / "missing.bwave", ec);
  breakwave::Result<std::vector<std::byte>> asset =
      breakwave::encode_asset(breakwave::test::make_small_asset());
  if (!asset) {
    std::fprintf(stderr, "encode failed: %s\n", asset.status().message().c_str());
    return 1;
  }
  const std::vector<std::byte>& a = asset.value();
  std::vector<unsigned char> random(1000);
  uint64_t s = 12345;
  for (unsigned char& c : random) {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    c = static_cast<unsigned char>(s >> 56);
  }
  const std::string text = "[scene]\nname = \"beach\"\nl0 = 0.01\n";
  const bool ok = write(dir / "valid.bwave", a.data(), a.size()) &&
                  write(dir / "empty.bwave", "", 0) &&
                  write(dir / "random.bwave", random.data(), random.size()) &&
                  write(dir / "text.bwave", text.data(), text.size()) &&
                  write(dir / "truncated.bwave", a.data(), a.size() / 2);
  if (!ok) {
    std::fprintf(stderr, "cannot write the test files in %s\n", dir.c_str());
    return 1;
  }
  return 0;
}
