#include <doctest/doctest.h>

#include "collbing/capabilities/simulated.h"
#include "test_world_fixture.h"

using namespace collbing;
using namespace collbing::physics;

TEST_CASE("moving toward a point arrives there and stops without overshooting") {
  World world(caps::testing::smallEnvironment());
  const RobotId r = world.addRobot({1.0, 1.0});
  auto move = caps::makeMovement(world, r);
  const Vec2 target{3.0, 3.0};
  double max_past = 0.0;
  for (int t = 0; t < 50; ++t) {
    move->moveToward(target, 0.8);
    world.step();
    // Never further along the line than the target.
    max_past = std::max(max_past, dot(world.robotPosition(r) - target, normalized({1.0, 1.0})));
  }
  CHECK(dist(world.robotPosition(r), target) < 0.02);
  CHECK(max_past < 0.02);
  CHECK(length(world.robotVelocity(r)) < 0.05);
}

TEST_CASE("movement speed is limited by the robot's maximum speed") {
  World world(caps::testing::smallEnvironment());
  const RobotId r = world.addRobot({1.0, 1.0});
  auto move = caps::makeMovement(world, r);
  CHECK(move->maxSpeed() == 1.0);
  move->moveToward({8.0, 1.0}, 5.0);
  world.step();
  CHECK(world.robotPosition(r).x == doctest::Approx(1.1).epsilon(0.01));
  move->stop();
  world.step();
  CHECK(world.robotPosition(r).x == doctest::Approx(1.1).epsilon(0.01));
}
