#include "collbing/render/world_to_pixel.h"

#include <algorithm>
#include <cmath>

namespace collbing::render {

FrameLayout frameLayout(int width, int height) {
  FrameLayout layout;
  layout.width = width;
  layout.height = height;
  const int shorter = std::max(1, std::min(width, height));
  layout.margin = std::max(2, static_cast<int>(std::lround(shorter * 0.01)));
  layout.font_px = std::clamp(static_cast<int>(std::lround(shorter * 13.0 / 800.0)), 7, 40);
  const int caption_h = static_cast<int>(std::lround(layout.font_px * 2.2));
  // Two rows of legend entries.
  const int legend_h = 2 * static_cast<int>(std::lround(layout.font_px * 1.7)) + layout.margin / 2;
  int arena_h = height - caption_h - legend_h - 2 * layout.margin;
  if (arena_h < height / 2) {
    // Too small for the bands: the arena gets the whole image.
    layout.caption = {0, 0, width, 0};
    layout.legend = {0, height, width, 0};
    layout.arena = {layout.margin, layout.margin, std::max(1, width - 2 * layout.margin),
                    std::max(1, height - 2 * layout.margin)};
    return layout;
  }
  layout.caption = {0, 0, width, caption_h};
  layout.arena = {layout.margin, caption_h + layout.margin, std::max(1, width - 2 * layout.margin),
                  arena_h};
  layout.legend = {0, height - legend_h, width, legend_h};
  return layout;
}

WorldToPixel::WorldToPixel(const physics::Rect& world, const PixelRect& viewport) {
  // A degenerate rectangle (or viewport) still gives a finite mapping.
  const double world_w = world.width() > 0.0 ? world.width() : 1.0;
  const double world_h = world.height() > 0.0 ? world.height() : 1.0;
  const double sx = std::max(1, viewport.width) / world_w;
  const double sy = std::max(1, viewport.height) / world_h;
  scale_ = std::min(sx, sy);
  // Centre the world in the viewport.
  const double used_w = world_w * scale_;
  const double used_h = world_h * scale_;
  const double left = viewport.x + (viewport.width - used_w) / 2.0;
  const double top = viewport.y + (viewport.height - used_h) / 2.0;
  // world.min.x -> left; world.max.y -> top.
  offset_ = {left - world.min.x * scale_, top + world.max.y * scale_};
}

WorldToPixel WorldToPixel::forFrame(const Scene& scene, int width, int height) {
  const double t = std::max(0.0, scene.wall_thickness);
  const physics::Rect world{{-t, -t}, {scene.arena_width + t, scene.arena_height + t}};
  return WorldToPixel(world, frameLayout(width, height).arena);
}

Vec2 WorldToPixel::toPixel(Vec2 world) const {
  return {offset_.x + world.x * scale_, offset_.y - world.y * scale_};
}

Pixel WorldToPixel::pixelAt(Vec2 world) const {
  const Vec2 p = toPixel(world);
  return {static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y))};
}

Vec2 WorldToPixel::toWorld(Vec2 pixel) const {
  return {(pixel.x - offset_.x) / scale_, (offset_.y - pixel.y) / scale_};
}

}  // namespace collbing::render
