#include "event_manager.h"
#include "id_index.h"

#include <doctest/doctest.h>

#include <functional>
#include <optional>
#include <string>
#include <string_view>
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

TEST_CASE("a postponed event runs where scheduling it again would have put it") {
  // The same events in two managers: one reschedules the comms timeout, the other postpones it.
  std::vector<std::string> ran_again, ran_postponed;
  EventManager again, postponed;
  for (auto* run : {&ran_again, &ran_postponed}) {
    EventManager& events = run == &ran_again ? again : postponed;
    events.schedule(5, EventType::kCommsTimeout, "r2", [run] { run->push_back("r2"); });
    events.schedule(8, EventType::kAward, "b", [run] { run->push_back("b"); });
  }
  again.schedule(8, EventType::kCommsTimeout, "r2", [&] { ran_again.push_back("r2"); });
  CHECK(postponed.postpone(8, EventType::kCommsTimeout, "r2"));
  for (auto* run : {&ran_again, &ran_postponed}) {
    EventManager& events = run == &ran_again ? again : postponed;
    events.schedule(8, EventType::kConfirmTimeout, "c", [run] { run->push_back("c"); });
  }
  CHECK(postponed.dueAt(EventType::kCommsTimeout, "r2") == 8);
  CHECK(postponed.runDue(5) == 0);
  CHECK(postponed.isScheduled(EventType::kCommsTimeout, "r2"));
  CHECK(again.runDue(8) == 3);
  CHECK(postponed.runDue(8) == 3);
  CHECK(ran_again == std::vector<std::string>{"b", "r2", "c"});
  CHECK(ran_postponed == ran_again);
  CHECK(postponed.size() == 0);
}

TEST_CASE("postponing to an earlier turn moves the event at once, and a cancel still holds") {
  EventManager events;
  std::vector<Turn> at;
  Turn now = 0;
  events.schedule(9, EventType::kCommsTimeout, "r2", [&] { at.push_back(now); });
  events.schedule(6, EventType::kCommsTimeout, "r3", [&] { at.push_back(-now); });
  CHECK(events.postpone(3, EventType::kCommsTimeout, "r2"));
  CHECK(events.postpone(12, EventType::kCommsTimeout, "r3"));
  CHECK(events.cancel(EventType::kCommsTimeout, "r3"));
  CHECK_FALSE(events.postpone(20, EventType::kCommsTimeout, "r3"));
  CHECK_FALSE(events.postpone(20, EventType::kAward, "r2"));
  for (now = 0; now <= 30; ++now) {
    events.runDue(now);
  }
  CHECK(at == std::vector<Turn>{3});
  CHECK(events.size() == 0);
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

TEST_CASE("scheduling with the key's hash replaces and orders events as scheduling without it") {
  const std::string key = "a-task-id-longer-than-the-short-string-buffer";
  const std::uint64_t h = idHash(key);
  EventManager plain;
  EventManager hashed;
  std::vector<int> ran_plain;
  std::vector<int> ran_hashed;
  plain.schedule(4, EventType::kExecutionTimeout, key, [&] { ran_plain.push_back(1); });
  hashed.schedule(4, EventType::kExecutionTimeout, key, h, [&] { ran_hashed.push_back(1); });
  plain.schedule(6, EventType::kAuctionTimeout, key, [&] { ran_plain.push_back(2); });
  hashed.schedule(6, EventType::kAuctionTimeout, key, [&] { ran_hashed.push_back(2); });
  // Rescheduled to the turn of the other event: the hashed one finds the plain one's entry.
  plain.schedule(6, EventType::kExecutionTimeout, key, [&] { ran_plain.push_back(3); });
  hashed.schedule(6, EventType::kExecutionTimeout, key, h, [&] { ran_hashed.push_back(3); });
  CHECK(plain.size() == 2);
  CHECK(hashed.size() == 2);
  CHECK(hashed.isScheduled(EventType::kExecutionTimeout, key));
  CHECK(hashed.dueAt(EventType::kExecutionTimeout, key) == std::optional<Turn>(6));
  plain.runDue(10);
  hashed.runDue(10);
  CHECK(ran_plain == std::vector<int>{2, 3});
  CHECK(ran_hashed == std::vector<int>{2, 3});
}

TEST_CASE("cancelling and postponing with the key's hash act on the event named by the key") {
  const std::string key = "a-task-id-longer-than-the-short-string-buffer";
  EventManager events;
  std::vector<int> ran;
  events.schedule(4, EventType::kExecutionTimeout, key, [&] { ran.push_back(1); });
  events.schedule(4, EventType::kAuctionTimeout, key, [&] { ran.push_back(2); });
  events.schedule(5, EventType::kCommsTimeout, "r1", [&] { ran.push_back(3); });
  CHECK(events.cancel(EventType::kExecutionTimeout, key, idHash(key)));
  CHECK_FALSE(events.cancel(EventType::kExecutionTimeout, key, idHash(key)));
  CHECK(events.postpone(7, EventType::kCommsTimeout, "r1", idHash("r1")));
  CHECK_FALSE(events.postpone(7, EventType::kCommsTimeout, "r2", idHash("r2")));
  CHECK(events.dueAt(EventType::kCommsTimeout, "r1") == std::optional<Turn>(7));
  CHECK(events.runDue(6) == 1);
  CHECK(ran == std::vector<int>{2});
  CHECK(events.runDue(7) == 1);
  CHECK(ran == std::vector<int>{2, 3});
}
