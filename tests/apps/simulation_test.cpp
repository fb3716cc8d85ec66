#include "collbing/app/simulation.h"

#include <doctest/doctest.h>

using namespace collbing;
using namespace collbing::app;

TEST_CASE("failure specs parse names, turns and recovery turns") {
  std::string error;
  auto a = parseFailure("ac1@300", &error);
  REQUIRE(a.has_value());
  CHECK(a->robot == "ac1");
  CHECK(a->turn == 300);
  CHECK_FALSE(a->recover.has_value());
  auto b = parseFailure("b2@100-250", &error);
  REQUIRE(b.has_value());
  CHECK(b->recover == 250);
  CHECK_FALSE(parseFailure("ac1", &error).has_value());
  CHECK(error.find("expected NAME@TURN") != std::string::npos);
  CHECK_FALSE(parseFailure("ac1@x", &error).has_value());
  CHECK_FALSE(parseFailure("ac1@300-200", &error).has_value());
  CHECK(error.find("after the failure turn") != std::string::npos);
}

TEST_CASE("a failure naming no agent of the scenario is found before the run") {
  const auto load = loadScenario({});
  REQUIRE(load.scenario.has_value());
  CHECK(Simulation::findUnknownRobot(*load.scenario, {{"ac1", 5, {}}}) == std::nullopt);
  CHECK(Simulation::findUnknownRobot(*load.scenario, {{"ac1", 5, {}}, {"zed", 9, {}}}) ==
        std::string("zed"));
}

TEST_CASE("a run cut short by the turn limit says so and counts what it did") {
  const auto load = loadScenario({});
  REQUIRE(load.scenario.has_value());
  RunOptions o;
  o.max_turns = 200;
  o.loss = 0.4;
  Simulation sim(*load.scenario, o);
  const RunSummary s = sim.run();
  CHECK_FALSE(s.completed);
  CHECK(s.turns == 200);
  CHECK(s.sim_seconds == doctest::Approx(20.0));
  CHECK(s.reason.find("did not complete within 200 turns") != std::string::npos);
  CHECK(s.messages_sent > 0);
  // Each message goes to 5 receivers; about 40% of the copies are lost.
  const double lost_fraction = static_cast<double>(s.messages_lost) / (5.0 * s.messages_sent);
  CHECK(lost_fraction == doctest::Approx(0.4).epsilon(0.1));
  CHECK(s.seed == 1);
}

TEST_CASE("failing robots are counted and a failed robot stops") {
  const auto load = loadScenario({});
  REQUIRE(load.scenario.has_value());
  RunOptions o;
  o.max_turns = 120;
  o.failures = {{"ac1", 50, {}}, {"b1", 60, 100}};
  Simulation sim(*load.scenario, o);
  physics::RobotId ac1{};
  for (const auto& r : sim.robots()) {
    if (r.name == "ac1") {
      ac1 = r.id;
    }
  }
  while (sim.turn() < 60) {
    sim.step();
  }
  const core::Vec2 at = sim.world().robotPosition(ac1);
  while (sim.step()) {
  }
  const auto s = sim.summary();
  CHECK(s.robots_failed == 2);
  CHECK(sim.world().robotPosition(ac1) == at);
  for (const auto& r : sim.robots()) {
    CHECK(r.failed == (r.name == "ac1"));  // b1 recovered at turn 100
  }
}

TEST_CASE("the default scenario builds the whole tower") {
  const auto load = loadScenario({});
  REQUIRE(load.scenario.has_value());
  Simulation sim(*load.scenario, RunOptions{});
  const RunSummary s = sim.run();
  CHECK(s.completed);
  CHECK(s.items_done == 7);
  CHECK(s.tasks_achieved >= 17);  // 7 finds, 7 pushes, 4 adds (some finds end with nothing left)
  CHECK(s.overlaps == 0);
}

