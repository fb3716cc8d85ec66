// Identifiers and small value types shared by the simulator and everything that talks to it.
// Handles across modules are ids, never Box2D pointers; this header has no Box2D dependency.
#pragma once

#include <compare>
#include <cstdint>

namespace collbing::physics {

/// A robot in a World: its index in creation order (0, 1, 2, ...).
struct RobotId {
  std::uint32_t value = 0;
  auto operator<=>(const RobotId&) const = default;
};

/// A block in a World: its index in creation order (0, 1, 2, ...).
struct BlockId {
  std::uint32_t value = 0;
  auto operator<=>(const BlockId&) const = default;
};

/// An object's kind: a small integer whose meaning (and name) the application gives, through
/// the environment file's vocabulary (EnvironmentVocabulary::kinds: kind i is kinds[i]).
struct ObjectKind {
  std::uint8_t value = 0;
  auto operator<=>(const ObjectKind&) const = default;
};

/// A zone of the environment (a named row of cells: a building site, a tower, a nest): its
/// index in EnvironmentDef::zones, the order of the vocabulary's zones.
struct ZoneId {
  std::uint32_t value = 0;
  auto operator<=>(const ZoneId&) const = default;
};

/// What a ray (or anything else that touches the world) ran into.
enum class HitKind : std::uint8_t { None, Wall, Robot, Block };

}  // namespace collbing::physics
