// What a back end has to draw: convex polygons in image pixels. Everything else in a frame
// (discs, lines, dashes, grids) is built from them by the scene painter, and text is blended
// in on the CPU afterwards, so a new back end only implements Canvas.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "collbing/render/renderer.h"
#include "text.h"

namespace collbing::render::detail {

class Canvas {
 public:
  virtual ~Canvas() = default;
  /// Fills the whole image with `colour`.
  virtual void clear(Colour colour) = 0;
  /// Fills the convex polygon `points` (image pixels, y down), blending by colour.a.
  virtual void fillConvex(const Vec2* points, std::size_t count, Colour colour) = 0;
};

/// Draws the shapes of `scene` on `canvas` and appends the texts to draw on top to `texts`.
/// `font` measures text for the legend layout; with no font, no text or legend is produced.
void paintScene(const Scene& scene, const FrameLayout& layout, const RenderOptions& options,
                Font* font, Canvas& canvas, std::vector<TextItem>& texts);

}  // namespace collbing::render::detail
