#include "text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace collbing::render {

std::string findFont(const std::string& override_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  auto readable = [&ec](const std::string& p) {
    if (p.empty() || !fs::is_regular_file(p, ec)) {
      return false;
    }
    std::FILE* f = std::fopen(p.c_str(), "rb");
    if (f == nullptr) {
      return false;
    }
    std::fclose(f);
    return true;
  };
  if (readable(override_path)) {
    return override_path;
  }
  // Debian/Ubuntu, Fedora, Arch, openSUSE, Homebrew/macOS, then other free sans fonts.
  static constexpr const char* kCandidates[] = {
      "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
      "/usr/share/fonts/dejavu-sans-fonts/DejaVuSans.ttf",
      "/usr/share/fonts/dejavu/DejaVuSans.ttf",
      "/usr/share/fonts/TTF/DejaVuSans.ttf",
      "/usr/share/fonts/truetype/DejaVuSans.ttf",
      "/usr/local/share/fonts/DejaVuSans.ttf",
      "/opt/homebrew/share/fonts/DejaVuSans.ttf",
      "/Library/Fonts/DejaVuSans.ttf",
      "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
      "/usr/share/fonts/liberation-sans/LiberationSans-Regular.ttf",
      "/usr/share/fonts/truetype/freefont/FreeSans.ttf",
  };
  for (const char* candidate : kCandidates) {
    if (readable(candidate)) {
      return candidate;
    }
  }
  return {};
}

namespace detail {

struct Font::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  int current_px = 0;
  ~Impl() {
    if (face != nullptr) {
      FT_Done_Face(face);
    }
    if (library != nullptr) {
      FT_Done_FreeType(library);
    }
  }
};

Font::Font(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Font::~Font() = default;

std::unique_ptr<Font> Font::open(const std::string& path, std::string* error) {
  auto impl = std::make_unique<Impl>();
  if (FT_Init_FreeType(&impl->library) != 0) {
    if (error != nullptr) {
      *error = "FreeType could not be initialised";
    }
    return nullptr;
  }
  if (FT_New_Face(impl->library, path.c_str(), 0, &impl->face) != 0) {
    if (error != nullptr) {
      *error = "cannot open font " + path;
    }
    return nullptr;
  }
  return std::unique_ptr<Font>(new Font(std::move(impl)));
}

namespace {

/// Decodes UTF-8; malformed bytes become U+FFFD.
std::vector<char32_t> decodeUtf8(std::string_view s) {
  std::vector<char32_t> out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const auto b0 = static_cast<unsigned char>(s[i]);
    int extra = 0;
    char32_t cp = 0;
    if (b0 < 0x80) {
      cp = b0;
    } else if ((b0 & 0xE0) == 0xC0) {
      cp = b0 & 0x1F;
      extra = 1;
    } else if ((b0 & 0xF0) == 0xE0) {
      cp = b0 & 0x0F;
      extra = 2;
    } else if ((b0 & 0xF8) == 0xF0) {
      cp = b0 & 0x07;
      extra = 3;
    } else {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    bool good = true;
    for (int k = 1; k <= extra; ++k) {
      if (i + k >= s.size()) {
        good = false;
        break;
      }
      const auto b = static_cast<unsigned char>(s[i + k]);
      if ((b & 0xC0) != 0x80) {
        good = false;
        break;
      }
      cp = (cp << 6) | (b & 0x3F);
    }
    if (!good) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    out.push_back(cp);
    i += extra + 1;
  }
  return out;
}

}  // namespace

const Font::Glyph& Font::glyph(char32_t c, int px) {
  const auto key = std::make_pair(px, c);
  if (auto it = cache_.find(key); it != cache_.end()) {
    return it->second;
  }
  Glyph g;
  FT_Face face = impl_->face;
  if (impl_->current_px != px) {
    FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(px));
    impl_->current_px = px;
  }
  FT_UInt index = FT_Get_Char_Index(face, c);
  if (index == 0) {
    index = FT_Get_Char_Index(face, U'?');
  }
  if (FT_Load_Glyph(face, index, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) == 0) {
    const FT_GlyphSlot slot = face->glyph;
    const FT_Bitmap& bm = slot->bitmap;
    g.left = slot->bitmap_left;
    g.top = slot->bitmap_top;
    g.w = static_cast<int>(bm.width);
    g.h = static_cast<int>(bm.rows);
    g.advance = static_cast<int>(slot->advance.x);
    if (bm.pixel_mode == FT_PIXEL_MODE_GRAY) {
      g.coverage.resize(static_cast<std::size_t>(g.w) * g.h);
      for (int y = 0; y < g.h; ++y) {
        const unsigned char* row = bm.buffer + static_cast<std::ptrdiff_t>(y) * bm.pitch;
        std::copy(row, row + g.w, g.coverage.begin() + static_cast<std::ptrdiff_t>(y) * g.w);
      }
    } else {
      g.w = g.h = 0;
    }
  }
  return cache_.emplace(key, std::move(g)).first->second;
}

