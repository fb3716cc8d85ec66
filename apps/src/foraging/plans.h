// The foraging application's plans: Survey (raises loadFood(n) / loadOre(n)), Find-food and
// Find-ore (sweep a strip of the search area and raise foundX(object, x, y)), Carry-food and
// Carry-ore (fetch the item with the prod, carry it into the nest, let go). They see the robot
// only through its capability interfaces; the nest is zone status kNest (PlanCapabilities::zone).
#pragma once

#include "collbing/physics/ids.h"
#include "collbing/plans/registry.h"

namespace collbing::app::foraging {

inline constexpr physics::ObjectKind kFood{0};
inline constexpr physics::ObjectKind kOre{1};
inline constexpr physics::ZoneId kNest{0};

/// "Food" or "Ore": the suffix of the kind's goals and events (Find-food, foundFood).
const char* eventName(physics::ObjectKind kind);

/// The registry of the foraging plans.
const plans::PlanRegistry& planRegistry();

}  // namespace collbing::app::foraging
