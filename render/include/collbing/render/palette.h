// The colours of a frame. The Okabe-Ito palette (kOrange ... kVermillion) stays distinguishable
// for the common forms of colour blindness; applications pick their kinds' and agent types'
// colours from it (SceneDescription). Tests sample pixels against these.
#pragma once

#include <cstdint>

#include "collbing/render/scene.h"

namespace collbing::render {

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
/// Okabe-Ito orange, blue, bluish green, yellow, reddish purple, sky blue.
inline constexpr Colour kOrange{230, 159, 0};
inline constexpr Colour kBlue{0, 114, 178};
inline constexpr Colour kBluishGreen{0, 158, 115};
inline constexpr Colour kYellow{240, 228, 66};
inline constexpr Colour kReddishPurple{204, 121, 167};
inline constexpr Colour kSkyBlue{86, 180, 233};
/// An object of a kind the scene's description does not name.
inline constexpr Colour kBlockUnknown{150, 150, 150};
/// Outline of a block nobody has identified yet.
inline constexpr Colour kBlockOutline{40, 40, 40};
/// Frame just outside an identified block (white, edged with kBlockOutline).
inline constexpr Colour kIdentifiedOutline{255, 255, 255};
/// Letter on a block.
inline constexpr Colour kBlockLetter{255, 255, 255};
/// A robot of an agent type the scene's description does not name.
inline constexpr Colour kRobotUnknown{200, 200, 200};
/// A failed robot, whatever its type.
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

/// Fill colour of an object of `kind` in `d` (kBlockUnknown for a kind it does not name).
inline Colour kindColour(const SceneDescription& d, std::uint8_t kind) {
  return kind < d.kinds.size() ? d.kinds[kind].colour : kBlockUnknown;
}

/// Fill colour of a robot of agent type `type` in `d`, or kFailedRobot when it failed.
inline Colour robotColour(const SceneDescription& d, std::uint8_t type, bool failed) {
  if (failed) {
    return kFailedRobot;
  }
  return type < d.agent_types.size() ? d.agent_types[type].colour : kRobotUnknown;
}

}  // namespace palette
}  // namespace collbing::render