TEST_CASE("under 75% message loss a robot carrying a block keeps it and every tower gets built") {
  // When Execution messages are lost, a robot that carries its block towards the building can
  // meet a rival standing where the block was found. The carrier's own cost counts from where
  // the block is now (in its prods), so the rival yields and the block is not dropped midway.
  const auto load = loadScenario({});
  REQUIRE(load.scenario.has_value());
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    RunOptions o;
    o.seed = seed;
    o.loss = 0.75;
    o.max_turns = 3000;
    Simulation sim(*load.scenario, o);
    const RunSummary s = sim.run();
    INFO("seed " << seed << ": " << s.turns << " turns");
    CHECK(s.completed);
  }
}

TEST_CASE("a pre-step hook that fails and recovers a robot gives the scheduled failure's run") {
  const auto load = loadScenario({});
  REQUIRE(load.scenario.has_value());
  RunOptions scheduled;
  scheduled.max_turns = 400;
  scheduled.failures = {{"b1", 100, 250}};
  const RunSummary expected = Simulation(*load.scenario, scheduled).run();

  RunOptions o;
  o.max_turns = 400;
  Simulation sim(*load.scenario, o);
  std::vector<std::string> calls;
  sim.addPreStep([&](Simulation& s) {
    if (s.turn() == 100) {
      calls.push_back(s.failRobot("b1") ? "failed" : "refused");
      calls.push_back(s.failRobot("b1") ? "failed again" : "refused");
      calls.push_back(s.failRobot("nobody") ? "failed nobody" : "refused");
    } else if (s.turn() == 250) {
      calls.push_back(s.recoverRobot("b1") ? "recovered" : "refused");
    }
  });
  int post = 0;
  core::Turn last_seen = -1;
  sim.addPostStep([&](Simulation& s) {
    ++post;
    last_seen = s.turn();
  });
  const RunSummary got = sim.run();
  CHECK(calls == std::vector<std::string>{"failed", "refused", "refused", "recovered"});
  CHECK(post == 400);
  CHECK(last_seen == 400);
  CHECK(got.robots_failed == 1);
  CHECK(got.trace_hash == expected.trace_hash);
  CHECK(got.world_hash == expected.world_hash);
}

TEST_CASE("a run is not judged impossible on the turn a scheduled recovery takes effect") {
  // Both robots with BProd are down from turn 60; b2 comes back at turn 900, a turn on which
  // the impossibility check runs (every 10 turns) before the recovery applies.
  const auto load = loadScenario({});
  REQUIRE(load.scenario.has_value());
  RunOptions o;
  o.allocator = "central";
  o.failures = {{"b1", 50, {}}, {"b2", 60, 900}};
  o.max_turns = 1000;
  const RunSummary s = Simulation(*load.scenario, o).run();
  CHECK(s.turns == 1000);
  CHECK(s.reason.rfind("the mission did not complete within 1000 turns", 0) == 0);
}

TEST_CASE("message copies are recorded only after recordDeliveries, one per other robot") {
  const auto load = loadScenario({});
  REQUIRE(load.scenario.has_value());
  RunOptions o;
  o.range = 0.0;  // unlimited: every other robot hears every message
  o.loss = 0.0;
  Simulation sim(*load.scenario, o);
  const auto others = static_cast<std::uint64_t>(load.scenario->agents.agents.size()) - 1;
  std::uint64_t sent = 0;       // messages sent up to the last step
  std::uint64_t last_turn = 0;  // ... of which in the last step
  for (int t = 0; t < 20; ++t) {
    REQUIRE(sim.step());
    CHECK(sim.deliveries().empty());
    last_turn = sim.summary().messages_sent - sent;
    sent += last_turn;
  }
  sim.recordDeliveries(true);
  std::uint64_t recorded = 0;
  for (int t = 0; t < 20; ++t) {
    REQUIRE(sim.step());
    // A step delivers the messages of the step before it, to every robot but the sender.
    CHECK(sim.deliveries().size() == last_turn * others);
    for (const auto& d : sim.deliveries()) {
      CHECK_FALSE(d.lost);
      CHECK(d.from.value != d.to.value);
    }
    recorded += sim.deliveries().size();
    last_turn = sim.summary().messages_sent - sent;
    sent += last_turn;
  }
  CHECK(recorded > 0);
  sim.recordDeliveries(false);
  REQUIRE(sim.step());
  CHECK(sim.deliveries().empty());
}
