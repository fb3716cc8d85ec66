#include "event_manager.h"

#include <doctest/doctest.h>

#include <vector>

using namespace collbing::core;
using namespace collbing::core::detail;

TEST_CASE("scheduled events run at their turn in scheduling order") {
  EventManager events;
  std::vector<int> ran;
  events.schedule(5, EventType::kAward, "b", [&] { ran.push_back(2); });
  events.schedule(3, EventType::kAward, "a", [&] { ran.push_back(1); });
  events.schedule(5, EventType::kConfirmTimeout, "b", [&] { ran.push_back(3); });
  CHECK(events.runDue(2) == 0);
  CHECK(events.runDue(3) == 1);
  CHECK(events.runDue(10) == 2);
  CHECK(ran == std::vector<int>{1, 2, 3});
  CHECK(events.size() == 0);
}

TEST_CASE("a cancelled event never runs and each type and key can be cancelled on its own") {
  EventManager events;
  int a = 0, b = 0;
  events.schedule(1, EventType::kAward, "t1", [&] { ++a; });
  events.schedule(1, EventType::kConfirmTimeout, "t1", [&] { ++b; });
  CHECK(events.cancel(EventType::kAward, "t1"));
  CHECK_FALSE(events.cancel(EventType::kAward, "t1"));
  events.runDue(1);
  CHECK(a == 0);
  CHECK(b == 1);
}

TEST_CASE("scheduling the same type and key again replaces the pending event") {
  EventManager events;
  int first = 0, second = 0;
  events.schedule(1, EventType::kCommsTimeout, "r2", [&] { ++first; });
  events.schedule(4, EventType::kCommsTimeout, "r2", [&] { ++second; });
  CHECK(events.dueAt(EventType::kCommsTimeout, "r2") == 4);
  events.runDue(10);
  CHECK(first == 0);
  CHECK(second == 1);
}

TEST_CASE("a cyclic event repeats every period until it is cancelled") {
  EventManager events;
  std::vector<Turn> at;
  Turn now = 0;
  events.scheduleCyclic(2, 3, EventType::kStatusCycle, "", [&] { at.push_back(now); });
  for (now = 0; now <= 12; ++now) {
    events.runDue(now);
  }
  CHECK(at == std::vector<Turn>{2, 5, 8, 11});
  CHECK(events.cancel(EventType::kStatusCycle, ""));
  for (; now <= 30; ++now) {
    events.runDue(now);
  }
  CHECK(at.size() == 4);
}

TEST_CASE("an event scheduled by a running event for the same turn runs in the same call") {
  EventManager events;
  int chained = 0;
  events.schedule(1, EventType::kAward, "x",
                  [&] { events.schedule(1, EventType::kConfirmTimeout, "x", [&] { ++chained; }); });
  CHECK(events.runDue(1) == 2);
  CHECK(chained == 1);
}
