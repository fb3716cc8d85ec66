// The seam between a robot and the method that allocates tasks to it (each one in its own
// file of apps/src/allocators/). A robot knows no allocator by name: it tells its Allocator what
// happens to it (messages heard, goal events its plan raised, a task achieved or
// unachievable, failing and recovering) and executes what the allocator decides, which the
// allocator says through the robot's org::ExecutionComponent (start(task), stop(task)).
//
// One TeamAllocator per run (made by the AllocatorRegistry entry named in
// RunOptions::allocator) gives each robot its Allocator, and may act for the whole team once
// per turn before the robots decide (a team-wide planner assigns there). See
// docs/architecture.md, "Allocators", for adding one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "collbing/app/scenario.h"
#include "collbing/core/config.h"
#include "collbing/core/interfaces.h"
#include "collbing/core/log_config.h"
#include "collbing/core/message.h"
#include "collbing/organization/control_component.h"
#include "collbing/organization/goal_model.h"
#include "collbing/organization/goal_tree.h"

namespace collbing::app::detail {

class Robot;

/// Turns after which a robot may take again a task its plan reported unachievable. The world
/// changes meanwhile (a block is pushed back into reach, a blocker aside, a crowd leaves), and
/// when every capable robot has refused a task once, nobody else would ever do it. A plan gives
/// up after 1200 turns without progress (plans::kNoProgressTurns); the retry comes 600 turns
/// later, within the run's no-progress window (3000 turns), so that the run is not ended first.
inline constexpr core::Turn kRefusalRetryTurns = 600;

/// The tasks a robot refused, each until kRefusalRetryTurns after the refusal.
class Refusals {
 public:
  void add(const core::TaskId& task, core::Turn now) { until_[task] = now + kRefusalRetryTurns; }
  /// Whether `task` is refused at `now`.
  bool refused(const core::TaskId& task, core::Turn now) const {
    const auto it = until_.find(task);
    return it != until_.end() && now < it->second;
  }
  /// The refusals whose time is up at `now`, forgotten, in id order.
  std::vector<core::TaskId> expire(core::Turn now) {
    std::vector<core::TaskId> out;
    for (auto it = until_.begin(); it != until_.end();) {
      if (now >= it->second) {
        out.push_back(it->first);
        it = until_.erase(it);
      } else {
        ++it;
      }
    }
    return out;
  }

 private:
  std::map<core::TaskId, core::Turn> until_;
};

/// One radio message, whatever the allocator. Shared, not copied, between receivers.
class RadioMessage {
 public:
  virtual ~RadioMessage() = default;
  /// The message's name for the trace ("Bid", "Execution", ...).
  virtual std::string_view name() const = 0;
  /// The id of the task it is about, for the trace; empty when it is about none or many.
  virtual std::string_view task() const { return {}; }
  /// The core::Message, when this is one.
  virtual const core::Message* coreMessage() const { return nullptr; }
};

/// A core::Message on the radio.
class CoreRadioMessage final : public RadioMessage {
 public:
  explicit CoreRadioMessage(core::Message m) : message(std::move(m)) {}
  std::string_view name() const override { return core::nameOf(message.type); }
  std::string_view task() const override { return message.task.id.value; }
  const core::Message* coreMessage() const override { return &message; }
  core::Message message;
};

/// The messages one robot heard in a turn, in delivery order, as runs of the turn's shared
/// message list rather than a pointer per copy: with unlimited range every robot hears nearly
/// every message, and a run is broken only by the robot's own messages, lost copies and senders
/// out of range (at 600 robots a turn can carry 10^5 messages, 600 times over).
class Inbox {
 public:
  /// Messages [begin, end) of the turn's list.
  struct Run {
    std::uint32_t begin = 0;
    std::uint32_t end = 0;
  };
  class iterator {
   public:
    using value_type = const RadioMessage*;
    using difference_type = std::ptrdiff_t;
    iterator() = default;
    iterator(const Inbox* in, std::size_t run, std::uint32_t at) : in_(in), run_(run), at_(at) {}
    const RadioMessage* operator*() const { return in_->messages_[at_].get(); }
    iterator& operator++() {
      if (++at_ == in_->runs_[run_].end && ++run_ < in_->runs_.size()) {
        at_ = in_->runs_[run_].begin;
      }
      return *this;
    }
    iterator operator++(int) {
      iterator old = *this;
      ++*this;
      return old;
    }
    bool operator==(const iterator& o) const { return run_ == o.run_ && at_ == o.at_; }

