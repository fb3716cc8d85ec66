// The mission oracle: the simulator (not the robots) checks the physical outcome.
#pragma once

#include <string>
#include <vector>

#include "collbing/physics/world.h"

namespace collbing::app {

struct MissionCheck {
  bool complete = false;
  /// Blocks lying in building cells 0..k-1 in the right order (all A's, then B's, then C's),
  /// one per cell: the length of the finished part of the tower.
  int placed = 0;
  int total = 0;
  /// Building cells holding more than one block.
  int crowded_cells = 0;
  /// Why the mission is not complete (empty when it is).
  std::string missing;
};

/// Complete when every block lies, not held, in a building cell, one block per cell, in cells
/// 0..N-1, with every A below every B below every C.
MissionCheck checkMission(const physics::World& world);

}  // namespace collbing::app
