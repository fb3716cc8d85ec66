// The colours of a frame. Block and robot colours come from the Okabe-Ito palette, which stays
// distinguishable for the common forms of colour blindness. Tests sample pixels against these.
#pragma once

#include <cstdint>

#include "collbing/render/scene.h"

namespace collbing::render {

/// An 8-bit RGBA colour (a = 255 is opaque).
struct Colour {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  std::uint8_t a = 255;
  constexpr bool operator==(const Colour&) const = default;
  /// The same colour with alpha `alpha`.
  constexpr Colour withAlpha(std::uint8_t alpha) const { return {r, g, b, alpha}; }
};

namespace palette {

/// Outside the walls, and the caption and legend bands.
inline constexpr Colour kBackground{255, 255, 255};
/// The arena floor.
inline constexpr Colour kFloor{236, 233, 224};
/// The walls around the floor.
inline constexpr Colour kWall{64, 64, 64};
/// Inside of a building-site or tower cell.
inline constexpr Colour kStructureFill{214, 208, 192};
/// Cell outlines and structure names.
inline constexpr Colour kStructureLine{90, 84, 72};
/// Block of type A (Okabe-Ito orange).
inline constexpr Colour kBlockA{230, 159, 0};
/// Block of type B (Okabe-Ito blue).
inline constexpr Colour kBlockB{0, 114, 178};
/// Block of type C (Okabe-Ito bluish green).
inline constexpr Colour kBlockC{0, 158, 115};
/// Block of any other type.
inline constexpr Colour kBlockUnknown{150, 150, 150};
/// Outline of a block nobody has identified yet.
inline constexpr Colour kBlockOutline{40, 40, 40};
/// Frame just outside an identified block (white, edged with kBlockOutline).
inline constexpr Colour kIdentifiedOutline{255, 255, 255};
/// Letter on a block.
inline constexpr Colour kBlockLetter{255, 255, 255};
/// Searcher robot (Okabe-Ito yellow).
inline constexpr Colour kSearcher{240, 228, 66};
/// AC agent robot (Okabe-Ito reddish purple).
inline constexpr Colour kACAgent{204, 121, 167};
/// B agent robot (Okabe-Ito sky blue).
inline constexpr Colour kBAgent{86, 180, 233};
/// A failed robot, whatever its kind.
inline constexpr Colour kFailedRobot{160, 160, 160};
/// Robot outline and heading tick.
inline constexpr Colour kRobotOutline{30, 30, 30};
/// A sonar ray (thin, translucent violet) and its hit point.
inline constexpr Colour kSonar{106, 90, 205, 110};
/// A message delivered this turn (faint line).
inline constexpr Colour kMessage{40, 40, 40, 90};
/// A message lost this turn (dashed).
inline constexpr Colour kLostMessage{213, 94, 0, 220};
/// Caption, legend and label text.
inline constexpr Colour kText{25, 25, 25};
/// Translucent plate behind robot labels so they read on any background.
inline constexpr Colour kLabelPlate{255, 255, 255, 190};

/// Fill colour of a block of `type` ('A', 'B', 'C'; anything else: kBlockUnknown).
constexpr Colour blockColour(char type) {
  switch (type) {
    case 'A':
      return kBlockA;
    case 'B':
      return kBlockB;
    case 'C':
      return kBlockC;
    default:
      return kBlockUnknown;
  }
}

/// Fill colour of a robot: by kind, or kFailedRobot when it failed.
constexpr Colour robotColour(RobotKind kind, bool failed) {
  if (failed) {
    return kFailedRobot;
  }
  switch (kind) {
    case RobotKind::Searcher:
      return kSearcher;
    case RobotKind::ACAgent:
      return kACAgent;
    case RobotKind::BAgent:
      return kBAgent;
  }
  return kFailedRobot;
}

}  // namespace palette
}  // namespace collbing::render
