#include "robot.h"

#include <spdlog/sinks/basic_file_sink.h>

#include "application.h"
#include "failure_schedule.h"

namespace collbing::app::detail {

namespace {

/// A prod that reports every grab and drop. Grabs and drops change (and read) which robot holds
/// which block, which other robots' phases may too: each waits for the robot's turn first.
class TracedProd final : public caps::Prod {
 public:
  TracedProd(caps::Prod& inner, RobotEvents& events,
             std::function<void(std::string_view, physics::BlockId)> report)
      : inner_(inner), events_(events), report_(std::move(report)) {}
  bool allows(physics::ObjectKind t) const override { return inner_.allows(t); }
  std::optional<physics::BlockId> grab() override {
    events_.awaitWorld();
    return note("grab", inner_.grab());
  }
  std::optional<physics::BlockId> grabAt(core::Vec2 p) override {
    events_.awaitWorld();
    return note("grab", inner_.grabAt(p));
  }
  std::optional<physics::BlockId> drop() override {
    events_.awaitWorld();
    return note("drop", inner_.drop());
  }
  std::optional<physics::BlockId> held() const override { return inner_.held(); }
  std::optional<core::Vec2> heldBlockPosition() const override {
    return inner_.heldBlockPosition();
  }
  double reach() const override { return inner_.reach(); }

 private:
  std::optional<physics::BlockId> note(std::string_view what, std::optional<physics::BlockId> b) {
    if (b) {
      report_(what, *b);
    }
    return b;
  }
  caps::Prod& inner_;
  RobotEvents& events_;
  std::function<void(std::string_view, physics::BlockId)> report_;
};

/// A blob finder that waits for the robot's turn: identifying marks the block for everyone. It
/// reads and marks only the block within its tolerance of `position`, which is within its range
/// of the robot, and nothing else changes marks: it waits only for the earlier robots near
/// enough to identify that block too.
class OrderedBlobFinder final : public caps::BlobFinder {
 public:
  OrderedBlobFinder(caps::BlobFinder& inner, RobotEvents& events) : inner_(inner), events_(events) {
    events_.reachesWithin(inner_.range() + inner_.tolerance());
  }
  std::optional<caps::Identification> identify(core::Vec2 position,
                                               physics::ObjectKind desired) override {
    events_.awaitWorldNear(position, inner_.tolerance());
    return inner_.identify(position, desired);
  }
  double range() const override { return inner_.range(); }
  double tolerance() const override { return inner_.tolerance(); }

 private:
  caps::BlobFinder& inner_;
  RobotEvents& events_;
};

/// A structure status that waits for the robot's turn: occupancy depends on who holds what.
class OrderedStructureStatus final : public caps::StructureStatus {
 public:
  OrderedStructureStatus(caps::StructureStatus& inner, RobotEvents& events)
      : inner_(inner), events_(events) {}
  std::string_view name() const override { return inner_.name(); }
  const physics::StructureDef& geometry() const override { return inner_.geometry(); }
  std::vector<std::optional<caps::Occupant>> occupancy() const override {
    events_.awaitWorld();
    return inner_.occupancy();
  }

