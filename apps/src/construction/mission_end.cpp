#include "mission_end.h"

#include <cstdio>

#include "collbing/app/construction/vocabulary.h"

namespace collbing::app::detail {

namespace {

using construction::BlockType;

std::string fixed1(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

constexpr std::size_t kListed = 6;

}  // namespace

std::string describeStuck(const physics::World& world, int placed, unsigned types,
                          std::span<const RobotView> robots) {
  const auto& building = world.zone(construction::kBuilding);
  std::vector<std::string> blocks;
  bool need_ac = false, need_b = false;
  int not_placed = 0;
  for (const physics::BlockId b : world.blocks()) {
    const auto cell = world.holder(b) ? std::nullopt : building.cellOf(world.blockPosition(b));
    if (cell && *cell < placed) {
      continue;
    }
    ++not_placed;
    const BlockType t = world.objectKind(b);
    if ((types & (1u << static_cast<unsigned>(t))) == 0) {
      continue;
    }
    need_ac = need_ac || t != BlockType::B;
    need_b = need_b || t == BlockType::B;
    const auto p = world.blockPosition(b);
    blocks.push_back(std::string(construction::blockTypeName(t)) + " block " +
                     std::to_string(b.value) + " at (" + fixed1(p.x) + ", " + fixed1(p.y) + ")" +
                     (world.holder(b) ? " held" : "") + (world.identified(b) ? "" : " not found"));
  }
  std::vector<std::string> movers;
  for (const RobotView& r : robots) {
    if ((need_ac && r.ac_prod) || (need_b && r.b_prod)) {
      movers.push_back(r.name + " " + (r.failed ? "failed" : r.task.empty() ? "idle" : r.task));
    }
  }
  const auto list = [](const std::vector<std::string>& v) {
    std::string out;
    for (std::size_t i = 0; i < v.size() && i < kListed; ++i) {
      out += (i == 0 ? "" : ", ") + v[i];
    }
    if (v.size() > kListed) {
      out += " and " + std::to_string(v.size() - kListed) + " more";
    }
    return out;
  };
  std::string out = std::to_string(not_placed) + " of " + std::to_string(world.blockCount()) +
                    " blocks not in place";
  if (!blocks.empty()) {
    out += ": " + list(blocks);
  }
  out += "; robots that can move them: " + (movers.empty() ? std::string("none") : list(movers));
  return out;
}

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
    return someRobotCan(robots, schedule, world.turn(), capability);
  };
  const auto stuck = [&](unsigned types) { return describeStuck(world, robots, placed, types); };
  int unplaced[3] = {0, 0, 0};
  bool unidentified = false;
  const auto& building = world.zone(construction::kBuilding);
  for (auto b : world.blocks()) {
    if (!building.cellOf(world.blockPosition(b))) {
      ++unplaced[static_cast<int>(world.objectKind(b).value)];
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
      return std::string(construction::blockTypeName(world.objectKind(b))) + " block " +
             std::to_string(b.value) + " lies outside the arena. " + stuck(0b111);
    }
  }
  if (unidentified && !(can("BlobFinder") && can("Sonar"))) {
    return std::string("no living robot can find blocks (BlobFinder and Sonar)");
  }
  return std::nullopt;
}

}  // namespace collbing::app::detail
