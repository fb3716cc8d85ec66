// The radio's delivery (position snapshot, and the grid when a range is set) against a plain
// reference: every robot tested for every message, as the radio did before the grid. Same
// copies in the same order, same losses, same counters.
#include <doctest/doctest.h>

#include <cmath>
#include <tuple>
#include <vector>

#include "collbing/capabilities/radio.h"
#include "collbing/core/random.h"

using namespace collbing;
using namespace collbing::physics;

namespace {

using Copy =
    std::tuple<std::uint32_t, std::uint32_t, int, bool>;  // receiver, sender, payload, lost

struct Sent {
  RobotId sender;
  Vec2 from;
  int payload = 0;
};

/// The reference: receivers in id order, a loss draw per in-range live receiver.
struct Reference {
  std::vector<Copy> copies;
  std::uint64_t out_of_range = 0;
  std::uint64_t lost = 0;
  void deliver(const World& world, const std::vector<Sent>& sent, double range, double loss,
               core::Rng& rng) {
    for (const Sent& m : sent) {
      for (std::uint32_t i = 0; i < world.robotCount(); ++i) {
        const RobotId r{i};
        if (r == m.sender || world.failed(r)) {
          continue;
        }
        if (range > 0.0 && dist(world.robotPosition(r), m.from) > range) {
          ++out_of_range;
          continue;
        }
        const bool l = loss > 0.0 && rng.chance(loss);
        lost += l ? 1 : 0;
        copies.emplace_back(i, m.sender.value, m.payload, l);
      }
    }
  }
};

void compare(int robots, double side, double range, double loss, std::uint64_t seed) {
  INFO("robots " << robots << " range " << range << " loss " << loss);
  EnvironmentDef env;
  env.arena_width = side;
  env.arena_height = side;
  env.robots.radius = 0.1;
  World world(env);
  core::Rng rng(seed);
  for (int i = 0; i < robots; ++i) {
    world.addRobot({rng.uniform(0.2, side - 0.2), rng.uniform(0.2, side - 0.2)});
  }
  caps::Radio<int> radio(world, {range, loss}, seed);
  core::Rng reference_rng(core::Rng::deriveSeed(seed, "radio"));
  Reference ref;
  std::vector<Copy> got;
  radio.setObserver([&](RobotId from, RobotId to, const int& p, bool lost) {
    got.emplace_back(to.value, from.value, p, lost);
  });
  int payload = 0;
  for (int turn = 0; turn < 6; ++turn) {
    // Some robots fail or recover, some move.
    for (int k = 0; k < robots / 10 + 1; ++k) {
      const RobotId r{static_cast<std::uint32_t>(rng.below(static_cast<std::uint64_t>(robots)))};
      world.setFailed(r, !world.failed(r));
    }
    for (const RobotId r : world.robots()) {
      world.commandVelocity(r, unitAt(rng.uniform(-3.0, 3.0)));
    }
    std::vector<Sent> sent;
    for (int k = 0; k < 20; ++k) {
      const RobotId s{static_cast<std::uint32_t>(rng.below(static_cast<std::uint64_t>(robots)))};
      if (radio.broadcast(s, payload)) {
        sent.push_back({s, world.robotPosition(s), payload});
      }
      ++payload;
    }
    world.step();
    ref.deliver(world, sent, range, loss, reference_rng);
    std::vector<Copy> received;
    radio.deliver([&](RobotId to, RobotId from, const int& p) {
      received.emplace_back(to.value, from.value, p, false);
    });
    std::vector<Copy> kept;
    for (const Copy& c : ref.copies) {
      if (!std::get<3>(c)) {
        kept.push_back(c);
      }
    }
    CHECK(got == ref.copies);
    CHECK(received == kept);
    ref.copies.clear();
    got.clear();
  }
  CHECK(radio.outOfRange() == ref.out_of_range);
  CHECK(radio.lost() == ref.lost);
}

}  // namespace

TEST_CASE("radio delivery with a range matches testing every robot for every message") {
  compare(2, 10.0, 3.0, 0.0, 1);
  compare(30, 10.0, 3.0, 0.2, 2);
  compare(300, 40.0, 3.0, 0.1, 3);   // the grid: a small window of many cells
  compare(300, 40.0, 25.0, 0.1, 4);  // the window covers most of the floor
  compare(200, 30.0, 0.5, 0.0, 5);   // a range shorter than the spacing
}

TEST_CASE("radio delivery without a range matches testing every robot for every message") {
  compare(50, 20.0, 0.0, 0.3, 6);
  compare(1, 5.0, 0.0, 0.0, 7);
}
