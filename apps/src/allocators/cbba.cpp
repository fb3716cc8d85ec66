// `--allocator cbba`: the consensus-based bundle algorithm (core/cbba.h) on every robot, with a
// goal-tree replica per robot for what the goal model says (which tasks exist, which are active).
//
// How the dynamic parts are handled:
//  - the scenario's load goal is applied by every replica itself (as the central planner does),
//    so the Find-object tasks are known to all from the start;
//  - a task found during the run (a goal event of this robot's plan) is created in this
//    replica and added to CBBA; the others learn it from the rows of this robot's messages and
//    create it in theirs;
//  - goals held back by precedence are created (and sent) like the others but not bid on until
//    the local replica activates them (Cbba::Listener::mayBid); achievements travel in every
//    message, each after the tasks its achievement created, so a replica activates a goal only
//    when it knows every goal that precedes it is achieved;
//  - CBBA rebuilds the bundle on every change (new task, lost bid, achievement, activation);
//  - a failed robot's winnings are reset by the others after `silence` turns without news of
//    it; on recovery it re-enters with an empty bundle. A task the plan gives up on is refused:
//    this robot never bids on it again.
// The robot executes the head of its bundle; the executed task's bid is committed.
#include <map>
#include <memory>
#include <vector>

#include "allocator.h"
#include "application.h"
#include "collbing/app/allocators.h"
#include "collbing/core/cbba.h"
#include "collbing/organization/goal_tree.h"
#include "collbing/organization/task_identity.h"
#include "robot.h"

namespace collbing::app::detail {

namespace {

constexpr const char* kName = "cbba";

class CbbaRadioMessage final : public RadioMessage {
 public:
  explicit CbbaRadioMessage(core::CbbaMessage m) : message(std::move(m)) {}
  std::string_view name() const override { return "CBBA"; }
  core::CbbaMessage message;
};

struct Settings {
  core::CbbaConfig cbba;
  int hold = 1;  ///< Turns a won task must stay won before the robot starts it.
};

Settings configOf(const Scenario& scenario) {
  const auto& entry = *AllocatorRegistry::builtin().find(kName);
  const auto value = [&](const char* s) {
    return AllocatorRegistry::value(entry, scenario.agents, s);
  };
  Settings s;
  s.cbba.bundle_size = static_cast<int>(value("bundleSize"));
  s.cbba.reward = value("reward");
  s.cbba.discount = value("discount");
  s.cbba.heartbeat = static_cast<int>(value("heartbeat"));
  s.cbba.silence = static_cast<int>(value("silence"));
  s.hold = static_cast<int>(value("hold"));
  return s;
}

class CbbaMember final : public Allocator, public core::Cbba::Listener {
 public:
  CbbaMember(Robot& robot, const Scenario& scenario, const Settings& settings)
      : robot_(robot),
        scenario_(scenario),
        tree_(scenario.goals, org::GoalTree::Options{true}),
        cbba_(core::AgentId{robot.name()}, org::capabilitySet(robot.scores()), settings.cbba,
              core::Cbba::Dependencies{
                  *this, robot, robot,
                  [this](core::CbbaMessage m) {
                    robot_.send(std::make_shared<const CbbaRadioMessage>(std::move(m)));
                  }}),
        hold_(settings.hold) {
    apply(tree_.initialize());
    loadScenario();
  }

  void decide(core::Vec2 location, const Inbox& inbox) override {
    for (const core::TaskId& t : refusals_.expire(robot_.now())) {
      cbba_.retry(t);
    }
    cbba_.setLocation(location);
    for (const RadioMessage* m : inbox) {
      if (const auto* c = dynamic_cast<const CbbaRadioMessage*>(m)) {
        cbba_.receive(c->message);
        flush();
      }
    }
    cbba_.tick();
    execute();
  }
  void raised(const core::TaskId& task, const std::string& event,
              const core::TaskParams& params) override {
    const auto it = by_task_.find(task);
    if (it == by_task_.end()) {
      return;
    }
    const org::TreeChanges c = tree_.raise(it->second, event, params);
    if (!c.ok()) {
      problems_.push_back("event " + event + " of " + task.value + " refused: " + c.error);
    }
    apply(c);
  }
  void achieved(const core::TaskId& task) override {
    achieveHere(task);
    cbba_.achieved(task);
    executing_.reset();
  }
  void unachievable(const core::TaskId& task) override {
    cbba_.refuse(task);
    refusals_.add(task, robot_.now());
    executing_.reset();
  }
  void failed(const std::optional<core::Task>&) override {
    cbba_.failed();
    executing_.reset();
  }
  void recovered() override { cbba_.recovered(); }
  std::size_t instances(org::SpecId spec) const override { return tree_.count(spec); }
  const org::GoalTree* goalTree() const override { return &tree_; }
  std::string holderOf(const core::TaskId& task) const override { return cbba_.winner(task).value; }
  std::span<const std::string> problems() const override { return problems_; }

  // core::Cbba::Listener
  bool mayBid(const core::Task& task) override {
    const auto it = by_task_.find(task.id);
    return it != by_task_.end() && tree_.instance(it->second).state == org::GoalState::kActive;
  }
  void taskLearned(const core::Task& task) override { learned_.push_back(task); }
  void taskAchievedElsewhere(const core::Task& task) override { done_.push_back(task); }

