// Small scenes shared by the render tests.
#pragma once

#include "collbing/render/palette.h"
#include "collbing/render/scene.h"
#include "scene_description.h"

namespace collbing::render::testing {

/// The construction application's legend (its Appearance): three kinds (A orange, B blue, C
/// bluish green) and three agent types (searcher yellow, AC reddish purple, B sky blue).
inline SceneDescription testDescription() {
  return app::describeApplication("construction");
}

/// A 6 x 4 m arena with a building row along the top, one block of each type and two robots
/// (a searcher and a failed AC agent), big enough in a 400 x 400 frame to sample inside shapes.
inline Scene smallScene() {
  Scene s;
  s.arena_width = 6.0;
  s.arena_height = 4.0;
  s.wall_thickness = 0.3;
  SceneStructure building;
  building.name = "Building site";
  building.def.origin = {1.5, 3.3};
  building.def.direction = {1.0, 0.0};
  building.def.cell_size = 0.5;
  building.def.cell_count = 4;
  building.def.approach_normal = {0.0, -1.0};
  s.structures.push_back(building);
  s.blocks.push_back({{1.5, 1.2}, 0.0, 0.6, 0, false, false});
  s.blocks.push_back({{3.0, 1.2}, 0.3, 0.6, 1, true, false});
  s.blocks.push_back({{4.5, 1.2}, 0.0, 0.6, 2, false, false});
  SceneRobot searcher;
  searcher.name = "s1";
  searcher.type = 0;
  searcher.position = {2.0, 2.3};
  searcher.heading = 0.0;
  searcher.radius = 0.3;
  searcher.task = "Search";
  s.robots.push_back(searcher);
  SceneRobot broken;
  broken.name = "ac2";
  broken.type = 1;
  broken.position = {4.5, 2.3};
  broken.heading = 1.0;
  broken.radius = 0.3;
  broken.failed = true;
  s.robots.push_back(broken);
  s.messages.push_back({searcher.position, broken.position, false});
  s.caption = {120, 12.0, 1, 0, 3};
  s.description = testDescription();
  return s;
}

}  // namespace collbing::render::testing
