// BlobFinder: tells the type of the object at a given position and marks wanted objects as
// identified, so that no other robot identifies them again.
#pragma once

#include <optional>

#include "collbing/capabilities/types.h"

namespace collbing::caps {

struct Identification {
  BlockId block;
  ObjectKind type;
  /// True only for the first identification of a block of the desired type (by any robot).
  bool newly_identified = false;
};

class BlobFinder {
 public:
  virtual ~BlobFinder() = default;
  /// Looks at the absolute `position` (m). When it lies within range() of the robot and a block
  /// centre lies within tolerance() of it, returns that block and its kind. If the kind equals
  /// `desired` and nobody has identified the block yet, marks it identified and reports
  /// newly_identified. Returns nullopt when out of range or nothing is there.
  virtual std::optional<Identification> identify(Vec2 position, ObjectKind desired) = 0;
  /// m
  virtual double range() const = 0;
  /// m
  virtual double tolerance() const = 0;
};

}  // namespace collbing::caps
