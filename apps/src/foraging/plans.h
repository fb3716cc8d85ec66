// The foraging application's plans: Survey (raises loadFood(n) / loadOre(n)), Find-food and
// Find-ore (sweep a strip of the search area and raise foundX(object, x, y)), Carry-food and
// Carry-ore (fetch the item with the prod, carry it into the nest, let go). They see the robot
// only through its capability interfaces; the nest is zone status kNest (PlanCapabilities::zone).
#pragma once

#include <cstdint>
#include <vector>

#include "collbing/physics/ids.h"
#include "collbing/plans/plan.h"
#include "collbing/plans/registry.h"

namespace collbing::app::foraging {

inline constexpr physics::ObjectKind kFood{0};
inline constexpr physics::ObjectKind kOre{1};
inline constexpr physics::ZoneId kNest{0};

/// "Food" or "Ore": the suffix of the kind's goals and events (Find-food, foundFood).
const char* eventName(physics::ObjectKind kind);

/// What foraging's plans ask of the robot's knowledge beyond plans::MissionKnowledge, from the
/// robot's own allocator (its goals: its plans' events and what it heard), never the world.
class ForagingKnowledge : public plans::MissionKnowledge {
 public:
  struct Item {
    std::uint32_t object;
    physics::ObjectKind kind;
  };
  /// Items this robot believes delivered: every Carry goal it knows for the item is achieved
  /// (at least one), in ascending object order.
  virtual std::vector<Item> delivered() const = 0;
};

/// The registry of the foraging plans.
const plans::PlanRegistry& planRegistry();

}  // namespace collbing::app::foraging
