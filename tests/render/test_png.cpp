#include <doctest/doctest.h>
#include <png.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "collbing/render/renderer.h"

using namespace collbing::render;
namespace fs = std::filesystem;

namespace {

Image gradient(int w, int h) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(static_cast<std::size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * w + x) * 4];
      p[0] = static_cast<std::uint8_t>(x * 7);
      p[1] = static_cast<std::uint8_t>(y * 5);
      p[2] = static_cast<std::uint8_t>(x + y);
      p[3] = 255;
    }
  }
  return img;
}

}  // namespace

TEST_CASE("a written PNG has the PNG signature and the image's size") {
  const fs::path path = fs::temp_directory_path() / "collbing_render_test_png.png";
  const Image img = gradient(37, 21);
  std::string error;
  REQUIRE(writePng(img, path.string(), &error));
  CHECK(error.empty());

  std::FILE* f = std::fopen(path.string().c_str(), "rb");
  REQUIRE(f != nullptr);
  unsigned char sig[8];
  REQUIRE(std::fread(sig, 1, 8, f) == 8);
  std::fclose(f);
  CHECK(png_sig_cmp(sig, 0, 8) == 0);

  png_image read{};
  read.version = PNG_IMAGE_VERSION;
  REQUIRE(png_image_begin_read_from_file(&read, path.string().c_str()) != 0);
  CHECK(read.width == 37);
  CHECK(read.height == 21);
  png_image_free(&read);
  fs::remove(path);
}

TEST_CASE("a PNG read back holds the same pixels, top row first") {
  const fs::path path = fs::temp_directory_path() / "collbing_render_test_png_roundtrip.png";
  const Image img = gradient(16, 9);
  REQUIRE(writePng(img, path.string(), nullptr));
  png_image read{};
  read.version = PNG_IMAGE_VERSION;
  REQUIRE(png_image_begin_read_from_file(&read, path.string().c_str()) != 0);
  read.format = PNG_FORMAT_RGBA;
  std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(read));
  REQUIRE(png_image_finish_read(&read, nullptr, pixels.data(), 0, nullptr) != 0);
  CHECK(pixels == img.rgba);
  fs::remove(path);
}

TEST_CASE("writing a PNG into a missing folder fails with the path in the message") {
  std::string error;
  const std::string path = "/nonexistent-collbing-dir/frame_000000.png";
  CHECK_FALSE(writePng(gradient(4, 4), path, &error));
  CHECK(error.find(path) != std::string::npos);
}

TEST_CASE("an image whose buffer does not match its size is not written") {
  Image bad;
  bad.width = 10;
  bad.height = 10;
  bad.rgba.resize(12);
  std::string error;
  CHECK_FALSE(writePng(bad, (fs::temp_directory_path() / "collbing_bad.png").string(), &error));
  CHECK_FALSE(error.empty());
}
