// Turns a Scene into polygons and texts. Back-end independent.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "canvas.h"

namespace collbing::render::detail {
namespace {

using physics::operator+;
using physics::operator-;
using physics::operator*;
using physics::normalized;
using physics::perpendicular;
using physics::unitAt;

/// Polygon helpers on a canvas, in image pixels.
class Pen {
 public:
  explicit Pen(Canvas& canvas) : canvas_(canvas) {}

  void rect(double x0, double y0, double x1, double y1, Colour c) {
    const std::array<Vec2, 4> p{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
    canvas_.fillConvex(p.data(), p.size(), c);
  }

  /// A square of side `size` centred on `centre`, turned by `angle` (image y is down, so a
  /// world counter-clockwise angle is clockwise here: pass -angle).
  void square(Vec2 centre, double size, double angle, Colour c) {
    const double h = size / 2.0;
    const Vec2 u = unitAt(angle) * h;
    const Vec2 v = perpendicular(unitAt(angle)) * h;
    const std::array<Vec2, 4> p{{centre - u - v, centre + u - v, centre + u + v, centre - u + v}};
    canvas_.fillConvex(p.data(), p.size(), c);
  }

  void disc(Vec2 centre, double r, Colour c) {
    const int n = std::clamp(static_cast<int>(std::ceil(2.0 * std::numbers::pi * r / 2.0)), 12, 96);
    points_.clear();
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * std::numbers::pi * i / n;
      points_.push_back({centre.x + r * std::cos(a), centre.y + r * std::sin(a)});
    }
    canvas_.fillConvex(points_.data(), points_.size(), c);
  }

  void line(Vec2 a, Vec2 b, double width, Colour c) {
    const Vec2 d = b - a;
    const double len = physics::length(d);
    if (len <= 0.0) {
      return;
    }
    const Vec2 n = perpendicular(d * (1.0 / len)) * (width / 2.0);
    const std::array<Vec2, 4> p{{a - n, b - n, b + n, a + n}};
    canvas_.fillConvex(p.data(), p.size(), c);
  }

  void dashedLine(Vec2 a, Vec2 b, double width, double dash, double gap, Colour c) {
    const double len = physics::dist(a, b);
    if (len <= 0.0) {
      return;
    }
    const Vec2 u = (b - a) * (1.0 / len);
    for (double s = 0.0; s < len; s += dash + gap) {
      line(a + u * s, a + u * std::min(len, s + dash), width, c);
    }
  }

 private:
  Canvas& canvas_;
  std::vector<Vec2> points_;
};

/// Relative luminance (sRGB, approximate) in [0, 1].
double luminance(Colour c) {
  auto lin = [](std::uint8_t v) {
    const double s = v / 255.0;
    return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b);
}

/// Dark or white text, whichever reads better on `background`.
Colour textOn(Colour background) {
  return luminance(background) > 0.2 ? palette::kText : palette::kBlockLetter;
}

std::string formatCaption(const SceneCaption& c, const std::string& progress) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "Turn %lld   \u00b7   %.1f s simulated   \u00b7   tasks achieved %d   \u00b7   "
                "%s %d / %d",
                static_cast<long long>(c.turn), c.sim_seconds, c.tasks_achieved, progress.c_str(),
                c.placed, c.total);
  return buf;
}

/// An axis-aligned box in image pixels.
struct LabelBox {
  double x0, y0, x1, y1;
  double overlap(const LabelBox& o) const {
    const double w = std::min(x1, o.x1) - std::max(x0, o.x0);
    const double h = std::min(y1, o.y1) - std::max(y0, o.y0);
    return w > 0.0 && h > 0.0 ? w * h : 0.0;
  }
};

class ScenePainter {
 public:
  ScenePainter(const Scene& scene, const FrameLayout& layout, const RenderOptions& options,
               Font* font, Canvas& canvas, std::vector<TextItem>& texts)
      : scene_(scene),
        layout_(layout),
        options_(options),
        font_(options.draw_text ? font : nullptr),
        canvas_(canvas),
        pen_(canvas),
        texts_(texts),
        map_(WorldToPixel::forFrame(scene, layout.width, layout.height)),
        ppm_(map_.pixelsPerMetre()),
        hair_(std::max(1.0, layout.font_px / 12.0)) {}

