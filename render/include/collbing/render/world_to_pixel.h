// Where things go in a frame: the caption band on top, the arena in the middle and the legend
// band at the bottom, and the mapping from world metres to image pixels.
#pragma once

#include "collbing/physics/geometry.h"
#include "collbing/render/scene.h"

namespace collbing::render {

/// A rectangle of pixels; (x, y) is its top-left pixel, rows grow downwards.
struct PixelRect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

/// A pixel of an image: column `x`, row `y` (row 0 is the top row).
struct Pixel {
  int x = 0;
  int y = 0;
  bool operator==(const Pixel&) const = default;
};

/// The bands of a frame of `width` x `height` pixels. It depends on the image size only, so
/// every frame of a run is framed the same way.
struct FrameLayout {
  int width = 0;
  int height = 0;
  /// Base text size in pixels (caption, legend, structure names).
  int font_px = 13;
  /// Empty space kept around the arena, pixels.
  int margin = 8;
  PixelRect caption;
  PixelRect arena;
  PixelRect legend;
};

/// The layout every renderer uses for an image of `width` x `height` pixels.
FrameLayout frameLayout(int width, int height);

/// Maps world coordinates (metres, y up) to image coordinates (pixels, y down): a world
/// rectangle is scaled uniformly to fit a pixel viewport and centred in it.
class WorldToPixel {
 public:
  /// Fits `world` into `viewport`, keeping the aspect ratio. An empty side counts as 1 m (or
  /// 1 pixel), so the mapping is always finite.
  WorldToPixel(const physics::Rect& world, const PixelRect& viewport);

  /// The mapping of a frame of `scene` at `width` x `height`: the floor plus its walls fill
  /// the arena band of frameLayout(width, height), y up in the world being up in the image.
  static WorldToPixel forFrame(const Scene& scene, int width, int height);

  /// Continuous image coordinates of `world`; pixel (c, r) covers [c, c + 1) x [r, r + 1).
  Vec2 toPixel(Vec2 world) const;
  /// The pixel that contains `world` (it may lie outside the image).
  Pixel pixelAt(Vec2 world) const;
  /// Inverse of toPixel.
  Vec2 toWorld(Vec2 pixel) const;
  /// Scale, pixels per metre.
  double pixelsPerMetre() const { return scale_; }

 private:
  double scale_ = 1.0;
  /// Image coordinates of the world point (0, 0).
  Vec2 offset_;
};

}  // namespace collbing::render
