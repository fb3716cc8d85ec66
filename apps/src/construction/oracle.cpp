#include "collbing/app/construction/oracle.h"

#include <map>

#include "collbing/app/construction/vocabulary.h"

namespace collbing::app {

MissionCheck checkMission(const physics::World& world) {
  MissionCheck c;
  const auto& building = world.zone(construction::kBuilding);
  const auto blocks = world.blocks();
  c.total = static_cast<int>(blocks.size());
  std::map<int, std::vector<construction::BlockType>> cells;
  int off_site = 0;
  for (physics::BlockId b : blocks) {
    const auto cell = world.holder(b) ? std::nullopt : building.cellOf(world.blockPosition(b));
    if (!cell) {
      ++off_site;
      continue;
    }
    cells[*cell].push_back(world.objectKind(b));
  }
  for (const auto& [cell, types] : cells) {
    c.crowded_cells += types.size() > 1 ? 1 : 0;
  }
  // The finished part: cells 0, 1, ... each with exactly one block, types never decreasing.
  construction::BlockType last = construction::BlockType::A;
  for (int i = 0;; ++i) {
    auto it = cells.find(i);
    if (it == cells.end() || it->second.size() != 1 || it->second[0] < last) {
      break;
    }
    last = it->second[0];
    ++c.placed;
  }
  c.complete = c.placed == c.total && off_site == 0 && c.crowded_cells == 0;
  if (!c.complete) {
    c.missing = std::to_string(c.total - c.placed) + " of " + std::to_string(c.total) +
                " blocks not yet in place";
  }
  return c;
}

}  // namespace collbing::app
