#include "mission_end.h"

#include "run_limits.h"

namespace collbing::app::detail {

std::string describeStuck(const physics::World& world,
                          const std::vector<std::unique_ptr<Robot>>& robots, int placed,
                          unsigned types) {
  std::vector<RobotView> views;
  for (const auto& r : robots) {
    views.push_back({r->name(), r->def().has("ACProd"), r->def().has("BProd"), r->failed(),
                     r->executing() ? r->executing()->kind : std::string()});
  }
  return describeStuck(world, placed, types, views);
}

std::optional<std::string> whyImpossible(const physics::World& world,
                                         const std::vector<std::unique_ptr<Robot>>& robots,
                                         const FailureSchedule& schedule, int placed) {
  const auto can = [&](const char* capability) {
    for (const auto& r : robots) {
      if (r->def().has(capability) &&
          (!r->failed() || schedule.recoversFrom(r->name(), world.turn()))) {
        return true;
      }
    }
    return false;
  };
  const auto stuck = [&](unsigned types) { return describeStuck(world, robots, placed, types); };
  int unplaced[3] = {0, 0, 0};
  bool unidentified = false;
  const auto& building = world.structure(physics::StructureKind::Building);
  for (auto b : world.blocks()) {
    if (!building.cellOf(world.blockPosition(b))) {
      ++unplaced[static_cast<int>(world.blockType(b))];
    }
    unidentified = unidentified || !world.identified(b);
  }
  if ((unplaced[0] + unplaced[2]) > 0 && !can("ACProd")) {
    return "no living robot can push A or C blocks (none has ACProd). " + stuck(0b101);
  }
  if (unplaced[1] > 0 && !can("BProd")) {
    return "B blocks cannot be pushed: no living robot has BProd. " + stuck(0b010);
  }
  for (auto b : world.blocks()) {
    const auto p = world.blockPosition(b);
    if (p.x < 0.0 || p.y < 0.0 || p.x > world.environment().arena_width ||
        p.y > world.environment().arena_height) {
      return std::string(physics::blockTypeName(world.blockType(b))) + " block " +
             std::to_string(b.value) + " lies outside the arena. " + stuck(0b111);
    }
  }
  if (unidentified && !(can("BlobFinder") && can("Sonar"))) {
    return std::string("no living robot can find blocks (BlobFinder and Sonar)");
  }
  return std::nullopt;
}

}  // namespace collbing::app::detail
