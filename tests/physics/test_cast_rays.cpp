// World::castRays against World::castRay: the same hits, bit for bit, in crowded and empty
// scenes, before the first step (no grid yet), while a block is held and after robots move.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "collbing/base/random.h"
#include "collbing/physics/world.h"
#include "construction_env.h"

using namespace collbing::physics;
using collbing::construction::BlockType;

namespace {

/// 12 m x 12 m, 40 blocks and 60 robots (radius 0.25) at random places, some overlapping.
World crowdedWorld(std::uint64_t seed) {
  collbing::base::Rng rng(seed);
  EnvironmentDef env;
  env.arena_width = 12.0;
  env.arena_height = 12.0;
  for (int i = 0; i < 40; ++i) {
    env.blocks.push_back({ObjectKind{static_cast<std::uint8_t>(i % 3)},
                          {rng.uniform(0.5, 11.5), rng.uniform(0.5, 11.5)},
                          rng.uniform(-3.0, 3.0)});
  }
  World world(env);
  for (int i = 0; i < 60; ++i) {
    world.addRobot({rng.uniform(0.3, 11.7), rng.uniform(0.3, 11.7)}, rng.uniform(-3.0, 3.0));
  }
  return world;
}

std::vector<Vec2> fan(int rays, double heading, double length) {
  std::vector<Vec2> out;
  for (int i = 0; i < rays; ++i) {
    out.push_back(unitAt(heading + 2.0 * std::numbers::pi * i / rays) * length);
  }
  return out;
}

/// Checks every robot's fan against one castRay per ray; returns the number of hits seen.
int compareAll(const World& world, int rays, double start, double range) {
  int hits = 0;
  std::vector<RayHit> batch(static_cast<std::size_t>(rays));
  for (const RobotId id : world.robots()) {
    const std::vector<Vec2> dirs = fan(rays, 0.1 * id.value, 1.0 + 0.01 * (id.value % 7));
    const std::size_t n = world.castRays(id, dirs, start, range, batch);
    std::size_t counted = 0;
    for (std::size_t k = 0; k < dirs.size(); ++k) {
      const Vec2 from = world.robotPosition(id) + dirs[k] * start;
      const RayHit one = world.castRay(from, dirs[k], range, id);
      CHECK(batch[k].kind == one.kind);
      CHECK(batch[k].id == one.id);
      // Bit for bit: compare the raw doubles.
      CHECK(batch[k].distance == one.distance);
      CHECK(batch[k].point.x == one.point.x);
      CHECK(batch[k].point.y == one.point.y);
      counted += batch[k].kind != HitKind::None ? 1 : 0;
    }
    CHECK(n == counted);
    hits += static_cast<int>(counted);
  }
  return hits;
}

}  // namespace

TEST_CASE("castRays matches castRay before the first step and after robots move") {
  World world = crowdedWorld(7);
  // Short rays from the robot's edge (a proximity ring), and long rays from the centre (sonar).
  CHECK(compareAll(world, 24, 0.25, 0.1) > 0);
  CHECK(compareAll(world, 16, 0.0, 3.0) > 0);
  collbing::base::Rng rng(3);
  for (const RobotId id : world.robots()) {
    world.commandVelocity(id, unitAt(rng.uniform(-3.0, 3.0)));
  }
  for (int t = 0; t < 20; ++t) {
    world.step();
    if (t % 5 == 4) {
      CHECK(compareAll(world, 24, 0.25, 0.1) > 0);
      CHECK(compareAll(world, 16, 0.0, 3.0) > 0);
      CHECK(compareAll(world, 8, 0.1, 0.6) > 0);
    }
  }
}

TEST_CASE("castRays skips the caster and the block it holds, and sees robots added late") {
  EnvironmentDef env;
  env.arena_width = 10.0;
  env.arena_height = 10.0;
  env.blocks = {{BlockType::A, {5.0, 5.6}, 0.0}, {BlockType::B, {5.0, 7.0}, 0.0}};
  World world(env);
  const RobotId r = world.addRobot({5.0, 5.0});
  REQUIRE(world.grab(r, BlockId{0}, 0.35));
  world.step();
  std::vector<RayHit> out(1);
  const std::vector<Vec2> up{{0.0, 1.0}};
  REQUIRE(world.castRays(r, up, 0.0, 3.0, out) == 1);
  CHECK(out[0].kind == HitKind::Block);
  CHECK(out[0].id == 1);  // the held block 0 is not seen
  // A robot added after the last step is seen at once.
  world.addRobot({5.0, 6.3});
  REQUIRE(world.castRays(r, up, 0.0, 3.0, out) == 1);
  CHECK(out[0].kind == HitKind::Robot);
  CHECK(out[0].id == 1);
  compareAll(world, 32, 0.0, 4.0);
}

TEST_CASE("castRays reports misses at the ray's end and hits nothing in an empty arena") {
  EnvironmentDef env;
  env.arena_width = 40.0;
  env.arena_height = 40.0;
  World world(env);
  const RobotId r = world.addRobot({20.0, 20.0});
  world.step();
  std::vector<RayHit> out(24);
  const std::vector<Vec2> dirs = fan(24, 0.3, 1.0);
  CHECK(world.castRays(r, dirs, 0.25, 0.1, out) == 0);
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    CHECK(out[k].kind == HitKind::None);
    CHECK(out[k].distance == 0.1);
  }
  CHECK(compareAll(world, 24, 0.25, 0.1) == 0);
  // Long rays reach the walls.
  CHECK(compareAll(world, 24, 0.0, 30.0) == 24);
}

TEST_CASE("castRays matches castRay in a crowd of more bodies than it tests one by one") {
  // 200 robots packed into 5 m x 5 m: the candidate list overflows and castRays falls back to
  // the broad phase's ray casts.
  EnvironmentDef env;
  env.arena_width = 5.0;
  env.arena_height = 5.0;
  env.robots.radius = 0.1;
  World world(env);
  for (int y = 0; y < 14; ++y) {
    for (int x = 0; x < 14; ++x) {
      world.addRobot({0.2 + 0.33 * x, 0.2 + 0.33 * y});
    }
  }
  world.step();
  CHECK(compareAll(world, 16, 0.0, 3.0) > 0);
  CHECK(compareAll(world, 24, 0.1, 0.1) > 0);
}
