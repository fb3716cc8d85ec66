// `--allocator demircf` (the default): every robot allocates with its own DEMiR-CF instance and
// organization replica (org::ControlComponent), talking to the others only by radio.
#include <vector>

#include "allocator.h"
#include "collbing/app/allocators.h"
#include "collbing/core/demircf.h"
#include "collbing/organization/control_component.h"
#include "robot.h"

namespace collbing::app::detail {

namespace {

constexpr const char* kName = "demircf";

class DemircfAllocator final : public Allocator {
 public:
  DemircfAllocator(Robot& robot, const Scenario& scenario, const core::LogConfig& log,
                   core::Observer* observer, std::shared_ptr<org::SharedLoads> loads,
                   core::DptssConfig dptss)
      : robot_(robot),
        control_(core::AgentId{robot.name()}, scenario.goals, scenario.roles, robot.scores(), robot,
                 org::ControlConfig{.loads = std::move(loads)}),
        demircf_(core::AgentId{robot.name()}, control_.capabilities(), scenario.agents.timing,
                 core::DEMiRCF::Dependencies{control_, robot, robot, robot, observer}, log, dptss) {
    control_.attach(demircf_);
  }

  void start() override { control_.initialize(); }
  void decide(core::Vec2 location, const Inbox& inbox) override {
    for (const core::TaskId& t : refusals_.expire(robot_.now())) {
      demircf_.taskRetryable(t);
    }
    control_.beginStep(location);
    for (const RadioMessage* m : inbox) {
      if (const core::Message* c = m->coreMessage()) {
        control_.receive(*c);
      }
    }
    control_.endStep();
  }
  void raised(const core::TaskId& task, const std::string& event,
              const core::TaskParams& params) override {
    control_.raiseEvent(task, event, params);
  }
  void raisedRuns(const core::TaskId& task, const org::EventRuns& runs,
                  const std::function<void(std::size_t)>& record) override {
    control_.raiseEvents(task, runs, record);
  }
  void achieved(const core::TaskId& task) override { control_.achieved(task); }
  void unachievable(const core::TaskId& task) override {
    control_.unachievable(task);
    refusals_.add(task, robot_.now());
  }
  void failed(const std::optional<core::Task>& was) override {
    demircf_.agentFailed();
    if (was) {
      // Silenced: DEMiR-CF forgets the task without telling anyone.
      control_.executionCanceled(was->id);
    }
  }
  void recovered() override { demircf_.agentRecovered(); }
  std::size_t instances(org::SpecId spec) const override { return control_.goalTree().count(spec); }
  std::span<const std::string> problems() const override { return control_.problems(); }
  const org::GoalTree* goalTree() const override { return &control_.goalTree(); }
  bool beliefs(Beliefs& out) const override {
    out.clear();
    out.self = core::nameOf(demircf_.selfState());
    for (const auto& a : demircf_.agents()) {
      out.agents.push_back(
          {a.id.value, std::string(core::nameOf(a.state)), a.location, a.task.value, a.last_heard});
    }
    return true;
  }
  std::string holderOf(const core::TaskId& task) const override {
    return demircf_.executorOf(task).value;
  }

 private:
  Robot& robot_;
  org::ControlComponent control_;
  core::DEMiRCF demircf_;
  Refusals refusals_;  ///< Tasks found unachievable, retryable after kRefusalRetryTurns.
};

class DemircfTeam final : public TeamAllocator {
 public:
  explicit DemircfTeam(const Scenario& scenario) : scenario_(scenario), dptss_(dptssOf(scenario)) {}
  std::unique_ptr<Allocator> join(Robot& robot, const core::LogConfig& log,
                                  core::Observer* observer) override {
    return std::make_unique<DemircfAllocator>(robot, scenario_, log, observer, loads_, dptss_);
  }

 private:
  /// The agents file's <allocator name="demircf" scheduleTasks=".." scheduleAgents=".."/>.
  static core::DptssConfig dptssOf(const Scenario& scenario) {
    const auto& entry = *AllocatorRegistry::builtin().find(kName);
    const auto value = [&](const char* s) {
      return static_cast<std::size_t>(AllocatorRegistry::value(entry, scenario.agents, s));
    };
    return {.schedule_tasks = value("scheduleTasks"),
            .schedule_agents = value("scheduleAgents"),
            .queue_awards = value("queueAwards") != 0};
  }
  const Scenario& scenario_;
  core::DptssConfig dptss_;
  /// The team's shared initial snapshot (every replica loads the same scenario).
  std::shared_ptr<org::SharedLoads> loads_ = std::make_shared<org::SharedLoads>();
};

}  // namespace

AllocatorRegistry::Entry demircfAllocator() {
  return {
      kName,
      "every robot allocates with its own DEMiR-CF instance and organization replica",
      [](const AllocatorSetup& s) -> std::unique_ptr<TeamAllocator> {
        return std::make_unique<DemircfTeam>(s.scenario);
      },
      {{"scheduleTasks",
        "DPTSS's rough schedule pairs only the robot's k cheapest free tasks (0: all)", 0, 0, 1e6,
        true},
       {"scheduleAgents", "DPTSS's rough schedule pairs only the m nearest idle robots (0: all)", 0,
        0, 1e6, true},
       {"queueAwards",
        "1: a busy robot bids on and accepts one more task, queued behind its current one (the "
        "seed's 2.2.3); 0: it takes on nothing until it is free",
        0, 0, 1, true}}};
}

}  // namespace collbing::app::detail
