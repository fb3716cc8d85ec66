// PNG output with libpng: RGB, no filtering, zlib level 1 (frames are mostly flat colour, so
// this is both the fastest setting and small enough).
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>

#include "collbing/render/renderer.h"

namespace collbing::render {
namespace {

struct PngErrorState {
  char message[256] = {0};
};

void onPngError(png_structp png, png_const_charp msg) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", msg);
  png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {}

/// The libpng part, kept free of C++ objects with destructors because of longjmp.
bool encode(const Image& image, std::FILE* file, PngErrorState* state) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, state, onPngError, onPngWarning);
  if (png == nullptr) {
    std::snprintf(state->message, sizeof state->message, "out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(state->message, sizeof state->message, "out of memory");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_compression_level(png, 1);
  png_set_filter(png, 0, PNG_FILTER_NONE);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  // Input rows are RGBA: drop the fourth byte.
  png_set_filler(png, 0, PNG_FILLER_AFTER);
  const std::size_t stride = static_cast<std::size_t>(image.width) * 4;
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, image.rgba.data() + stride * y);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

bool writePng(const Image& image, const std::string& path, std::string* error) {
  auto fail = [error](std::string text) {
    if (error != nullptr) {
      *error = std::move(text);
    }
    return false;
  };
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    return fail("image of " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                " pixels holds " + std::to_string(image.rgba.size()) + " bytes");
  }
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) {
    return fail("cannot open " + path + " for writing: " + std::strerror(errno));
  }
  PngErrorState state;
  const bool encoded = encode(image, file, &state);
  const bool flushed = std::fflush(file) == 0 && std::ferror(file) == 0;
  const int saved_errno = errno;
  const bool closed = std::fclose(file) == 0;
  if (!encoded) {
    return fail("cannot write PNG " + path + ": " + state.message);
  }
  if (!flushed || !closed) {
    return fail("cannot write " + path + ": " + std::strerror(saved_errno));
  }
  return true;
}

}  // namespace collbing::render
