#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "collbing/physics/world.h"
#include "construction_env.h"

using namespace collbing::physics;
using collbing::construction::BlockType;

namespace {

/// 10 m x 10 m arena; A at (5,5), B at (7,5), C at (5,8). Building along y = 9 from x = 2.
EnvironmentDef testEnvironment() {
  EnvironmentDef env = withConstructionZones({});
  env.arena_width = 10.0;
  env.arena_height = 10.0;
  env.blocks = {{BlockType::A, {5.0, 5.0}, 0.0},
                {BlockType::B, {7.0, 5.0}, 0.0},
                {BlockType::C, {5.0, 8.0}, 0.0}};
  env.zone(collbing::construction::kBuilding) = {{2.0, 9.0}, {1.0, 0.0}, 0.5, 4, {0.0, -1.0}};
  env.zone(collbing::construction::kBTower) = {{7.0, 9.0}, {1.0, 0.0}, 0.5, 1, {0.0, -1.0}};
  env.zone(collbing::construction::kCTower) = {{8.5, 9.0}, {1.0, 0.0}, 0.5, 1, {0.0, -1.0}};
  return env;
}

/// Drives toward `target` without overshooting; returns the remaining distance.
double driveTo(World& world, RobotId robot, Vec2 target, int max_turns) {
  const double turn_seconds = world.environment().physics.turn_seconds;
  for (int t = 0; t < max_turns; ++t) {
    const Vec2 to = target - world.robotPosition(robot);
    const double d = length(to);
    if (d < 1e-3) {
      world.commandVelocity(robot, {});
    } else {
      world.commandVelocity(robot, to * (std::min(1.0, d / turn_seconds) / d));
    }
    world.step();
  }
  return dist(world.robotPosition(robot), target);
}

}  // namespace

TEST_CASE("a robot driven toward a point reaches it") {
  World world(testEnvironment());
  const RobotId r = world.addRobot({1.0, 1.0});
  CHECK(driveTo(world, r, {3.0, 2.5}, 40) < 0.02);
  CHECK(world.turn() == 40);
}

TEST_CASE("commanded velocities are clamped to the maximum speed") {
  World world(testEnvironment());
  const RobotId r = world.addRobot({1.0, 1.0});
  world.commandVelocity(r, {3.0, 4.0});
  CHECK(length(world.commandedVelocity(r)) == doctest::Approx(1.0));
  CHECK(world.robotHeading(r) == doctest::Approx(std::atan2(4.0, 3.0)));
  world.step();
  // 0.1 s at 1 m/s.
  CHECK(dist(world.robotPosition(r), {1.0, 1.0}) == doctest::Approx(0.1).epsilon(0.01));
}

TEST_CASE("a ray reports the distance to a wall and to a block and nothing beyond its range") {
  World world(testEnvironment());
  const RobotId r = world.addRobot({1.0, 1.0});
  const RayHit wall = world.castRay(world.robotPosition(r), {-1.0, 0.0}, 3.0, r);
  CHECK(wall.kind == HitKind::Wall);
  CHECK(wall.distance == doctest::Approx(1.0).epsilon(1e-4));
  CHECK(wall.point.x == doctest::Approx(0.0).epsilon(1e-4));

  const RayHit block = world.castRay({3.0, 5.0}, {1.0, 0.0}, 3.0);
  CHECK(block.kind == HitKind::Block);
  CHECK(block.id == 0);
  CHECK(block.distance == doctest::Approx(1.8).epsilon(1e-4));

  const RayHit robot = world.castRay({1.0, 3.0}, {0.0, -1.0}, 3.0);
  CHECK(robot.kind == HitKind::Robot);
  CHECK(robot.id == r.value);
  CHECK(robot.distance == doctest::Approx(1.75).epsilon(1e-4));

  const RayHit far = world.castRay({1.0, 5.0}, {1.0, 0.0}, 3.0);  // block edge is 3.8 m away
  CHECK(far.kind == HitKind::None);
  CHECK(far.distance == 3.0);
}

TEST_CASE("a grabbed block follows the robot and stays put when dropped") {
  World world(testEnvironment());
  const RobotId r = world.addRobot({4.5, 5.0});
  const BlockId a{0};
  CHECK(world.gap(r, a) == doctest::Approx(0.05));
  REQUIRE(world.grab(r, a, 0.35));
  CHECK(world.held(r) == a);
  CHECK(world.holder(a) == r);
  const Vec2 offset = world.blockPosition(a) - world.robotPosition(r);
  for (int t = 0; t < 20; ++t) {
    world.commandVelocity(r, {0.0, -1.0});
    world.step();
  }
  CHECK(world.blockPosition(a).y < 3.2);
  const Vec2 offset_after = world.blockPosition(a) - world.robotPosition(r);
  CHECK(dist(offset, offset_after) < 0.01);

  CHECK(world.release(r) == a);
  CHECK_FALSE(world.held(r).has_value());
  const Vec2 dropped = world.blockPosition(a);
  world.commandVelocity(r, {-1.0, 0.0});  // drive away from the block
  for (int t = 0; t < 20; ++t) {
    world.step();
  }
  CHECK(dist(world.blockPosition(a), dropped) < 0.005);
}