   private:
    const Inbox* in_ = nullptr;
    std::size_t run_ = 0;
    std::uint32_t at_ = 0;
  };

  Inbox() = default;
  /// REQUIRES: the runs are non-empty, increasing and within `messages`.
  Inbox(std::span<const std::shared_ptr<const RadioMessage>> messages, std::span<const Run> runs)
      : messages_(messages), runs_(runs) {}

  iterator begin() const { return runs_.empty() ? end() : iterator(this, 0, runs_[0].begin); }
  iterator end() const {
    return iterator(this, runs_.size(), runs_.empty() ? 0 : runs_.back().end);
  }
  bool empty() const { return runs_.empty(); }
  std::size_t size() const {
    std::size_t n = 0;
    for (const Run& r : runs_) {
      n += r.end - r.begin;
    }
    return n;
  }

 private:
  std::span<const std::shared_ptr<const RadioMessage>> messages_;
  std::span<const Run> runs_;
};

/// A snapshot of what a robot believes about its team, in the allocator's own words, for the
/// viewer (the trace's "agents" record). Allocator-neutral: states are the allocator's names.
struct Beliefs {
  /// One other agent, as this robot models it.
  struct Agent {
    std::string name;
    std::string state;          ///< e.g. Idle, Executing, Failed
    core::Vec2 location;        ///< Where this robot believes it is.
    std::string task;           ///< The task it believes the agent executes; empty: none.
    core::Turn last_heard = 0;  ///< The turn this robot last heard from it.
  };
  /// The robot's own allocation state (e.g. Idle, Auctioning, Executing, Listening).
  std::string self;
  /// The other agents it knows, in name order.
  std::vector<Agent> agents;
  void clear() {
    self.clear();
    agents.clear();
  }
};

/// A robot's allocator. Every call is made by the robot (or the simulation for it) in the turn
/// phase named; the robot is never failed during decide() or the plan events.
class Allocator {
 public:
  virtual ~Allocator() = default;
  /// Once, after every robot of the team exists, before the first turn.
  virtual void start() {}
  /// Decide phase of every turn the robot is alive: its sensed location and the messages it
  /// heard (sent last turn). Decisions go to the robot's ExecutionComponent.
  virtual void decide(core::Vec2 location, const Inbox& inbox) = 0;
  /// The robot's plan raised `event(params)` while executing `task`.
  virtual void raised(const core::TaskId& task, const std::string& event,
                      const core::TaskParams& params) = 0;
  /// The robot's plan raised the events of `runs`, in order, in one go. `record(k)` writes the
  /// trace record of run k; it is called for each run before the allocator acts on its events
  /// (by default: record(k), then raised() for each event of run k, for each k in turn).
  virtual void raisedRuns(const core::TaskId& task, const org::EventRuns& runs,
                          const std::function<void(std::size_t)>& record) {
    for (std::size_t k = 0; k < runs.size(); ++k) {
      record(k);
      const org::EventRun& r = runs[k];
      for (int v = r.first; v <= r.last; ++v) {
        raised(task, r.event, {{r.param, std::to_string(v)}});
      }
    }
  }
  /// The robot's plan achieved `task` (its plan has ended).
  virtual void achieved(const core::TaskId& task) = 0;
  /// The robot's plan gave up on `task` (it has ended): it is unachievable for this robot.
  virtual void unachievable(const core::TaskId& task) = 0;
  /// The robot failed; `was` is the task whose plan was halted, if any.
  virtual void failed(const std::optional<core::Task>& was) = 0;
  /// The robot recovered from a failure.
  virtual void recovered() = 0;
  /// How many instance goals of `spec` this robot's allocator knows (e.g. Push-object-A:
  /// blocks of type A found so far).
  virtual std::size_t instances(org::SpecId spec) const = 0;
  /// Calls f(instance) for every instance goal of `spec` this robot's allocator knows, removed
  /// ones included, in id order, until f returns false (e.g. which Carry-food goals are
  /// achieved). By default, from goalTree(); an allocator without a tree of its own (a member of
  /// a team-wide planner) answers from the tree it asks. distinctInstances and knowsInstance are
  /// built on it.
  virtual void forEachInstance(org::SpecId spec,
                               const std::function<bool(const org::InstanceGoal&)>& f) const {
    if (const org::GoalTree* tree = goalTree(); tree != nullptr) {
      tree->forEachOfSpec(spec, f);
    }
  }
  /// How many distinct values `param` has among the instance goals of `spec` this robot's
  /// allocator ever knew, whatever their state now (e.g. Push-object-A by object: the distinct A
  /// blocks found; two Push tasks for one block, made by searchers that did not hear of each
  /// other's, count once).
  std::size_t distinctInstances(org::SpecId spec, std::string_view param) const {
    std::set<std::string_view> values;
    const std::string key(param);
    forEachInstance(spec, [&](const org::InstanceGoal& g) {
      const auto it = g.params.find(key);
      if (it != g.params.end()) {
        values.insert(it->second);
      }
      return true;
    });
    return values.size();
  }
  /// Whether an instance goal of `spec` this robot's allocator knows, not removed, has parameter
  /// `param` equal to `value` (e.g. Push-object-B with object 4: the team has a task for block
  /// 4, as far as this robot heard).
  bool knowsInstance(org::SpecId spec, std::string_view param, std::string_view value) const {
    bool found = false;
    const std::string key(param);
    forEachInstance(spec, [&](const org::InstanceGoal& g) {
      if (g.state != org::GoalState::kRemoved) {
        const auto it = g.params.find(key);
        found = it != g.params.end() && it->second == value;
      }
      return !found;
    });
    return found;
  }
  /// Problems met so far (refused goal events, inconsistencies), one sentence each, in order.
  virtual std::span<const std::string> problems() const { return {}; }

