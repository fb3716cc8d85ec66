// The object construction application's vocabulary: its three block types A, B and C (object
// kinds 0, 1 and 2 of the physics world) and its three zones, the building site and the B and
// C towers (zones 0, 1 and 2). The physics world knows kinds and zones only as indices; this
// header, shared by the construction plans (plans/) and the construction application
// (apps/src/construction/), gives them their names.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "collbing/physics/environment.h"
#include "collbing/physics/ids.h"

namespace collbing::construction {

/// A construction block type: A, B or C. Converts to and from the world's physics::ObjectKind
/// (A is kind 0, B 1, C 2), so that a type compares with the kind a capability reports, and to
/// its index (for switch, ordering and arrays).
class BlockType {
 public:
  static const BlockType A;
  static const BlockType B;
  static const BlockType C;

  constexpr BlockType() = default;
  /// REQUIRES: kind.value < 3.
  constexpr BlockType(physics::ObjectKind kind) : value(kind.value) {}  // NOLINT: implicit
  constexpr operator physics::ObjectKind() const { return {value}; }    // NOLINT: implicit
  constexpr operator std::uint8_t() const { return value; }             // NOLINT: implicit

  std::uint8_t value = 0;  ///< Public so that BlockType may be a template argument.
};
inline constexpr BlockType BlockType::A{physics::ObjectKind{0}};
inline constexpr BlockType BlockType::B{physics::ObjectKind{1}};
inline constexpr BlockType BlockType::C{physics::ObjectKind{2}};

/// "A", "B" or "C".
constexpr std::string_view blockTypeName(BlockType type) {
  switch (type.value) {
    case 0:
      return "A";
    case 1:
      return "B";
    case 2:
      return "C";
    default:
      break;
  }
  return "?";
}

/// The block type called `name` ("A", "B", "C"; case-sensitive), or nullopt.
constexpr std::optional<BlockType> parseBlockType(std::string_view name) {
  if (name == "A") {
    return BlockType::A;
  }
  if (name == "B") {
    return BlockType::B;
  }
  if (name == "C") {
    return BlockType::C;
  }
  return std::nullopt;
}

/// The zones, in the order of the environment file's vocabulary.
inline constexpr physics::ZoneId kBuilding{0};
inline constexpr physics::ZoneId kBTower{1};
inline constexpr physics::ZoneId kCTower{2};

/// What the construction environment file calls its kinds (<block type="A|B|C">) and zones
/// (<building>, <bTower>, <cTower>, each required once). The building holds every block, the B
/// tower the B blocks, the C tower the C blocks (their default cell counts).
inline physics::EnvironmentVocabulary environmentVocabulary() {
  const physics::ObjectKind a = BlockType::A, b = BlockType::B, c = BlockType::C;
  return {{"A", "B", "C"}, {{"building", {a, b, c}}, {"bTower", {b}}, {"cTower", {c}}}};
}

}  // namespace collbing::construction
