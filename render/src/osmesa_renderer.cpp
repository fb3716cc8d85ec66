// The OSMesa back end: legacy OpenGL into a client-memory buffer, no display needed.
#include <GL/osmesa.h>
// osmesa.h includes GL/gl.h.

#include <algorithm>
#include <cstring>

#include "canvas.h"

namespace collbing::render {
namespace {

/// llvmpipe's largest framebuffer side.
constexpr int kMaxSide = 16384;

class GlCanvas final : public detail::Canvas {
 public:
  void clear(Colour c) override {
    glClearColor(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  void fillConvex(const Vec2* points, std::size_t count, Colour c) override {
    // Opaque shapes skip blending: llvmpipe then writes without reading the frame.
    const bool blend = c.a != 255;
    if (blend != blending_) {
      if (blend) {
        glEnable(GL_BLEND);
      } else {
        glDisable(GL_BLEND);
      }
      blending_ = blend;
    }
    glColor4ub(c.r, c.g, c.b, c.a);
    glBegin(GL_TRIANGLE_FAN);
    for (std::size_t i = 0; i < count; ++i) {
      glVertex2d(points[i].x, points[i].y);
    }
    glEnd();
  }

 private:
  bool blending_ = false;
};

class OsMesaRenderer final : public Renderer {
 public:
  OsMesaRenderer(int width, int height, RenderOptions options)
      : width_(width), height_(height), options_(std::move(options)) {}

  ~OsMesaRenderer() override {
    if (context_ != nullptr) {
      OSMesaDestroyContext(context_);
    }
  }

  bool init(std::string* error) {
    ss_ = std::clamp(options_.supersample, 1, 4);
    while (ss_ > 1 && (width_ * ss_ > kMaxSide || height_ * ss_ > kMaxSide)) {
      --ss_;
    }
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    if (context_ == nullptr) {
      return fail(error, "OSMesaCreateContextExt failed (is Mesa's OSMesa installed?)");
    }
    buffer_.assign(static_cast<std::size_t>(width_ * ss_) * (height_ * ss_) * 4, 0);
    if (!makeCurrent()) {
      return fail(error, "OSMesaMakeCurrent failed for a " + std::to_string(width_ * ss_) + "x" +
                             std::to_string(height_ * ss_) + " buffer");
    }
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (renderer == nullptr) {
      release();
      return fail(error,
                  "OSMesa context has no GL renderer (a libGL linked ahead of libOSMesa "
                  "takes over the gl* calls)");
    }
    description_ = std::string("OSMesa / ") + renderer;
    release();
    if (options_.draw_text) {
      font_path_ = findFont(options_.font_path);
      std::string font_error;
      if (!font_path_.empty()) {
        font_ = detail::Font::open(font_path_, &font_error);
      }
      if (font_ == nullptr) {
        font_path_.clear();
        pending_warning_ =
            font_error.empty()
                ? "no font found (install fonts-dejavu-core, or pass a font path): frames have no "
                  "text"
                : font_error + ": frames have no text";
      } else if (!options_.font_path.empty() && font_path_ != options_.font_path) {
        pending_warning_ = "font " + options_.font_path + " not readable; using " + font_path_;
      }
    }
    return true;
  }

  RenderResult draw(const Scene& scene) override {
    RenderResult result;
    if (!makeCurrent()) {
      release();
      result.error = "OSMesaMakeCurrent failed";
      return result;
    }
    const FrameLayout layout = frameLayout(width_, height_);
    glViewport(0, 0, width_ * ss_, height_ * ss_);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    // Image pixels, y down; with OSMESA_Y_UP off, the buffer's first row is the top row.
    glOrtho(0.0, width_, height_, 0.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);

    GlCanvas canvas;
    texts_.clear();
    detail::paintScene(scene, layout, options_, font_.get(), canvas, texts_);
    glFinish();
    const GLenum gl_error = glGetError();
    // Not current between frames, so any thread may draw the next one.
    release();
    if (gl_error != GL_NO_ERROR) {
      result.error = "OpenGL error " + std::to_string(gl_error) + " while drawing";
      return result;
    }
    result.image.width = width_;
    result.image.height = height_;
    result.image.rgba.resize(static_cast<std::size_t>(width_) * height_ * 4);
    downsample(result.image);
    for (const detail::TextItem& t : texts_) {
      font_->draw(result.image, t);
    }
    result.warning = std::move(pending_warning_);
    pending_warning_.clear();
    result.ok = true;
    return result;
  }

  int width() const override { return width_; }
  int height() const override { return height_; }
  std::string description() const override { return description_; }
  std::string fontPath() const override { return font_path_; }

 private:
  static bool fail(std::string* error, const std::string& text) {
    if (error != nullptr) {
      *error = text;
    }
    return false;
  }

  bool makeCurrent() {
    if (OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_ * ss_,
                          height_ * ss_) == 0) {
      return false;
    }
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    return true;
  }

  static void release() { OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0); }

