// The object construction application's plans (plans.cpp): Load-scenario (raises loadA/B/C(n)),
// Find-object-A/B/C (sweep the search area until they identify an unclaimed block of their
// type), Push-object-A/B/C (to the building, the B tower, the C tower) and Add-object-B/C (from
// the tower onto the building once the layers below are complete). They see the robot only
// through its capability interfaces; the building and the towers are its zone statuses kBuilding,
// kBTower and kCTower (vocabulary.h).
#pragma once

#include "collbing/plans/registry.h"

namespace collbing::construction {

/// The registry of the construction plans, one per leaf goal.
const plans::PlanRegistry& planRegistry();

}  // namespace collbing::construction
