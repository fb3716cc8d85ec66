// The renderer interface: draws a Scene into an RGBA image. OSMesa (software, no display) is the
// only back end today; another (for example EGL surfaceless, as Mesa 25.1 removed OSMesa) only
// has to implement Renderer, so the simulator and its callers do not change.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "collbing/render/palette.h"
#include "collbing/render/scene.h"
#include "collbing/render/world_to_pixel.h"

namespace collbing::render {

/// An RGBA image, 8 bits per channel, rows stored top row first.
struct Image {
  int width = 0;
  int height = 0;
  /// width * height * 4 bytes.
  std::vector<std::uint8_t> rgba;

  /// The colour of pixel (x, y), y = 0 being the top row. REQUIRES: inside the image.
  Colour at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
  }
  Colour at(Pixel p) const { return at(p.x, p.y); }
  bool contains(Pixel p) const { return p.x >= 0 && p.y >= 0 && p.x < width && p.y < height; }
};

/// Choices that hold for every frame a renderer draws.
struct RenderOptions {
  /// Draw each robot's sonar rays.
  bool draw_sonar = false;
  /// TrueType/OpenType font for all text; empty: DejaVu Sans, searched in the usual places.
  std::string font_path;
  /// Draw text at all (caption, legend, labels, letters on blocks).
  bool draw_text = true;
  /// Shapes are drawn at this many times the image size in each direction and averaged down,
  /// which smooths their edges (1 = off). Clamped to [1, 4].
  int supersample = 2;
};

/// What one draw call produced.
struct RenderResult {
  bool ok = false;
  /// Why drawing failed, when !ok.
  std::string error;
  /// A one-off notice for the user, e.g. that no font was found and frames have no text. Set
  /// on the first frame only.
  std::string warning;
  /// The frame, when ok.
  Image image;
  explicit operator bool() const { return ok; }
};

/// Draws scenes into images of a fixed size. draw() may be called from any thread, but from
/// one at a time. Drawing reads the scene only; the same scene always gives the same bytes.
class Renderer {
 public:
  virtual ~Renderer() = default;
  /// Draws `scene` into a width() x height() image.
  virtual RenderResult draw(const Scene& scene) = 0;
  virtual int width() const = 0;
  virtual int height() const = 0;
  /// Back end and driver, e.g. "OSMesa / llvmpipe (LLVM 15.0.6, 256 bits)".
  virtual std::string description() const = 0;
  /// The font file text is drawn with; empty when frames have no text.
  virtual std::string fontPath() const = 0;
};

/// An off-screen OSMesa renderer of `width` x `height` pixels; needs no display. Returns null
/// and sets `*error` (when not null) if the size is invalid or no context can be created.
std::unique_ptr<Renderer> makeOsMesaRenderer(int width, int height, RenderOptions options,
                                             std::string* error);

/// Writes `image` as an 8-bit RGB PNG (alpha dropped: frames are opaque) with fast zlib
/// compression. Returns false and sets `*error` (when not null) on failure.
bool writePng(const Image& image, const std::string& path, std::string* error);

/// The font file RenderOptions::font_path would resolve to: `override_path` if it names a
/// readable file, otherwise the first DejaVu Sans (then Liberation Sans, FreeSans) found in the
/// usual system folders. Empty when none is found.
std::string findFont(const std::string& override_path);

}  // namespace collbing::render