  void paint() {
    canvas_.clear(palette::kFloor);
    arena();
    for (const physics::Rect& box : scene_.obstacles) {
      const Vec2 a = px({box.min.x, box.max.y});
      const Vec2 b = px({box.max.x, box.min.y});
      pen_.rect(a.x, a.y, b.x, b.y, palette::kWall);
    }
    for (const SceneStructure& s : scene_.structures) {
      structure(s);
    }
    if (options_.draw_sonar) {
      for (const SceneRobot& r : scene_.robots) {
        sonar(r);
      }
    }
    for (const SceneMessage& m : scene_.messages) {
      message(m);
    }
    for (const SceneBlock& b : scene_.blocks) {
      if (!b.held) {
        block(b);
      }
    }
    for (const SceneRobot& r : scene_.robots) {
      robot(r);
    }
    for (const SceneBlock& b : scene_.blocks) {
      if (b.held) {
        block(b);
      }
    }
    // Labels after every shape, so they stay readable.
    for (const SceneRobot& r : scene_.robots) {
      robotLabel(r);
    }
    if (font_ != nullptr) {
      caption();
      legend();
    }
  }

 private:
  Vec2 px(Vec2 world) const { return map_.toPixel(world); }

  void text(std::string s, int size, Vec2 anchor, HAlign align, Colour colour, bool plate) {
    if (font_ == nullptr || s.empty()) {
      return;
    }
    texts_.push_back({std::move(s), size, anchor, align, colour, plate});
  }

  /// The floor is the clear colour; around it go the walls, and around them the background.
  /// Drawing only the bands keeps llvmpipe from filling the frame three times over.
  void arena() {
    const double t = std::max(0.0, scene_.wall_thickness);
    const Vec2 f0 = px({0.0, scene_.arena_height});
    const Vec2 f1 = px({scene_.arena_width, 0.0});
    const Vec2 w0 = px({-t, scene_.arena_height + t});
    const Vec2 w1 = px({scene_.arena_width + t, -t});
    const double W = layout_.width;
    const double H = layout_.height;
    ring({0.0, 0.0}, {W, H}, w0, w1, palette::kBackground);
    ring(w0, w1, f0, f1, palette::kWall);
  }

  /// Fills the rectangle [o0, o1] minus the rectangle [i0, i1] inside it.
  void ring(Vec2 o0, Vec2 o1, Vec2 i0, Vec2 i1, Colour c) {
    pen_.rect(o0.x, o0.y, o1.x, i0.y, c);
    pen_.rect(o0.x, i1.y, o1.x, o1.y, c);
    pen_.rect(o0.x, i0.y, i0.x, i1.y, c);
    pen_.rect(i1.x, i0.y, o1.x, i1.y, c);
  }

  void structure(const SceneStructure& s) {
    const physics::StructureDef& d = s.def;
    if (d.cell_count <= 0 || d.cell_size <= 0.0) {
      return;
    }
    const double cell = d.cell_size * ppm_;
    const Vec2 dir_px = physics::length(d.direction) > 0.0
                            ? normalized(Vec2{d.direction.x, -d.direction.y})
                            : Vec2{1.0, 0.0};
    const double angle = std::atan2(dir_px.y, dir_px.x);
    // The outline colour under the whole row, then every cell's inside: shared edges and the
    // outer edges end up one hairline wide.
    for (int i = 0; i < d.cell_count; ++i) {
      pen_.square(px(d.cellCentre(i)), cell + hair_, angle, palette::kStructureLine);
    }
    for (int i = 0; i < d.cell_count; ++i) {
      pen_.square(px(d.cellCentre(i)), std::max(0.0, cell - hair_), angle, palette::kStructureFill);
    }
    // Name behind the row, on the side away from where robots deliver.
    const Vec2 mid = (d.cellCentre(0) + d.cellCentre(d.cell_count - 1)) * 0.5;
    const Vec2 n =
        physics::length(d.approach_normal) > 0 ? normalized(d.approach_normal) : Vec2{0.0, -1.0};
    const int size = std::max(7, static_cast<int>(std::lround(layout_.font_px * 0.9)));
    // Half a cell, half a capital letter and a gap of half a letter.
    const double offset = d.cell_size / 2.0 + (size * 0.9 + hair_) / ppm_;
    text(s.name, size, px(mid - n * offset), HAlign::Centre, palette::kStructureLine, false);
  }

