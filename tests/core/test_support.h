// Test doubles for DEMiR-CF: a manual clock, a recording radio, a scriptable agent, a
// distance cost, and message builders.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "collbing/core/demircf.h"

namespace collbing::core::testing {

struct ManualClock : Clock {
  Turn t = 0;
  Turn now() const override { return t; }
};

struct RecordingOutput : MessageOutput {
  std::vector<Message> sent;
  void broadcast(Message m) override { sent.push_back(std::move(m)); }
  int count(MessageType type) const {
    return static_cast<int>(
        std::count_if(sent.begin(), sent.end(), [&](const Message& m) { return m.type == type; }));
  }
  int count(MessageType type, const std::string& task) const {
    return static_cast<int>(std::count_if(sent.begin(), sent.end(), [&](const Message& m) {
      return m.type == type && m.task.id.value == task;
    }));
  }
  const Message* last(MessageType type) const {
    for (auto it = sent.rbegin(); it != sent.rend(); ++it) {
      if (it->type == type) {
        return &*it;
      }
    }
    return nullptr;
  }
  void clear() { sent.clear(); }
};

/// Records every call; starts tasks at once (taskReadyForExec) unless told not to.
struct FakeAgent : Agent {
  DEMiRCF* framework = nullptr;
  const Clock* clock = nullptr;
  bool auto_ready = true;
  std::vector<std::string> changed, canceled, discovered, achieved_by_other;
  void changeTask(const Task& task) override {
    changed.push_back(task.id.value);
    if (auto_ready && framework != nullptr) {
      framework->taskReadyForExec(task.id);
    }
  }
  void cancelTaskExecution(const Task& task) override { canceled.push_back(task.id.value); }
  Turn estimateAchievementTime(const Task&) override {
    return (clock != nullptr ? clock->now() : 0) + 100;
  }
  void taskDiscovered(const Task& task) override { discovered.push_back(task.id.value); }
  void taskAchievedByOther(const Task& task) override {
    achieved_by_other.push_back(task.id.value);
  }
};

/// Distance from the agent to the task's (x, y) parameters.
struct DistanceCost : CostFunction {
  double getCost(const Task& task, const CostContext& c) const override {
    const double x = std::atof(task.params.at("x").c_str());
    const double y = std::atof(task.params.at("y").c_str());
    return distance(c.location, Vec2{x, y});
  }
};

inline Task makeTask(const std::string& id, double x, double y,
                     std::initializer_list<const char*> caps = {"Move"}) {
  Task t;
  t.id = TaskId{id};
  t.kind = "Go";
  for (const char* c : caps) {
    t.required.insert(makeCapability(c));
  }
  t.params["x"] = std::to_string(x);
  t.params["y"] = std::to_string(y);
  return t;
}

inline CapabilitySet caps(std::initializer_list<const char*> names) {
  CapabilitySet s;
  for (const char* n : names) {
    s.insert(makeCapability(n));
  }
  return s;
}

inline Message message(MessageType type, const std::string& sender, const Task& task,
                       double cost = 0.0, Turn at = 0) {
  Message m;
  m.type = type;
  m.sender = AgentId{sender};
  m.sender_capabilities = caps({"Move"});
  m.task = task;
  m.cost = cost;
  m.sent_at = at;
  return m;
}

/// An AwardCoalLeader from `sender` for `task`, addressed to `recipient`.
inline Message award(const std::string& sender, const Task& task, double cost = 0.0, Turn at = 0,
                     const std::string& recipient = "r1") {
  Message m = message(MessageType::kAwardCoalLeader, sender, task, cost, at);
  m.recipient = AgentId{recipient};
  return m;
}

/// Every task state change, with its turn.
struct TransitionLog : Observer {
  struct Change {
    std::string task;
    TaskState from, to;
    Turn at;
  };
  std::vector<Change> changes;
  void taskStateChanged(const AgentId&, const Task& task, TaskState from, TaskState to,
                        Turn now) override {
    changes.push_back({task.id.value, from, to, now});
  }
  /// The turn `task` last went from `from` to `to`, or -1.
  Turn when(const std::string& task, TaskState from, TaskState to) const {
    for (auto it = changes.rbegin(); it != changes.rend(); ++it) {
      if (it->task == task && it->from == from && it->to == to) {
        return it->at;
      }
    }
    return -1;
  }
};

/// One DEMiR-CF instance with its doubles, at the origin with capability "Move".
struct Single {
  ManualClock clock;
  RecordingOutput out;
  FakeAgent agent;
  DistanceCost cost;
  TransitionLog log;
  DEMiRCF framework;
  explicit Single(const std::string& name = "r1", CapabilitySet c = caps({"Move"}),
                  TimingConfig timing = {}, DptssConfig options = {})
      : framework(AgentId{name}, std::move(c), timing, {agent, out, clock, cost, &log}, {},
                  options) {
    agent.framework = &framework;
    agent.clock = &clock;
  }
  /// Advances the clock one turn and ticks.
  void step(int turns = 1) {
    for (int i = 0; i < turns; ++i) {
      ++clock.t;
      framework.tick();
    }
  }
  TaskState state(const std::string& id) const {
    auto s = framework.taskState(TaskId{id});
    REQUIRE_MESSAGE(s.has_value(), "unknown task " << id);
    return *s;
  }
};

}  // namespace collbing::core::testing
