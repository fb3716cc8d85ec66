// The object construction application's plans (plans.cpp): Load-scenario (raises loadA/B/C(n)),
// Find-object-A/B/C (sweep the search area until they identify an unclaimed block of their
// type), Push-object-A/B/C (to the building, the B tower, the C tower) and Add-object-B/C (from
// the tower onto the building once the layers below are complete). They see the robot only
// through its capability interfaces; the building and the towers are its zone statuses kBuilding,
// kBTower and kCTower (vocabulary.h). Replace-object-A/B/C run the delivery plan of Push-object-A
// and Add-object-B/C for a placed block that was knocked out of its cell.
#pragma once

#include <optional>

#include "collbing/app/construction/vocabulary.h"
#include "collbing/plans/plan.h"
#include "collbing/plans/registry.h"

namespace collbing::construction {

/// What the construction plans ask of the robot's knowledge beyond plans::MissionKnowledge, from
/// the robot's own allocator (its goals: its plans' events and what it heard), never the world.
class ConstructionKnowledge : public plans::MissionKnowledge {
 public:
  /// The type of `block` when this robot believes it placed on the building: it knows at least
  /// one goal that delivers the block there (Push-object-A, Add-object-B/C, Replace-object-X)
  /// and every such goal it knows is achieved; nullopt otherwise. A delivery plan that sees such
  /// a block out of every building cell raises displacedX for it (a Replace-object-X goal).
  virtual std::optional<BlockType> placed(physics::BlockId block) const = 0;
};

/// The registry of the construction plans, one per leaf goal.
const plans::PlanRegistry& planRegistry();

}  // namespace collbing::construction