TEST_CASE("a grab fails out of reach or when the robot or the block is taken") {
  World world(testEnvironment());
  const RobotId near = world.addRobot({4.5, 5.0});
  const RobotId other = world.addRobot({5.0, 5.5});
  const RobotId far = world.addRobot({3.0, 5.0});
  CHECK_FALSE(world.grab(far, BlockId{0}, 0.35));
  REQUIRE(world.grab(near, BlockId{0}, 0.35));
  CHECK_FALSE(world.grab(other, BlockId{0}, 0.35));  // already held
  CHECK_FALSE(world.grab(near, BlockId{2}, 100.0));  // already holding one
  world.setFailed(other, true);
  CHECK_FALSE(world.grab(other, BlockId{2}, 100.0));  // failed robots cannot grab
}

TEST_CASE("a failed robot drops its block and stops moving") {
  World world(testEnvironment());
  const RobotId r = world.addRobot({4.5, 5.0});
  REQUIRE(world.grab(r, BlockId{0}, 0.35));
  world.commandVelocity(r, {0.0, -1.0});
  world.step();
  world.setFailed(r, true);
  CHECK(world.failed(r));
  CHECK_FALSE(world.held(r).has_value());
  CHECK_FALSE(world.holder(BlockId{0}).has_value());
  const Vec2 at = world.robotPosition(r);
  world.commandVelocity(r, {1.0, 0.0});  // ignored while failed
  for (int t = 0; t < 10; ++t) {
    world.step();
  }
  CHECK(dist(world.robotPosition(r), at) < 1e-3);
  world.setFailed(r, false);
  world.commandVelocity(r, {1.0, 0.0});
  world.step();
  CHECK(world.robotPosition(r).x > at.x + 0.05);
}

TEST_CASE("structure occupancy reports the unheld block whose centre is in each cell") {
  EnvironmentDef env = testEnvironment();
  env.blocks.push_back({BlockType::A, {2.05, 9.1}, 0.0});  // building cell 0
  env.blocks.push_back({BlockType::B, {3.0, 8.9}, 0.3});   // building cell 2
  env.blocks.push_back({BlockType::B, {7.0, 9.0}, 0.0});   // B tower cell 0
  World world(env);
  const auto cells = world.occupancy(collbing::construction::kBuilding);
  REQUIRE(cells.size() == 4);
  CHECK(cells[0] == BlockId{3});
  CHECK_FALSE(cells[1].has_value());
  CHECK(cells[2] == BlockId{4});
  CHECK_FALSE(cells[3].has_value());
  CHECK(world.cellOccupant(collbing::construction::kBTower, 0) == BlockId{5});
  CHECK_FALSE(world.cellOccupant(collbing::construction::kCTower, 0).has_value());
  CHECK_FALSE(world.cellOccupant(collbing::construction::kBuilding, 4).has_value());
  CHECK_FALSE(world.cellOccupant(collbing::construction::kBuilding, -1).has_value());

  // A held block is no longer part of the structure.
  const RobotId r = world.addRobot({2.05, 8.6});
  REQUIRE(world.grab(r, BlockId{3}, 0.35));
  CHECK_FALSE(world.cellOccupant(collbing::construction::kBuilding, 0).has_value());
}

TEST_CASE("block lookup by position finds the nearest block within the tolerance") {
  World world(testEnvironment());
  CHECK(world.blockAt({5.2, 5.1}, 0.3) == BlockId{0});
  CHECK(world.blockAt({6.8, 5.0}, 0.3) == BlockId{1});
  CHECK_FALSE(world.blockAt({6.0, 5.0}, 0.3).has_value());
  CHECK(world.objectKind(BlockId{2}) == BlockType::C);
}

