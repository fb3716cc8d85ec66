// Text on frames: FreeType rasterises glyphs, which are blended into the finished image on the
// CPU. This is the same for every back end.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "collbing/render/renderer.h"

namespace collbing::render::detail {

/// How a text's anchor point relates to the text.
enum class HAlign { Left, Centre, Right };

/// One line of text to draw, in image pixels.
struct TextItem {
  std::string text;
  int px = 13;
  /// Anchor in image pixels; vertically it is the middle of a capital letter.
  Vec2 anchor;
  HAlign align = HAlign::Left;
  Colour colour;
  /// Draw a translucent plate behind the text.
  bool plate = false;
};

/// A font face at any pixel size, with a glyph cache.
class Font {
 public:
  /// Opens `path`; null and `*error` set on failure.
  static std::unique_ptr<Font> open(const std::string& path, std::string* error);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// Advance width of `text` at `px`, pixels.
  int width(std::string_view text, int px);
  /// Height of a capital letter at `px`, pixels.
  int capHeight(int px);
  /// Draws `item` into `image`, clipped to the image.
  void draw(Image& image, const TextItem& item);

 private:
  struct Glyph {
    int left = 0;
    int top = 0;
    int w = 0;
    int h = 0;
    int advance = 0;  // 26.6 fixed point
    std::vector<unsigned char> coverage;
  };
  struct Impl;
  explicit Font(std::unique_ptr<Impl> impl);
  const Glyph& glyph(char32_t c, int px);

  std::unique_ptr<Impl> impl_;
  std::map<std::pair<int, char32_t>, Glyph> cache_;
};

/// Blends `colour` (with its alpha) over the pixels [x0, x1) x [y0, y1) of `image`.
void blendRect(Image& image, int x0, int y0, int x1, int y1, Colour colour);

}  // namespace collbing::render::detail
