// Value types shared by the capability interfaces. Box2D-free: plans include only these headers.
#pragma once

#include "collbing/core/types.h"
#include "collbing/physics/ids.h"

namespace collbing::caps {

using core::Vec2;
using physics::BlockId;
using physics::HitKind;
using physics::ObjectKind;
using physics::RobotId;
using physics::ZoneId;

}  // namespace collbing::caps
