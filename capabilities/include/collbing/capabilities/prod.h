// Prod: grabs one block of an allowed kind with a rigid joint and drops it.
#pragma once

#include <optional>

#include "collbing/capabilities/types.h"

namespace collbing::caps {

class Prod {
 public:
  virtual ~Prod() = default;
  /// Whether this prod may hold blocks of `kind` (the application says which prod capability
  /// holds which kinds: CapabilityRegistry::addProd).
  virtual bool allows(ObjectKind kind) const = 0;
  /// Grabs the allowed, unheld block nearest to the robot whose edge is within reach() of the
  /// robot's edge. Returns it, or nullopt (nothing changes) when none qualifies, the robot
  /// already holds a block, or the robot is failed.
  virtual std::optional<BlockId> grab() = 0;
  /// Like grab(), but only the block whose centre is within 0.3 m of `position` (m) qualifies.
  virtual std::optional<BlockId> grabAt(Vec2 position) = 0;
  /// Releases the held block where it is; returns it (nullopt when nothing was held).
  virtual std::optional<BlockId> drop() = 0;
  virtual std::optional<BlockId> held() const = 0;
  /// Centre of the held block (m), so that plans can steer the block itself onto a cell.
  virtual std::optional<Vec2> heldBlockPosition() const = 0;
  /// Maximum gap between the robot's edge and a block's edge for grabbing, m.
  virtual double reach() const = 0;
};

}  // namespace collbing::caps