 private:
  caps::StructureStatus& inner_;
  RobotEvents& events_;
};

org::Possesses scoresOf(const caps::AgentDef& def) {
  org::Possesses p;
  for (const auto& c : def.capabilities) {
    p[c.name] = c.score;
  }
  return p;
}

}  // namespace

Robot::Robot(const Shared& shared, const caps::AgentDef& def)
    : world_(shared.world),
      scenario_(shared.scenario),
      events_(shared.events),
      costs_(shared.costs),
      def_(def),
      id_(world_.addRobot(def.position, def.heading)),
      caps_(caps::makeRobotCapabilities(world_, id_, def, shared.scenario.agents.sensors,
                                        shared.seed, shared.application.capabilities())),
      rng_(core::Rng::deriveSeed(shared.seed, "plan", id_.value)),
      application_(shared.application),
      knowledge_(
          application_.knowledge(scenario_, [this]() -> const Allocator& { return *allocator_; })) {
  last_position_ = world_.robotPosition(id_);
  if (caps_.prod) {
    traced_prod_ = std::make_unique<TracedProd>(*caps_.prod, events_,
                                                [this](std::string_view what, physics::BlockId b) {
                                                  events_.blockEvent(def_.name, what, b);
                                                });
  }
  if (caps_.blob_finder) {
    blob_finder_ = std::make_unique<OrderedBlobFinder>(*caps_.blob_finder, events_);
  }
  std::vector<caps::StructureStatus*> zones;
  for (const auto& z : caps_.zones) {
    structures_.push_back(z ? std::make_unique<OrderedStructureStatus>(*z, events_) : nullptr);
    zones.push_back(structures_.back().get());
  }
  const auto& env = scenario_.environment;
  env_.caps = {caps_.movement.get(),
               caps_.location.get(),
               caps_.sonar.get(),
               blob_finder_.get(),
               traced_prod_.get(),
               caps_.clock.get(),
               zones,
               caps_.by_type.table()};
  env_.knowledge = knowledge_.get();
  env_.events = this;
  env_.rng = &rng_;
  env_.settings.turn_seconds = env.physics.turn_seconds;
  env_.settings.robot_radius = env.robots.radius;
  env_.settings.block_size = env.block_settings.size;
  env_.settings.cruise_speed = std::min(0.8, env.robots.max_speed);
  env_.settings.search_area = env.search_area;
  env_.settings.arena = env.arena();
  allocator_ = shared.allocator.join(*this, shared.log, shared.observer);
}

Robot::~Robot() = default;

std::string_view Robot::phase() const {
  return plan_ ? plan_->phase() : std::string_view{};
}

org::Possesses Robot::scores() const {
  return scoresOf(def_);
}

void Robot::decide(const Inbox& inbox) {
  allocator_->decide(caps_.location->position(), inbox);
}

void Robot::recordMotion() {
  const core::Vec2 p = world_.robotPosition(id_);
  distance_ += core::distance(p, last_position_);
  last_position_ = p;
}

void Robot::act() {
  if (!plan_ || !task_) {
    if (!idle_) {
      idle_ = plans::makeIdlePlan(env_);
      idle_->start({});
    }
    idle_->tick();
    return;
  }
  const plans::PlanStatus s = plan_->tick();
  if (s == plans::PlanStatus::kRunning || !task_) {
    return;
  }
  const core::TaskId id = task_->id;
  endPlan(plans::nameOf(s));
  if (s == plans::PlanStatus::kAchieved) {
    allocator_->achieved(id);
  } else {
    allocator_->unachievable(id);
  }
}

void Robot::endPlan(std::string_view why) {
  if (task_) {
    events_.planStopped(def_.name, *task_, why);
  }
  plan_.reset();
  task_.reset();
}

void Robot::fail() {
  failed_ = true;
  if (plan_) {
    plan_->halt();
  }
  const std::optional<core::Task> was = task_;
  endPlan("robot failed");
  allocator_->failed(was);
}

void Robot::recover() {
  failed_ = false;
  allocator_->recovered();
}

void Robot::start(const core::Task& task, const org::Params& params) {
  if (plan_) {
    plan_->halt();
    endPlan("replaced");
  }
  core::Task t = task;
  for (const auto& [k, v] : params) {
    t.params[k] = v;
  }
  plan_ = application_.plans().make(t.kind, env_);
  if (!plan_) {
    return;  // the scenario loader checks that every leaf goal has a plan
  }
  task_ = t;
  plan_->start(t);
  events_.planStarted(def_.name, t);
}

void Robot::stop(const core::Task& task) {
  if (task_ && task_->id == task.id) {
    plan_->halt();
    endPlan("canceled");
  }
}

double Robot::getCost(const core::Task& task, const core::CostContext& context) const {
  if (!task_ || !plan_ || context.agent.value != def_.name) {
    return costs_.getCost(task, context);
  }
  const bool about_it = task.id == task_->id;
  const bool busy_with_it =
      context.current_task != nullptr && context.current_task->id == task_->id;
  if (!about_it && !busy_with_it) {
    return costs_.getCost(task, context);
  }
  const auto at = plan_->objectPosition(context.location);
  if (!at) {
    return costs_.getCost(task, context);
  }
  const core::Task now = withPickupAt(*task_, *at);
  core::CostContext c = context;
  if (busy_with_it) {
    c.current_task = &now;
  }
  return costs_.getCost(about_it ? now : task, c);
}

void Robot::getCosts(std::span<const core::Task* const> tasks,
                     std::span<const core::CostContext> contexts, std::span<double> out) const {
  costs_.getCosts(tasks, contexts, out);
  if (!task_ || !plan_) {
    return;
  }
  // The pairs getCost does not hand to costs_ as they are: this robot's, about or while busy
  // with the task it executes.
  const std::size_t n = contexts.size();
  for (std::size_t j = 0; j < n; ++j) {
    const core::CostContext& c = contexts[j];
    if (c.agent.value != def_.name) {
      continue;
    }
    const bool busy_with_it = c.current_task != nullptr && c.current_task->id == task_->id;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      if (busy_with_it || tasks[i]->id == task_->id) {
        out[i * n + j] = getCost(*tasks[i], c);
      }
    }
  }
}

core::Turn Robot::estimate(const core::Task& task) {
  if (plan_ && task_ && task_->id == task.id) {
    return now() + plan_->estimateRemaining();
  }
  return now() + 100;  // the seed's convention for a task not being executed
}

void Robot::raise(std::string_view event, const core::TaskParams& params) {
  if (!task_) {
    return;
  }
  events_.goalEvent(def_.name, *task_, event, params);
  allocator_->raised(task_->id, std::string(event), params);
}

void Robot::raiseRuns(const plans::GoalEventRuns& runs) {
  if (!task_) {
    return;
  }
  org::EventRuns list;
  list.reserve(runs.size());
  for (const plans::GoalEventRun& r : runs) {
    list.push_back({r.event, r.param, r.first, r.last});
  }
  // The trace records each run (one record), before the allocator acts on its events.
  allocator_->raisedRuns(task_->id, list, [&](std::size_t k) {
    events_.goalEvents(def_.name, *task_, list[k].event, list[k].param, list[k].first,
                       list[k].last);
  });
}

void Robot::broadcast(core::Message m) {
  events_.send(def_.name, id_, std::make_shared<const CoreRadioMessage>(std::move(m)));
}

void Robot::send(SharedMessage m) {
  events_.send(def_.name, id_, std::move(m));
}

bool someRobotCan(const std::vector<std::unique_ptr<Robot>>& robots,
                  const FailureSchedule& schedule, core::Turn turn, std::string_view capability) {
  for (const auto& r : robots) {
    if (r->def().has(capability) && (!r->failed() || schedule.recoversFrom(r->name(), turn))) {
      return true;
    }
  }
  return false;
}

}  // namespace collbing::app::detail