  void sonar(const SceneRobot& r) {
    const double w = std::max(1.0, hair_ * 0.8);
    for (const SonarRay& ray : r.sonar) {
      pen_.line(px(ray.from), px(ray.to), w, palette::kSonar);
      pen_.disc(px(ray.to), w * 1.5, palette::kSonar);
    }
  }

  void message(const SceneMessage& m) {
    if (m.lost) {
      const double dash = layout_.font_px * 0.5;
      pen_.dashedLine(px(m.from), px(m.to), hair_ * 1.5, dash, dash * 0.7, palette::kLostMessage);
    } else {
      pen_.line(px(m.from), px(m.to), hair_ * 1.2, palette::kMessage);
    }
  }

  /// A block: a dark outline around its colour. An identified block also gets a white frame
  /// (with a dark edge) just outside its square, so its colour keeps its full size.
  void blockShape(Vec2 c, double side, double angle, std::uint8_t kind, bool identified) {
    const Colour fill = palette::kindColour(scene_.description, kind);
    const auto& kinds = scene_.description.kinds;
    const char type = kind < kinds.size() ? kinds[kind].letter : '?';
    if (identified) {
      const double ring = std::max(1.5, side * 0.12);
      pen_.square(c, side + 2.0 * (ring + hair_), angle, palette::kBlockOutline);
      pen_.square(c, side + 2.0 * ring, angle, palette::kIdentifiedOutline);
    }
    pen_.square(c, side, angle, palette::kBlockOutline);
    pen_.square(c, std::max(0.0, side - 2.0 * hair_), angle, fill);
    const int letter = static_cast<int>(std::lround(side * 0.62));
    if (letter >= 7) {
      text(std::string(1, type), letter, c, HAlign::Centre, textOn(fill), false);
    }
  }

  void block(const SceneBlock& b) {
    blockShape(px(b.position), b.size * ppm_, -b.angle, b.kind, b.identified);
  }

  void robotShape(Vec2 c, double r, double heading, Colour fill) {
    pen_.disc(c, r, palette::kRobotOutline);
    pen_.disc(c, std::max(0.0, r - hair_), fill);
    const Vec2 h = unitAt(heading);
    pen_.line(c + h * (r * 0.3), c + h * (r * 1.3), std::max(1.5, r * 0.2), palette::kRobotOutline);
  }

  void robot(const SceneRobot& r) {
    robotShape(px(r.position), r.radius * ppm_, -r.heading,
               palette::robotColour(scene_.description, r.type, r.failed));
  }

  /// A label beside the robot: upper right if free, else the first free corner among lower
  /// right, upper left and lower left, else the corner overlapping earlier labels least.
  void robotLabel(const SceneRobot& r) {
    if (font_ == nullptr) {
      return;
    }
    std::string label = r.name;
    if (r.failed) {
      label += " (failed)";
    } else if (!r.task.empty()) {
      label += ": " + r.task;
    }
    const Vec2 c = px(r.position);
    const double rad = r.radius * ppm_;
    const int size = std::max(7, static_cast<int>(std::lround(layout_.font_px * 0.8)));
    const double w = font_->width(label, size);
    const double half_h = size * 0.6;
    const double dx = rad + 2.0;
    const double dy = rad + size * 0.3;
    const std::array<Vec2, 4> anchors{{{c.x + dx, c.y - dy},
                                       {c.x + dx, c.y + dy},
                                       {c.x - dx - w, c.y - dy},
                                       {c.x - dx - w, c.y + dy}}};
    Vec2 best = anchors[0];
    double best_overlap = -1.0;
    for (const Vec2& a : anchors) {
      const LabelBox box{a.x, a.y - half_h, a.x + w, a.y + half_h};
      double overlap = 0.0;
      for (const LabelBox& other : labels_) {
        overlap += box.overlap(other);
      }
      // Leaving the image counts as overlap too.
      overlap +=
          w * 2.0 * half_h - box.overlap({0.0, 0.0, double(layout_.width), double(layout_.height)});
      if (best_overlap < 0.0 || overlap < best_overlap) {
        best = a;
        best_overlap = overlap;
      }
      if (overlap <= 0.0) {
        break;
      }
    }
    labels_.push_back({best.x, best.y - half_h, best.x + w, best.y + half_h});
    text(label, size, best, HAlign::Left, palette::kText, true);
  }