TEST_CASE("block lookup gives the same block before and after steps, ties to the higher id") {
  EnvironmentDef env = testEnvironment();
  env.blocks.clear();
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      env.blocks.push_back({BlockType::A, {2.0 + i, 1.5 + j}, 0.0});
    }
  }
  World world(env);
  // The nearest block within the tolerance by walking every block (equal distances: last id).
  const auto walk = [&](Vec2 p, double tolerance) {
    std::optional<BlockId> best;
    double best_d = tolerance;
    for (std::uint32_t i = 0; i < env.blocks.size(); ++i) {
      const double d = dist(p, world.blockPosition(BlockId{i}));
      if (d <= best_d) {
        best = BlockId{i};
        best_d = d;
      }
    }
    return best;
  };
  const auto compare = [&] {
    int found = 0;
    for (double x = 1.0; x <= 8.0; x += 0.25) {
      for (double y = 0.5; y <= 7.5; y += 0.25) {
        for (double tolerance : {0.3, 0.5, 0.75}) {
          const auto expected = walk({x, y}, tolerance);
          INFO("at (" << x << ", " << y << ") within " << tolerance);
          CHECK(world.blockAt({x, y}, tolerance) == expected);
          found += expected ? 1 : 0;
        }
      }
    }
    return found;
  };
  CHECK(compare() > 100);
  // Midway between two blocks both are 0.5 m away: the higher id wins.
  CHECK(world.blockAt({2.5, 1.5}, 0.5) == BlockId{6});
  world.addRobot({1.0, 1.0});
  for (int t = 0; t < 3; ++t) {
    world.step();
  }
  CHECK(compare() > 100);
}

namespace {

std::uint64_t runScenario(const EnvironmentDef& env) {
  World world(env);
  const RobotId a = world.addRobot({1.0, 5.0});
  const RobotId b = world.addRobot({9.0, 5.2});
  for (int t = 0; t < 80; ++t) {
    world.commandVelocity(a, {1.0, 0.05});
    world.commandVelocity(b, {-1.0, 0.0});
    world.step();
  }
  return world.stateHash();
}

EnvironmentDef randomEnvironment(std::uint64_t seed) {
  const char* xml = R"(<environment>
  <arena width="10" height="10"/>
  <blocks><random type="A" count="3"/><random type="B" count="2"/></blocks>
  <searchArea x="1" y="1" width="8" height="7"/>
  <building x="1" y="9.5"/><bTower x="5" y="9.5"/><cTower x="8" y="9.5"/>
</environment>)";
  const EnvironmentLoad load = parseEnvironment(xml, "random.xml", seed);
  REQUIRE(load.environment.has_value());
  return *load.environment;
}

}  // namespace

TEST_CASE("the same environment and commands give the same state hash") {
  const std::uint64_t first = runScenario(testEnvironment());
  CHECK(first == runScenario(testEnvironment()));
  CHECK(runScenario(randomEnvironment(5)) == runScenario(randomEnvironment(5)));
}

TEST_CASE("a different placement seed gives a different state hash") {
  CHECK(runScenario(randomEnvironment(5)) != runScenario(randomEnvironment(6)));
}

TEST_CASE("the state hash changes when the world moves") {
  World world(testEnvironment());
  const RobotId r = world.addRobot({1.0, 1.0});
  const std::uint64_t before = world.stateHash();
  world.commandVelocity(r, {1.0, 0.0});
  world.step();
  CHECK(world.stateHash() != before);
}

TEST_CASE("a pushed block slides to a stop on the floor once the robot stops") {
  World world(testEnvironment());
  const RobotId r = world.addRobot({4.0, 5.0});
  for (int t = 0; t < 15; ++t) {  // drive into block A at (5,5) and push it east
    world.commandVelocity(r, {1.0, 0.0});
    world.step();
  }
  const double pushed_to = world.blockPosition(BlockId{0}).x;
  CHECK(pushed_to > 5.2);
  world.commandVelocity(r, {});
  for (int t = 0; t < 20; ++t) {
    world.step();
  }
  const double stopped_at = world.blockPosition(BlockId{0}).x;
  // Coulomb friction mu = 0.6 stops a 1 m/s block within v^2/(2 mu g) = 0.085 m.
  CHECK(stopped_at - pushed_to < 0.09);
  world.step();
  CHECK(world.blockPosition(BlockId{0}).x == doctest::Approx(stopped_at).epsilon(1e-6));
}

TEST_CASE("an obstacle stops a robot and a ray like a wall") {
  EnvironmentDef env = testEnvironment();
  env.obstacles = {{{2.0, 0.0}, {3.0, 2.0}}};
  World world(env);
  const RobotId r = world.addRobot({1.0, 1.0});
  const RayHit hit = world.castRay(world.robotPosition(r), {1.0, 0.0}, 3.0, r);
  CHECK(hit.kind == HitKind::Wall);
  CHECK(hit.distance == doctest::Approx(1.0).epsilon(1e-4));
  driveTo(world, r, {4.0, 1.0}, 60);
  // The robot's edge rests against the box's west face.
  CHECK(world.robotPosition(r).x == doctest::Approx(2.0 - env.robots.radius).epsilon(0.01));
}