 private:
  /// The scenario's non-auctioned goal (Load-scenario), as its plan would raise it.
  void loadScenario() {
    const auto events = makeApplication(scenario_.application)->setupEvents(scenario_);
    for (org::InstanceId leaf : tree_.activeLeaves()) {
      if (tree_.model().goal(tree_.instance(leaf).spec).auctioned) {
        continue;
      }
      for (const auto& [event, params] : events) {
        apply(tree_.raise(leaf, event, params));
      }
      apply(tree_.achieve(leaf));
    }
  }

  /// Hands the auctioned leaves a tree change created to CBBA, and forgets those it withdrew.
  void apply(const org::TreeChanges& c) {
    for (org::InstanceId i : c.created) {
      const auto& spec = tree_.model().goal(tree_.instance(i).spec);
      if (!tree_.isLeaf(i) || !spec.auctioned) {
        continue;
      }
      const core::Task t = org::makeTask(tree_, i, scenario_.roles);
      by_task_.emplace(t.id, i);
      cbba_.addTask(t);
    }
    for (org::InstanceId i : c.removed) {
      const auto state = tree_.instance(i).state;
      if (state != org::GoalState::kAchieved && state != org::GoalState::kActive) {
        cbba_.removeTask(org::makeTask(tree_, i, scenario_.roles).id);
      }
    }
  }

  void achieveHere(const core::TaskId& task) {
    const auto it = by_task_.find(task);
    if (it != by_task_.end() && tree_.instance(it->second).state == org::GoalState::kActive) {
      apply(tree_.achieve(it->second));
    }
  }

  /// What the last message taught: new tasks into the replica, then achievements.
  void flush() {
    for (const core::Task& t : learned_) {
      if (by_task_.count(t.id) != 0) {
        continue;
      }
      const auto spec = tree_.model().find(t.kind);
      if (!spec) {
        problems_.push_back("task " + t.id.value + " is of unknown goal " + t.kind);
        continue;
      }
      const org::TreeChanges c = tree_.create(*spec, t.params);
      if (!c.ok()) {
        problems_.push_back("cannot create " + t.id.value + ": " + c.error);
        continue;
      }
      apply(c);
      if (by_task_.count(t.id) == 0) {
        if (auto i = tree_.find(*spec, t.params)) {
          by_task_.emplace(t.id, *i);
        }
      }
    }
    learned_.clear();
    for (const core::Task& t : done_) {
      achieveHere(t.id);
      if (executing_ == t.id) {
        robot_.stop(t);
        executing_.reset();
      }
    }
    done_.clear();
  }

  /// The robot executes the bundle's head, once it has been the head for hold_ turns (so that
  /// two robots that bid for a task in the same turn hear each other before either starts).
  void execute() {
    const std::optional<core::TaskId> head = cbba_.head();
    const core::Turn now = robot_.now();
    if (head != candidate_) {
      candidate_ = head;
      since_ = now;
    }
    if (head == executing_) {
      return;
    }
    if (executing_ && robot_.executing() && robot_.executing()->id == *executing_) {
      robot_.stop(*robot_.executing());
    }
    executing_.reset();
    if (!head || now - since_ < hold_) {
      return;
    }
    executing_ = head;
    const org::InstanceId i = by_task_.at(*head);
    robot_.start(org::makeTask(tree_, i, scenario_.roles), tree_.instance(i).params);
    cbba_.commit(*head);
  }

  Robot& robot_;
  Refusals refusals_;  ///< Tasks found unachievable, retryable after kRefusalRetryTurns.
  const Scenario& scenario_;
  org::GoalTree tree_;
  std::map<core::TaskId, org::InstanceId> by_task_;
  core::Cbba cbba_;
  int hold_ = 1;
  std::optional<core::TaskId> executing_;
  std::optional<core::TaskId> candidate_;  // the head, since turn since_
  core::Turn since_ = 0;
  std::vector<core::Task> learned_;  // during one receive()
  std::vector<core::Task> done_;     // during one receive()
  std::vector<std::string> problems_;
};

class CbbaTeam final : public TeamAllocator {
 public:
  explicit CbbaTeam(const Scenario& scenario)
      : scenario_(scenario), settings_(configOf(scenario)) {}
  std::unique_ptr<Allocator> join(Robot& robot, const core::LogConfig&, core::Observer*) override {
    return std::make_unique<CbbaMember>(robot, scenario_, settings_);
  }

 private:
  const Scenario& scenario_;
  Settings settings_;
};

}  // namespace

AllocatorRegistry::Entry cbbaAllocator() {
  return {
      kName,
      "consensus-based bundle algorithm (Choi, Brunet and How 2009): bundles by marginal "
      "score, consensus with the neighbours by radio",
      [](const AllocatorSetup& s) -> std::unique_ptr<TeamAllocator> {
        return std::make_unique<CbbaTeam>(s.scenario);
      },
      {{"bundleSize", "tasks a robot may hold at once (L_t), the executed one included", 2, 1, 20,
        true},
       {"reward", "score of a task of cost 0", 100, 1e-6, 1e12, false},
       {"discount", "score factor per unit of cost (metre): reward * discount^cost", 0.95, 1e-6, 1,
        false},
       {"heartbeat", "turns between broadcasts while the table does not change", 10, 1, 1e6, true},
       {"silence", "turns without news of a robot before its tasks are re-bid", 60, 1, 1e9, true},
       {"hold", "turns a won task must stay won before the robot starts it", 1, 0, 1000, true}}};
}

}  // namespace collbing::app::detail
