// Three DEMiR-CF instances on an in-memory bus allocate three tasks among themselves by
// auction; each prints which task it executes and when it has achieved it. Uses only the
// installed collbing package (collbing::demircf).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "collbing/core/demircf.h"

using namespace collbing::core;

/// The radio: a message sent in turn t reaches every other robot in turn t + 1.
struct Bus {
  std::vector<Message> sending, delivering;
};

struct Output : MessageOutput {
  Bus* bus = nullptr;
  void broadcast(Message message) override { bus->sending.push_back(std::move(message)); }
};

struct TurnClock : Clock {
  Turn turn = 0;
  Turn now() const override { return turn; }
};

/// Distance (m) from the robot to the task's (x, y) parameters.
struct DistanceCost : CostFunction {
  double getCost(const Task& task, const CostContext& c) const override {
    const Vec2 at{std::stod(task.params.at("x")), std::stod(task.params.at("y"))};
    return distance(c.location, at);
  }
};

/// The execution side: a task takes 20 turns.
struct Robot : Agent {
  std::string name;
  const TurnClock* clock = nullptr;
  DEMiRCF* framework = nullptr;
  std::optional<Task> task;
  Turn started = 0;
  void changeTask(const Task& t) override {
    std::printf("turn %3lld: %s executes %s\n", static_cast<long long>(clock->now()), name.c_str(),
                t.id.value.c_str());
    task = t;
    started = clock->now();
    framework->taskReadyForExec(t.id);
  }
  void cancelTaskExecution(const Task& t) override {
    std::printf("turn %3lld: %s stops %s\n", static_cast<long long>(clock->now()), name.c_str(),
                t.id.value.c_str());
    task.reset();
  }
  Turn estimateAchievementTime(const Task&) override { return clock->now() + 20; }
  void work() {
    if (task && clock->now() - started >= 20) {
      std::printf("turn %3lld: %s achieved %s\n", static_cast<long long>(clock->now()),
                  name.c_str(), task->id.value.c_str());
      const TaskId done = task->id;
      task.reset();
      framework->taskAchieved(done);
    }
  }
};

Task makeTask(const std::string& id, double x, double y) {
  Task t;
  t.id = TaskId{id};
  t.kind = "Visit";
  t.required.insert(DEMiRCF::createCapability("Move"));
  t.params = {{"x", std::to_string(x)}, {"y", std::to_string(y)}};
  return t;
}

int main() {
  Bus bus;
  TurnClock clock;
  DistanceCost cost;
  const std::vector<std::pair<std::string, Vec2>> team = {
      {"r1", {0, 0}}, {"r2", {10, 0}}, {"r3", {5, 8}}};
  const std::vector<Task> tasks = {makeTask("visit-a", 9, 1), makeTask("visit-b", 1, 1),
                                   makeTask("visit-c", 5, 7)};

  std::vector<Robot> robots(team.size());
  std::vector<Output> outputs(team.size());
  std::vector<std::unique_ptr<DEMiRCF>> instances;
  for (std::size_t i = 0; i < team.size(); ++i) {
    robots[i].name = team[i].first;
    robots[i].clock = &clock;
    outputs[i].bus = &bus;
    instances.push_back(std::make_unique<DEMiRCF>(
        AgentId{team[i].first}, CapabilitySet{DEMiRCF::createCapability("Move")}, TimingConfig{},
        DEMiRCF::Dependencies{robots[i], outputs[i], clock, cost}));
    robots[i].framework = instances.back().get();
    instances.back()->setLocation(team[i].second);
    for (const Task& t : tasks) {
      instances.back()->newTask(t, TaskOrigin::kKnownToAll);  // every robot knows every task
    }
  }

  for (clock.turn = 1; clock.turn <= 300; ++clock.turn) {
    bus.delivering.swap(bus.sending);
    bus.sending.clear();
    for (std::size_t i = 0; i < instances.size(); ++i) {
      for (const Message& m : bus.delivering) {
        if (m.sender != instances[i]->id()) {
          instances[i]->receive(m);
        }
      }
      instances[i]->tick();
      robots[i].work();
    }
    bool all_done = true;
    for (const auto& instance : instances) {
      for (const Task& t : tasks) {
        all_done = all_done && instance->taskState(t.id) == TaskState::kAchieved;
      }
    }
    if (all_done) {
      std::printf("turn %3lld: every robot knows every task is achieved\n",
                  static_cast<long long>(clock.turn));
      return 0;
    }
  }
  std::printf("not every task was achieved in 300 turns\n");
  return 1;
}