  void caption() {
    const PixelRect& band = layout_.caption;
    if (band.height <= 0) {
      return;
    }
    text(formatCaption(scene_.caption, scene_.description.progress),
         static_cast<int>(std::lround(layout_.font_px * 1.1)),
         {static_cast<double>(layout_.margin), band.y + band.height / 2.0}, HAlign::Left,
         palette::kText, false);
  }

  /// One legend entry: a swatch drawn by `swatch` at its centre, then a word.
  template <typename Swatch>
  void legendEntry(double& x, double& y, const std::string& word, Swatch swatch) {
    const PixelRect& band = layout_.legend;
    const int size = layout_.font_px;
    const double sw = size * 1.1;
    const double row = std::round(size * 1.7);
    const double w = sw + size * 0.4 + font_->width(word, size) + size * 1.4;
    if (x + w > band.x + band.width - layout_.margin && x > band.x + layout_.margin) {
      x = band.x + layout_.margin;
      y += row;
    }
    swatch(Vec2{x + sw / 2.0, y}, sw);
    text(word, size, {x + sw + size * 0.4, y}, HAlign::Left, palette::kText, false);
    x += w;
  }

  void legend() {
    const PixelRect& band = layout_.legend;
    if (band.height <= 0) {
      return;
    }
    double x = band.x + layout_.margin;
    double y = band.y + std::round(layout_.font_px * 1.7) / 2.0;
    const SceneDescription& d = scene_.description;
    for (std::size_t k = 0; k < d.kinds.size(); ++k) {
      const auto kind = static_cast<std::uint8_t>(k);
      legendEntry(x, y, d.kinds[k].name,
                  [&, kind](Vec2 c, double s) { blockShape(c, s, 0.0, kind, false); });
    }
    legendEntry(x, y, "identified",
                [&](Vec2 c, double s) { blockShape(c, s * 0.72, 0.0, 0, true); });
    for (std::size_t t = 0; t < d.agent_types.size(); ++t) {
      const Colour colour = d.agent_types[t].colour;
      legendEntry(x, y, d.agent_types[t].name,
                  [&, colour](Vec2 c, double s) { robotShape(c, s * 0.45, 0.0, colour); });
    }
    legendEntry(x, y, "failed",
                [&](Vec2 c, double s) { robotShape(c, s * 0.45, 0.0, palette::kFailedRobot); });
    legendEntry(x, y, "message", [&](Vec2 c, double s) {
      pen_.line({c.x - s, c.y}, {c.x + s / 2, c.y}, hair_ * 1.5, palette::kMessage.withAlpha(200));
    });
    legendEntry(x, y, "lost message", [&](Vec2 c, double s) {
      pen_.dashedLine({c.x - s, c.y}, {c.x + s / 2, c.y}, hair_ * 1.5, s * 0.35, s * 0.25,
                      palette::kLostMessage);
    });
    if (options_.draw_sonar) {
      legendEntry(x, y, "sonar", [&](Vec2 c, double s) {
        pen_.line({c.x - s, c.y}, {c.x + s / 2, c.y}, hair_, palette::kSonar.withAlpha(200));
      });
    }
    legendEntry(x, y, d.cell, [&](Vec2 c, double s) {
      pen_.square(c, s + hair_, 0.0, palette::kStructureLine);
      pen_.square(c, s - hair_, 0.0, palette::kStructureFill);
    });
  }

  const Scene& scene_;
  const FrameLayout& layout_;
  const RenderOptions& options_;
  Font* font_;
  Canvas& canvas_;
  Pen pen_;
  std::vector<TextItem>& texts_;
  WorldToPixel map_;
  double ppm_;
  /// Robot labels placed so far.
  std::vector<LabelBox> labels_;
  /// Width of outlines, pixels.
  double hair_;
};

}  // namespace

void paintScene(const Scene& scene, const FrameLayout& layout, const RenderOptions& options,
                Font* font, Canvas& canvas, std::vector<TextItem>& texts) {
  ScenePainter(scene, layout, options, font, canvas, texts).paint();
}

}  // namespace collbing::render::detail