  // What a viewer may show of the robot's beliefs, whatever the allocator (the trace's goal,
  // task_state and agents records, docs/trace.md). Each allocator answers from its own models.
  /// The robot's own goal-tree replica; null when the allocator keeps none.
  virtual const org::GoalTree* goalTree() const { return nullptr; }
  /// Fills `out` (cleared first) with the robot's beliefs about itself and the others; false
  /// (and `out` left empty) when the allocator models no other agent.
  virtual bool beliefs(Beliefs& out) const {
    out.clear();
    return false;
  }
  /// The agent this robot believes auctions or executes `task` (its task model's auctioneer,
  /// executor or winner); empty when it names none or keeps no task models.
  virtual std::string holderOf(const core::TaskId& /*task*/) const { return {}; }
};

/// What a TeamAllocator may use: the scenario and the team's cost function (the one that does
/// not know where a robot's plan believes its object is: each robot is a core::CostFunction
/// that does).
struct AllocatorSetup {
  const Scenario& scenario;
  const core::CostFunction& costs;
  std::uint64_t seed = 0;
};

/// The allocation method of one run.
class TeamAllocator {
 public:
  virtual ~TeamAllocator() = default;
  /// The allocator of `robot`, called once per robot in id order at the end of its
  /// construction. `observer` (may be null) wants task-state changes for the trace; `log`
  /// configures per-robot logs. The robot outlives the allocator.
  virtual std::unique_ptr<Allocator> join(Robot& robot, const core::LogConfig& log,
                                          core::Observer* observer) = 0;
  /// Every turn, in the decide phase, before any robot decides.
  virtual void beginDecide(core::Turn /*now*/) {}
  /// Whether the members' calls touch only their own robot's state, so that robots may decide
  /// and act on several threads (robot_stepper.h); false when they share the team's.
  virtual bool independentMembers() const { return true; }
};

}  // namespace collbing::app::detail
