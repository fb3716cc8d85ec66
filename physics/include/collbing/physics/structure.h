// Geometry of a zone (a structure): a straight row of square cells. Cell 0 is the "bottom" of
// the row; blocks are added at increasing indices.
#pragma once

#include <optional>

#include "collbing/physics/geometry.h"

namespace collbing::physics {

struct StructureDef {
  /// Centre of cell 0, metres.
  Vec2 origin;
  /// Unit vector from cell i to cell i + 1.
  Vec2 direction{1.0, 0.0};
  /// Side of one square cell, metres (> 0).
  double cell_size = 0.5;
  /// Number of cells (> 0).
  int cell_count = 1;
  /// Unit vector perpendicular to `direction`, pointing to the open side from which robots
  /// deliver blocks.
  Vec2 approach_normal{0.0, -1.0};

  /// Centre of cell `i`, metres. Any integer `i` is accepted (cells outside [0, count) are
  /// extrapolated along the row).
  Vec2 cellCentre(int i) const { return origin + direction * (cell_size * i); }
  /// The cell whose square contains `p`, or nullopt. On a boundary between two cells the lower
  /// index wins, so the answer is unique.
  std::optional<int> cellOf(Vec2 p) const;
  /// The square of cell `i`.
  Square cellSquare(int i) const;
  /// Distance from `p` to the segment from cell 0's centre to the last cell's, m.
  double distanceToRow(Vec2 p) const;
};

}  // namespace collbing::physics
