#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "collbing/capabilities/radio.h"
#include "test_world_fixture.h"

using namespace collbing;
using namespace collbing::physics;
using TestRadio = caps::Radio<int>;

TEST_CASE("the radio delivers nothing in the turn a message is sent") {
  World world(caps::testing::smallEnvironment());
  const RobotId a = world.addRobot({1.0, 1.0});
  world.addRobot({2.0, 1.0});
  TestRadio radio(world, {}, 1);
  CHECK(radio.broadcast(a, 7));
  CHECK(radio.deliver().empty());
  CHECK(radio.pending() == 1);
  world.step();
  const auto got = radio.deliver();
  REQUIRE(got.size() == 1);
  CHECK(got[0].sender == a);
  CHECK(got[0].receiver == RobotId{1});
  CHECK(got[0].payload == 7);
  CHECK(radio.pending() == 0);
  CHECK(radio.deliver().empty());  // delivered once only
}

TEST_CASE("the radio delivers in send order to receivers in id order") {
  World world(caps::testing::smallEnvironment());
  const RobotId a = world.addRobot({1.0, 1.0});
  const RobotId b = world.addRobot({2.0, 1.0});
  world.addRobot({3.0, 1.0});
  TestRadio radio(world, {}, 1);
  radio.broadcast(b, 1);
  radio.broadcast(a, 2);
  world.step();
  std::vector<std::string> order;
  radio.deliver([&](RobotId to, RobotId from, const int& p) {
    order.push_back(std::to_string(p) + ":" + std::to_string(from.value) + ">" +
                    std::to_string(to.value));
  });
  CHECK(order == std::vector<std::string>{"1:1>0", "1:1>2", "2:0>1", "2:0>2"});
  CHECK(radio.sent() == 2);
  CHECK(radio.delivered() == 4);
}

TEST_CASE("the radio delivers nothing out of range") {
  World world(caps::testing::smallEnvironment());
  const RobotId a = world.addRobot({1.0, 1.0});
  world.addRobot({2.5, 1.0});  // 1.5 m away
  world.addRobot({8.0, 8.0});  // 9.9 m away
  TestRadio radio(world, {2.0, 0.0}, 1);
  radio.broadcast(a, 3);
  world.step();
  const auto got = radio.deliver();
  REQUIRE(got.size() == 1);
  CHECK(got[0].receiver == RobotId{1});
  CHECK(radio.outOfRange() == 1);
  CHECK(radio.lost() == 0);
}

TEST_CASE("the radio loses about the configured fraction of copies") {
  World world(caps::testing::smallEnvironment());
  const RobotId a = world.addRobot({1.0, 1.0});
  world.addRobot({2.0, 1.0});
  TestRadio radio(world, {0.0, 0.3}, 99);
  std::uint64_t observed_lost = 0;
  std::uint64_t observed = 0;
  radio.setObserver([&](RobotId, RobotId, const int&, bool lost) {
    ++observed;
    observed_lost += lost ? 1 : 0;
  });
  constexpr int kSends = 10000;
  for (int i = 0; i < kSends; ++i) {
    radio.broadcast(a, i);
  }
  world.step();
  const auto got = radio.deliver();
  CHECK(radio.sent() == kSends);
  CHECK(radio.delivered() + radio.lost() == kSends);
  CHECK(got.size() == radio.delivered());
  CHECK(observed == kSends);
  CHECK(observed_lost == radio.lost());
  const double fraction = static_cast<double>(radio.lost()) / kSends;
  CHECK(fraction > 0.28);
  CHECK(fraction < 0.32);
}

TEST_CASE("the radio repeats its losses with the same seed") {
  auto losses = [](std::uint64_t seed) {
    World world(caps::testing::smallEnvironment());
    const RobotId a = world.addRobot({1.0, 1.0});
    world.addRobot({2.0, 1.0});
    world.addRobot({3.0, 1.0});
    TestRadio radio(world, {0.0, 0.5}, seed);
    for (int i = 0; i < 200; ++i) {
      radio.broadcast(a, i);
    }
    world.step();
    std::vector<int> seen;
    for (const auto& m : radio.deliver()) {
      seen.push_back(m.payload * 10 + static_cast<int>(m.receiver.value));
    }
    return seen;
  };
  CHECK(losses(5) == losses(5));
  CHECK(losses(5) != losses(6));
}

TEST_CASE("a failed robot neither sends nor receives") {
  World world(caps::testing::smallEnvironment());
  const RobotId a = world.addRobot({1.0, 1.0});
  const RobotId b = world.addRobot({2.0, 1.0});
  const RobotId c = world.addRobot({3.0, 1.0});
  TestRadio radio(world, {}, 1);
  world.setFailed(a, true);
  CHECK_FALSE(radio.broadcast(a, 1));
  radio.broadcast(b, 2);
  world.setFailed(c, true);
  world.step();
  CHECK(radio.deliver().empty());
  CHECK(radio.sent() == 1);
}
