// A zone's status (construction: BuildingStatus, ObjectBTowerStatus, ObjectCTowerStatus): one
// class, one instance per zone status capability. Each reports a zone's geometry and, read from the
// world when asked, which cells hold a block.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "collbing/capabilities/types.h"
#include "collbing/physics/structure.h"

namespace collbing::caps {

struct Occupant {
  BlockId block;
  ObjectKind type;
};

class StructureStatus {
 public:
  virtual ~StructureStatus() = default;
  /// The capability's name (construction: "BuildingStatus", ...).
  virtual std::string_view name() const = 0;
  /// Row origin (centre of cell 0), direction, cell size and approach normal.
  virtual const physics::StructureDef& geometry() const = 0;
  /// For every cell (index = cell), the block not held by any robot whose centre lies in it.
  virtual std::vector<std::optional<Occupant>> occupancy() const = 0;

  int cellCount() const { return geometry().cell_count; }
  /// Centre of cell `cell`, m.
  Vec2 cellCentre(int cell) const { return geometry().cellCentre(cell); }
  double cellSize() const { return geometry().cell_size; }
  /// Unit vector pointing to the open side from which blocks are delivered.
  Vec2 approachNormal() const { return geometry().approach_normal; }
  /// The block in `cell`; nullopt when empty or out of range.
  std::optional<Occupant> occupant(int cell) const {
    const auto cells = occupancy();
    if (cell < 0 || cell >= static_cast<int>(cells.size())) {
      return std::nullopt;
    }
    return cells[static_cast<std::size_t>(cell)];
  }
  /// Highest index holding a block; nullopt when the structure is empty.
  std::optional<int> topOccupiedCell() const {
    const auto cells = occupancy();
    for (int i = static_cast<int>(cells.size()) - 1; i >= 0; --i) {
      if (cells[static_cast<std::size_t>(i)]) {
        return i;
      }
    }
    return std::nullopt;
  }
  /// Lowest index with no block; nullopt when every cell is full.
  std::optional<int> nextFreeCell() const {
    const auto cells = occupancy();
    for (int i = 0; i < static_cast<int>(cells.size()); ++i) {
      if (!cells[static_cast<std::size_t>(i)]) {
        return i;
      }
    }
    return std::nullopt;
  }
};

}  // namespace collbing::caps
