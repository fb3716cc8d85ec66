#include <doctest/doctest.h>

#include <cmath>

#include "collbing/capabilities/simulated.h"
#include "test_world_fixture.h"

using namespace collbing;
using namespace collbing::physics;

TEST_CASE("location without noise reports the true pose") {
  World world(caps::testing::smallEnvironment());
  const RobotId r = world.addRobot({1.5, 2.5}, 0.7);
  auto loc = caps::makeLocation(world, r);
  CHECK(loc->position() == Vec2{1.5, 2.5});
  CHECK(loc->heading() == doctest::Approx(0.7));
}

TEST_CASE("location noise has the configured spread and repeats with the seed") {
  World world(caps::testing::smallEnvironment());
  const RobotId r = world.addRobot({2.0, 2.0});
  auto a = caps::makeLocation(world, r, 0.1, 0.0, 42);
  auto b = caps::makeLocation(world, r, 0.1, 0.0, 42);
  double sum = 0.0;
  double sum_sq = 0.0;
  constexpr int kSamples = 4000;
  for (int i = 0; i < kSamples; ++i) {
    const Vec2 p = a->position();
    CHECK(p == b->position());
    sum += p.x - 2.0;
    sum_sq += (p.x - 2.0) * (p.x - 2.0);
  }
  const double mean = sum / kSamples;
  const double sd = std::sqrt(sum_sq / kSamples - mean * mean);
  CHECK(std::abs(mean) < 0.01);
  CHECK(sd == doctest::Approx(0.1).epsilon(0.05));
}