  /// Averages ss_ x ss_ blocks of the buffer into `out`; frames are opaque.
  void downsample(Image& out) const {
    const std::size_t src_w = static_cast<std::size_t>(width_) * ss_;
    std::uint8_t* dst = out.rgba.data();
    if (ss_ == 1) {
      std::memcpy(dst, buffer_.data(), out.rgba.size());
      for (std::size_t i = 3; i < out.rgba.size(); i += 4) {
        dst[i] = 255;
      }
      return;
    }
    if (ss_ == 2) {
      // The common case, unrolled: four samples per pixel.
      for (int y = 0; y < height_; ++y) {
        const std::uint8_t* a = buffer_.data() + static_cast<std::size_t>(2 * y) * src_w * 4;
        const std::uint8_t* b = a + src_w * 4;
        for (int x = 0; x < width_; ++x, a += 8, b += 8, dst += 4) {
          dst[0] = static_cast<std::uint8_t>((a[0] + a[4] + b[0] + b[4] + 2u) >> 2);
          dst[1] = static_cast<std::uint8_t>((a[1] + a[5] + b[1] + b[5] + 2u) >> 2);
          dst[2] = static_cast<std::uint8_t>((a[2] + a[6] + b[2] + b[6] + 2u) >> 2);
          dst[3] = 255;
        }
      }
      return;
    }
    const unsigned n = static_cast<unsigned>(ss_ * ss_);
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        unsigned sum[3] = {0, 0, 0};
        for (int sy = 0; sy < ss_; ++sy) {
          const std::uint8_t* p =
              buffer_.data() + ((static_cast<std::size_t>(y) * ss_ + sy) * src_w +
                                static_cast<std::size_t>(x) * ss_) *
                                   4;
          for (int sx = 0; sx < ss_; ++sx, p += 4) {
            sum[0] += p[0];
            sum[1] += p[1];
            sum[2] += p[2];
          }
        }
        dst[0] = static_cast<std::uint8_t>((sum[0] + n / 2) / n);
        dst[1] = static_cast<std::uint8_t>((sum[1] + n / 2) / n);
        dst[2] = static_cast<std::uint8_t>((sum[2] + n / 2) / n);
        dst[3] = 255;
        dst += 4;
      }
    }
  }

  int width_;
  int height_;
  int ss_ = 1;
  RenderOptions options_;
  OSMesaContext context_ = nullptr;
  std::vector<std::uint8_t> buffer_;
  std::unique_ptr<detail::Font> font_;
  std::string font_path_;
  std::string description_;
  std::string pending_warning_;
  std::vector<detail::TextItem> texts_;
};

}  // namespace

std::unique_ptr<Renderer> makeOsMesaRenderer(int width, int height, RenderOptions options,
                                             std::string* error) {
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide) {
    if (error != nullptr) {
      *error = "frame size " + std::to_string(width) + "x" + std::to_string(height) +
               " is outside 1.." + std::to_string(kMaxSide) + " pixels per side";
    }
    return nullptr;
  }
  auto renderer = std::make_unique<OsMesaRenderer>(width, height, std::move(options));
  if (!renderer->init(error)) {
    return nullptr;
  }
  return renderer;
}

}  // namespace collbing::render

// Mesa's OSMesa keeps one small buffer record per frame size in a list it never frees (a few
// hundred bytes per size). Under LeakSanitizer that fails every program that renders, so this
// weak hook tells LSan to ignore allocations made inside libOSMesa. A program that defines its
// own __lsan_default_suppressions replaces it (then add "leak:libOSMesa.so" there). Outside
// LSan nothing calls it.
extern "C" __attribute__((weak, visibility("default"))) const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}
