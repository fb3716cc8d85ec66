// Identifiers and small value types shared by the simulator and everything that talks to it.
// Handles across modules are ids, never Box2D pointers; this header has no Box2D dependency.
#pragma once

#include <compare>
#include <cstdint>
#include <optional>
#include <string_view>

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

/// The three object types of the construction application.
enum class BlockType : std::uint8_t { A, B, C };

/// "A", "B" or "C".
constexpr std::string_view blockTypeName(BlockType type) {
  switch (type) {
    case BlockType::A:
      return "A";
    case BlockType::B:
      return "B";
    case BlockType::C:
      return "C";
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

/// What a ray (or anything else that touches the world) ran into.
enum class HitKind : std::uint8_t { None, Wall, Robot, Block };

/// The three structures of the construction application.
enum class StructureKind : std::uint8_t { Building, BTower, CTower };

}  // namespace collbing::physics
