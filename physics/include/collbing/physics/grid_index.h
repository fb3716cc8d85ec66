// A uniform grid of the boxes that bound things (blocks, structure cells, obstacles, robots'
// discs), for the loaders' overlap checks: with it a check of n things against each other costs
// what the things near each one cost, not n squared.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "collbing/physics/geometry.h"

namespace collbing::physics {

/// Things binned by their bounding boxes in square cells of one side. near(box) returns every
/// thing whose box shares a cell with `box`: a superset of the things that overlap it (the exact
/// test is the caller's), in increasing id order, each once. Any finite coordinates work: cell
/// coordinates are clamped, so far boxes share edge cells, which only adds candidates. A box
/// spanning more than kMaxSpan cells a side is kept in a list every query returns.
class GridIndex {
 public:
  /// REQUIRES: cell > 0.
  explicit GridIndex(double cell) : cell_(cell) {}

  /// The box round a square of side `size` at `centre`, whatever its angle.
  static Rect around(const Square& s) {
    const double h = 0.7072 * s.size;  // half the diagonal, rounded up
    return {{s.centre.x - h, s.centre.y - h}, {s.centre.x + h, s.centre.y + h}};
  }
  /// The box round a disc.
  static Rect around(Vec2 centre, double radius) {
    return {{centre.x - radius, centre.y - radius}, {centre.x + radius, centre.y + radius}};
  }

  void add(const Rect& box, std::uint32_t id) {
    const Span s = span(box);
    if (s.x1 - s.x0 >= kMaxSpan || s.y1 - s.y0 >= kMaxSpan) {
      big_.push_back(id);
      return;
    }
    for (std::int64_t x = s.x0; x <= s.x1; ++x) {
      for (std::int64_t y = s.y0; y <= s.y1; ++y) {
        cells_[key(x, y)].push_back(id);
      }
    }
  }

  /// The ids whose boxes share a cell with `box`, ascending, without repeats.
  void near(const Rect& box, std::vector<std::uint32_t>& out) const {
    out.assign(big_.begin(), big_.end());
    const Span s = span(box);
    if (s.x1 - s.x0 >= kMaxSpan || s.y1 - s.y0 >= kMaxSpan) {
      for (const auto& [k, ids] : cells_) {  // a huge query: every thing
        out.insert(out.end(), ids.begin(), ids.end());
      }
    } else {
      for (std::int64_t x = s.x0; x <= s.x1; ++x) {
        for (std::int64_t y = s.y0; y <= s.y1; ++y) {
          const auto it = cells_.find(key(x, y));
          if (it != cells_.end()) {
            out.insert(out.end(), it->second.begin(), it->second.end());
          }
        }
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }

 private:
  static constexpr std::int64_t kMaxSpan = 64;
  static constexpr double kLimit = static_cast<double>(1 << 30);
  struct Span {
    std::int64_t x0, y0, x1, y1;
  };
  std::int64_t coord(double v) const {
    return static_cast<std::int64_t>(std::clamp(std::floor(v / cell_), -kLimit, kLimit));
  }
  Span span(const Rect& b) const {
    return {coord(b.min.x), coord(b.min.y), coord(b.max.x), coord(b.max.y)};
  }
  static std::uint64_t key(std::int64_t x, std::int64_t y) {
    return (static_cast<std::uint64_t>(x) << 32) ^ static_cast<std::uint32_t>(y);
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
  std::vector<std::uint32_t> big_;
};

}  // namespace collbing::physics