int Font::width(std::string_view text, int px) {
  long total = 0;
  for (char32_t c : decodeUtf8(text)) {
    total += glyph(c, px).advance;
  }
  return static_cast<int>((total + 32) >> 6);
}

int Font::capHeight(int px) {
  return glyph(U'H', px).top;
}

void blendRect(Image& image, int x0, int y0, int x1, int y1, Colour colour) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, image.width);
  y1 = std::min(y1, image.height);
  const unsigned a = colour.a;
  for (int y = y0; y < y1; ++y) {
    std::uint8_t* p = image.rgba.data() + (static_cast<std::size_t>(y) * image.width + x0) * 4;
    for (int x = x0; x < x1; ++x, p += 4) {
      p[0] = static_cast<std::uint8_t>((colour.r * a + p[0] * (255 - a) + 127) / 255);
      p[1] = static_cast<std::uint8_t>((colour.g * a + p[1] * (255 - a) + 127) / 255);
      p[2] = static_cast<std::uint8_t>((colour.b * a + p[2] * (255 - a) + 127) / 255);
    }
  }
}

void Font::draw(Image& image, const TextItem& item) {
  const std::vector<char32_t> chars = decodeUtf8(item.text);
  long advance = 0;
  for (char32_t c : chars) {
    advance += glyph(c, item.px).advance;
  }
  const int text_w = static_cast<int>((advance + 32) >> 6);
  int x = static_cast<int>(std::lround(item.anchor.x));
  if (item.align == HAlign::Centre) {
    x -= text_w / 2;
  } else if (item.align == HAlign::Right) {
    x -= text_w;
  }
  const int cap = capHeight(item.px);
  const int baseline = static_cast<int>(std::lround(item.anchor.y + cap / 2.0));
  if (item.plate) {
    const int pad = std::max(1, item.px / 6);
    const int descent = std::max(1, item.px / 4);
    blendRect(image, x - pad, baseline - cap - pad, x + text_w + pad, baseline + descent + pad / 2,
              palette::kLabelPlate);
  }
  long pen = static_cast<long>(x) << 6;
  for (char32_t c : chars) {
    const Glyph& g = glyph(c, item.px);
    const int gx = static_cast<int>((pen + 32) >> 6) + g.left;
    const int gy = baseline - g.top;
    for (int row = 0; row < g.h; ++row) {
      const int y = gy + row;
      if (y < 0 || y >= image.height) {
        continue;
      }
      for (int col = 0; col < g.w; ++col) {
        const int px = gx + col;
        if (px < 0 || px >= image.width) {
          continue;
        }
        const unsigned cov = g.coverage[static_cast<std::size_t>(row) * g.w + col];
        if (cov == 0) {
          continue;
        }
        const unsigned a = (cov * item.colour.a + 127) / 255;
        std::uint8_t* p = image.rgba.data() + (static_cast<std::size_t>(y) * image.width + px) * 4;
        p[0] = static_cast<std::uint8_t>((item.colour.r * a + p[0] * (255 - a) + 127) / 255);
        p[1] = static_cast<std::uint8_t>((item.colour.g * a + p[1] * (255 - a) + 127) / 255);
        p[2] = static_cast<std::uint8_t>((item.colour.b * a + p[2] * (255 - a) + 127) / 255);
      }
    }
    pen += g.advance;
  }
}

}  // namespace detail
}  // namespace collbing::render
