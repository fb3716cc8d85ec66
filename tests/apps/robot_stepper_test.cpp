// RobotStepper (apps/src/robot_stepper.h): on several threads, the ordered parts of the robots'
// work happen in robot order, and buffered reports are passed on in robot order.
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "robot_stepper.h"

using namespace collbing;
using namespace collbing::app::detail;

namespace {

/// Records the order of the plan starts passed on to it.
class OrderSink final : public ReportSink {
 public:
  void planStarted(const std::string& robot, const core::Task&) override { order.push_back(robot); }
  void planStopped(const std::string&, const core::Task&, std::string_view) override {}
  void blockEvent(const std::string&, std::string_view, physics::BlockId) override {}
  void goalEvent(const std::string&, const core::Task&, std::string_view,
                 const core::TaskParams&) override {}
  void goalEvents(const std::string&, const core::Task&, std::string_view, std::string_view, int,
                  int) override {}
  void send(const std::string&, physics::RobotId, SharedMessage) override {}
  void taskState(const core::AgentId&, const core::Task&, core::TaskState, core::TaskState,
                 core::Turn, std::string_view) override {}
  std::string holderOf(const core::AgentId&, const core::Task&, core::TaskState) const override {
    return {};
  }
  std::vector<std::string> order;
};

/// Robot i works longer the lower i is, so that on several threads later robots reach their
/// ordered part first unless they wait.
std::chrono::microseconds workOf(std::size_t i, std::size_t n) {
  return std::chrono::microseconds(50 * (n - i));
}

}  // namespace

TEST_CASE("on three threads the robots' ordered parts run in robot order, one at a time") {
  constexpr std::size_t kRobots = 24;
  RobotStepper stepper(3);
  OrderSink sink;
  std::vector<RobotChannel*> channels;
  for (std::size_t i = 0; i < kRobots; ++i) {
    channels.push_back(&stepper.join(sink));
  }
  std::vector<std::size_t> ordered;  // written only in the ordered parts
  for (int phase = 0; phase < 3; ++phase) {
    ordered.clear();
    stepper.run([&](std::size_t i) {
      std::this_thread::sleep_for(workOf(i, kRobots));
      channels[i]->awaitWorld();
      ordered.push_back(i);
    });
    std::vector<std::size_t> expected;
    for (std::size_t i = 0; i < kRobots; ++i) {
      expected.push_back(i);
    }
    CHECK(ordered == expected);
  }
}

TEST_CASE("on two threads reports are passed on after the phase in robot order") {
  constexpr std::size_t kRobots = 10;
  RobotStepper stepper(2);
  OrderSink sink;
  std::vector<RobotChannel*> channels;
  // Robot names outlive the phase (a channel keeps a reference, as to a Robot's own name).
  std::vector<std::string> names;
  std::vector<std::string> seconds;
  for (std::size_t i = 0; i < kRobots; ++i) {
    channels.push_back(&stepper.join(sink));
    std::string name = "r";
    name += std::to_string(i);
    names.push_back(name);
    name += 'b';
    seconds.push_back(name);
  }
  const core::Task task;
  stepper.run([&](std::size_t i) {
    std::this_thread::sleep_for(workOf(i, kRobots));
    channels[i]->planStarted(names[i], task);
    channels[i]->planStarted(seconds[i], task);
  });
  std::vector<std::string> expected;
  for (std::size_t i = 0; i < kRobots; ++i) {
    expected.push_back(names[i]);
    expected.push_back(seconds[i]);
  }
  CHECK(sink.order == expected);
}

TEST_CASE("outside a phase and on one thread a channel passes reports on at once") {
  RobotStepper stepper(1);
  OrderSink sink;
  RobotChannel& channel = stepper.join(sink);
  const core::Task task;
  channel.planStarted("a", task);
  CHECK(sink.order == std::vector<std::string>{"a"});
  stepper.run([&](std::size_t) {
    channel.planStarted("b", task);
    CHECK(sink.order.size() == 2);
  });
  CHECK(sink.order == std::vector<std::string>{"a", "b"});
}

TEST_CASE("on two threads near world accesses of robots within reach run in robot order") {
  // Robots in pairs 1 m apart, the pairs 100 m apart; reach 2 m: each robot's near access must
  // follow its pair's earlier robot's, whatever the threads' speeds.
  constexpr std::size_t kRobots = 16;
  RobotStepper stepper(2);
  OrderSink sink;
  std::vector<RobotChannel*> channels;
  std::vector<core::Vec2> positions;
  for (std::size_t i = 0; i < kRobots; ++i) {
    channels.push_back(&stepper.join(sink));
    channels.back()->reachesWithin(2.0);
    positions.push_back({100.0 * static_cast<double>(i / 2), static_cast<double>(i % 2)});
  }
  std::vector<std::atomic<int>> done(kRobots);
  std::vector<int> earlier_done(kRobots, -1);  // robot i's pair partner, seen by i's access
  stepper.run(
      [&](std::size_t i) {
        std::this_thread::sleep_for(workOf(i, kRobots));
        channels[i]->awaitWorldNear(positions[i], 0.1);
        if (i % 2 == 1) {
          earlier_done[i] = done[i - 1].load();
        }
        done[i].store(1);
      },
      true, positions);
  for (std::size_t i = 1; i < kRobots; i += 2) {
    INFO("robot " << i);
    CHECK(earlier_done[i] == 1);
  }
}

TEST_CASE("on two threads a near world access does not wait for earlier robots out of reach") {
  // Robot 0 (the caller's thread) finishes only once robot 1, 100 m away, has passed its near
  // access: robot 1 must not wait for it (or the phase would wait out the timeout).
  RobotStepper stepper(2);
  OrderSink sink;
  RobotChannel& a = stepper.join(sink);
  RobotChannel& b = stepper.join(sink);
  a.reachesWithin(2.0);
  b.reachesWithin(2.0);
  const std::vector<core::Vec2> positions{{0.0, 0.0}, {100.0, 0.0}};
  std::atomic<bool> passed{false};
  bool saw_pass = false;
  stepper.run(
      [&](std::size_t i) {
        if (i == 0) {
          const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
          while (!passed.load() && std::chrono::steady_clock::now() < until) {
            std::this_thread::yield();
          }
          saw_pass = passed.load();
        } else {
          b.awaitWorldNear(positions[1], 0.1);
          passed.store(true);
        }
      },
      true, positions);
  CHECK(saw_pass);
  (void)a;
}

TEST_CASE("without positions a near world access waits for every earlier robot") {
  RobotStepper stepper(2);
  OrderSink sink;
  RobotChannel& a = stepper.join(sink);
  RobotChannel& b = stepper.join(sink);
  b.reachesWithin(2.0);
  std::atomic<int> first_done{0};
  int seen = -1;
  stepper.run([&](std::size_t i) {
    if (i == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      first_done.store(1);
    } else {
      b.awaitWorldNear({100.0, 0.0}, 0.1);
      seen = first_done.load();
    }
  });
  CHECK(seen == 1);
  (void)a;
}
