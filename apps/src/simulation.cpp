#include "collbing/app/simulation.h"

#include <cassert>
#include <chrono>
#include <filesystem>
#include <map>

#include <spdlog/sinks/basic_file_sink.h>

#include "application.h"
#include "collbing/app/allocators.h"
#include "collbing/app/trace.h"
#include "failure_schedule.h"
#include "robot.h"
#include "robot_stepper.h"
#include "run_limits.h"
#include "run_metrics.h"
#include "trace_recorder.h"
#include "view_record.h"

namespace collbing::app {

using detail::Robot;

/// Wires the run's parts (world, radio, allocator, robots, trace recorders, metrics, failure
/// schedule, run limits, mission end) and runs the turn. The robots' reports reach it as
/// RobotEvents and the allocators' task-state changes as a core::Observer, both through each
/// robot's channel (robot_stepper.h); it passes each on to the parts that need it.
struct Simulation::Impl final : detail::ReportSink {
  Impl(const Scenario& s, const RunOptions& o)
      : scenario(s),
        options(o),
        seed(o.seed.value_or(s.environment.seed)),
        application(detail::makeApplication(s.application)),
        world(s.environment),
        radio(world, {o.range.value_or(s.agents.radio.range), o.loss.value_or(s.agents.radio.loss)},
              core::Rng::deriveSeed(seed, "radio")),
        costs(s.costs, application->costFunctions(), application->costSettings(s, seed)),
        trace(o.trace_path),
        stepper(std::max(1, o.threads)),
        record(trace, world, robots, by_name),
        view(o.pose_period),
        schedule(o.failures),
        started(std::chrono::steady_clock::now()),
        max_turns(o.max_turns ? *o.max_turns : application->defaultMaxTurns(s)),
        progress(world, o.stall_turns.value_or(defaultStallTurns()),
                 [app = application.get()](const physics::World& w, physics::BlockId b) {
                   return app->objectPotential(w, b);
                 }) {
    trace.setListener(o.trace_listener);
    stepper.setProfiling(o.profile);
    for (const auto& b : world.blocks()) {
      (void)b;
      ++items_total;
    }
    observeRadio();
    core::LogConfig log;
    if (!o.log_dir.empty()) {
      std::filesystem::create_directories(o.log_dir);
    }
    if (options.allocator.empty()) {
      options.allocator = AllocatorRegistry::builtin().entries().front().name;
    }
    const AllocatorRegistry::Entry* method = AllocatorRegistry::builtin().find(options.allocator);
    assert(method != nullptr && "RunOptions::allocator names a registered allocator");
    allocator = method->make(detail::AllocatorSetup{s, costs, seed});
    for (const auto& def : s.agents.agents) {
      if (!o.log_dir.empty()) {
        log.sink = std::make_shared<spdlog::sinks::basic_file_sink_st>(
            (std::filesystem::path(o.log_dir) / (def.name + ".log")).string(), true);
        // No wall-clock stamps: two runs with the same seed give the same log.
        log.sink->set_pattern("[%n] [%l] %v");
        log.level = spdlog::level::debug;
      }
      detail::RobotChannel& channel = stepper.join(*this);
      Robot::Shared shared{world, scenario, costs,      channel,     seed,
                           log,   &channel, *allocator, *application};
      robots.push_back(std::make_unique<Robot>(shared, def));
      by_name[def.name] = robots.back().get();
    }
    record.start(seed, items_total, detail::ViewRecorder::kSchema);
    view.scene(trace, scenario, robots);
    for (auto& r : robots) {
      r->allocator().start();
    }
    view.afterTurn(trace, world, robots, false);
  }

  // --- RobotEvents ------------------------------------------------------------------------
  void planStarted(const std::string& robot, const core::Task& task) override {
    record.planStarted(robot, task);
    if (application->isSearch(task)) {
      progress.searchStarted(by_name.at(robot)->id().value);
    }
  }
  void planStopped(const std::string& robot, const core::Task& task,
                   std::string_view why) override {
    record.planStopped(robot, task, why);
    if (why == "achieved") {
      metrics.taskAchieved(task.id);
    }
  }
  void blockEvent(const std::string& robot, std::string_view what,
                  physics::BlockId block) override {
    record.blockEvent(robot, what, block);
  }
  void goalEvent(const std::string& robot, const core::Task& task, std::string_view event,
                 const core::TaskParams& params) override {
    record.goalEvent(robot, task, event, params);
  }
  void goalEvents(const std::string& robot, const core::Task& task, std::string_view event,
                  std::string_view param, int first, int last) override {
    record.goalEvents(robot, task, event, param, first, last);
  }
  void send(const std::string& robot, physics::RobotId from, detail::SharedMessage m) override {
    record.sent(robot, *m);
    radio.broadcast(from, std::move(m));
  }
  // --- task-state changes (core::Observer, through the channels) ---------------------------
  void taskState(const core::AgentId& agent, const core::Task& task, core::TaskState from,
                 core::TaskState to, core::Turn now, std::string_view by) override {
    progress.taskState(task.id, to, now, application->isSearch(task));
    record.taskState(agent, task, from, to, now, by);
  }
  std::string holderOf(const core::AgentId& agent, const core::Task& task,
                       core::TaskState to) const override {
    return record.holderOf(agent, task, to);
  }

  /// Fails or recovers `r` now; false when it already is so.
  bool setFailed(Robot& r, bool fail) {
    if (fail && !r.failed()) {
      world.setFailed(r.id(), true);
      r.fail();
      metrics.robotFailed();
      record.failed(r.name());
      return true;
    }
    if (!fail && r.failed()) {
      world.setFailed(r.id(), false);
      r.recover();
      record.recovered(r.name());
      return true;
    }
    return false;
  }

  /// Adds the wall time since the last call to `slot` (when profiling).
  void lap(double& slot) {
    if (!options.profile) {
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    slot += std::chrono::duration<double>(now - lap_start).count();
    lap_start = now;
  }

  /// The radio's observer, set only when it has something to do (lost copies go to the trace,
  /// recorded deliveries to the frames): a call per copy is 10^7 calls a turn at 600 robots
  /// with unlimited range.
  void observeRadio() {
    if (!record_deliveries && radio.options().loss <= 0.0) {
      radio.setObserver(nullptr);
      return;
    }
    radio.setObserver([this](physics::RobotId from, physics::RobotId to,
                             const detail::SharedMessage& shared, bool lost) {
      if (record_deliveries) {
        deliveries.push_back({from, to, lost});
      }
      if (lost) {
        record.lost(from, to, *shared);
      }
    });
  }

  /// The turn, as Simulation::step() documents it (docs/architecture.md, "The turn").
  bool step() {
    if (over) {
      return false;
    }
    if (options.profile) {
      lap_start = std::chrono::steady_clock::now();
    }
    deliveries.clear();
    for (const auto& hook : pre_step) {
      hook(*owner);
    }
    // 1. Failures and recoveries.
    schedule.due(world.turn(),
                 [&](const std::string& robot, bool fail) { setFailed(*by_name.at(robot), fail); });
    lap(phases.failures);
    // 2. Deliver last turn's messages.
    // Each receiver's copies, as runs of the turn's shared messages (kept alive by `delivered`).
    delivered.clear();
    for (auto& in : inbox) {
      in.clear();
    }
    inbox.resize(robots.size());
    // One entry per queued message (the radio hands every copy of one the same payload object),
    // so a message broadcast twice is heard twice.
    const detail::SharedMessage* last = nullptr;
    radio.deliver([&](physics::RobotId to, physics::RobotId, const detail::SharedMessage& m) {
      if (&m != last) {
        delivered.push_back(m);
        last = &m;
      }
      const auto k = static_cast<std::uint32_t>(delivered.size() - 1);
      std::vector<detail::Inbox::Run>& runs = inbox[to.value];
      if (!runs.empty() && runs.back().end == k) {
        runs.back().end = k + 1;
      } else {
        runs.push_back({k, k + 1});
      }
    });
    lap(phases.radio);
    // 3. Sense and decide (a team-wide allocator first, when it acts for the team).
    allocator->beginDecide(world.turn());
    const bool parallel = allocator->independentMembers() && stepper.threads() > 1;
    positions.clear();
    if (parallel) {
      // Nothing moves until physics: where near world accesses wait (robot_stepper.h).
      for (const auto& r : robots) {
        positions.push_back(world.robotPosition(r->id()));
      }
    }
    stepper.run(
        [&](std::size_t i) {
          if (!robots[i]->failed()) {
            robots[i]->decide(detail::Inbox(delivered, inbox[i]));
          }
        },
        parallel, positions);
    lap(phases.decide);
    // 4. Act.
    stepper.run(
        [&](std::size_t i) {
          if (!robots[i]->failed()) {
            robots[i]->act();
          }
        },
        parallel, positions);
    lap(phases.act);
    // 5. Physics.
    world.step();
    lap(phases.physics);
    // 6. Record.
    for (auto& r : robots) {
      r->recordMotion();
    }
    for (const auto& [task, n] : metrics.countOverlaps(robots)) {
      record.overlap(task, n);
    }
    record.problems();
    check = application->check(world);
    if (check.complete) {
      over = true;
      record.complete();
    } else if (world.turn() % 10 == 0) {
      if (auto why = application->whyImpossible(world, robots, schedule, check.placed)) {
        reason = *why;
        over = true;
      }
    }
    for (const auto& r : robots) {
      if (!r->failed() && r->executing() && application->isSearch(*r->executing())) {
        progress.searching(r->id().value, world.robotPosition(r->id()), world.turn());
      }
    }
    if (!over && progress.stalled(world, check.placed, metrics.tasksAchieved())) {
      reason =
          progress.onlySearching()
              ? application->whySearchedOnly(world, robots, check.placed, progress.searchWindow())
              : application->whyStalled(world, robots, check.placed, progress.window());
      over = true;
    }
    if (!over && world.turn() >= max_turns) {
      reason = "the mission did not complete within " + std::to_string(max_turns) + " turns (" +
               check.missing + ")";
      over = true;
    }
    if (over && !reason.empty()) {
      record.incomplete(reason);
    }
    view.afterTurn(trace, world, robots, over);
    if (after_turn) {
      after_turn(*owner);
    }
    for (const auto& hook : post_step) {
      hook(*owner);
    }
    lap(phases.record);
    return !over;
  }

  RunSummary summary() const {
    RunSummary s;
    s.completed = check.complete;
    s.turns = world.turn();
    s.sim_seconds = static_cast<double>(world.turn()) * scenario.environment.physics.turn_seconds;
    s.messages_sent = radio.sent();
    s.messages_lost = radio.lost();
    metrics.fill(s, robots);
    s.items_done = check.placed;
    s.items_total = items_total;
    s.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    s.seed = seed;
    s.allocator = options.allocator;
    s.trace_hash = trace.hash();
    s.world_hash = world.stateHash();
    s.reason = reason;
    s.phases = phases;
    if (options.profile) {
      s.thread_times = stepper.times();
    }
    return s;
  }

  const Scenario& scenario;
  RunOptions options;
  std::uint64_t seed;
  std::unique_ptr<detail::Application> application;  // the mission: oracle, reasons, searches
  physics::World world;
  detail::Radio radio;
  TaskCostFunction costs;
  Trace trace;
  detail::RobotStepper stepper;                      // the robots' channels: outlives the robots
  std::unique_ptr<detail::TeamAllocator> allocator;  // outlives the robots (declared first)
  std::vector<std::unique_ptr<Robot>> robots;
  std::map<std::string, Robot*> by_name;
  detail::TraceRecorder record;  // reads `robots` and `by_name`
  detail::ViewRecorder view;
  detail::FailureSchedule schedule;
  detail::RunMetrics metrics;
  PhaseTimes phases;
  std::chrono::steady_clock::time_point lap_start;
  std::chrono::steady_clock::time_point started;
  // Every copy of this turn (12 bytes each: at 600 robots and unlimited range several million a
  // turn), kept only while something reads it (Simulation::recordDeliveries).
  std::vector<DeliveryRecord> deliveries;
  bool record_deliveries = false;
  std::vector<core::Vec2> positions;  // the robots' this turn, when stepped on several threads
  std::vector<detail::SharedMessage> delivered;        // this turn's messages
  std::vector<std::vector<detail::Inbox::Run>> inbox;  // per robot, runs of `delivered`
  int items_total = 0;                                 // the world's objects
  detail::MissionState check;
  bool over = false;
  std::string reason;
  std::function<void(const Simulation&)> after_turn;
  std::vector<Simulation::Hook> pre_step;
  std::vector<Simulation::Hook> post_step;
  Simulation* owner = nullptr;
  core::Turn max_turns;
  detail::ProgressWatch progress;
};

Simulation::Simulation(const Scenario& scenario, const RunOptions& options)
    : impl_(std::make_unique<Impl>(scenario, options)) {
  impl_->owner = this;
}

Simulation::~Simulation() = default;

std::optional<std::string> Simulation::findUnknownRobot(const Scenario& scenario,
                                                        const std::vector<FailureSpec>& failures) {
  for (const auto& f : failures) {
    bool known = false;
    for (const auto& a : scenario.agents.agents) {
      known = known || a.name == f.robot;
    }
    if (!known) {
      return f.robot;
    }
  }
  return std::nullopt;
}

bool Simulation::step() {
  return impl_->step();
}

RunSummary Simulation::run() {
  while (step()) {
  }
  return summary();
}

bool Simulation::finished() const {
  return impl_->over;
}
RunSummary Simulation::summary() const {
  return impl_->summary();
}
const physics::World& Simulation::world() const {
  return impl_->world;
}
const std::vector<DeliveryRecord>& Simulation::deliveries() const {
  return impl_->deliveries;
}
void Simulation::recordDeliveries(bool on) {
  impl_->record_deliveries = on;
  impl_->observeRadio();
  if (!on) {
    impl_->deliveries = {};
  }
}
core::Turn Simulation::turn() const {
  return impl_->world.turn();
}
int Simulation::tasksAchieved() const {
  return impl_->metrics.tasksAchieved();
}
int Simulation::itemsDone() const {
  return impl_->check.placed;
}
int Simulation::itemsTotal() const {
  return impl_->items_total;
}

std::vector<RobotState> Simulation::robots() const {
  std::vector<RobotState> out;
  for (const auto& r : impl_->robots) {
    RobotState s;
    s.name = r->name();
    s.type = r->def().type;
    s.id = r->id();
    s.failed = r->failed();
    if (r->executing()) {
      s.task = r->executing()->kind;
    }
    s.phase = std::string(r->phase());
    out.push_back(std::move(s));
  }
  return out;
}

void Simulation::setAfterTurn(std::function<void(const Simulation&)> hook) {
  impl_->after_turn = std::move(hook);
}

void Simulation::addPreStep(Hook hook) {
  impl_->pre_step.push_back(std::move(hook));
}

void Simulation::addPostStep(Hook hook) {
  impl_->post_step.push_back(std::move(hook));
}

bool Simulation::failRobot(const std::string& name) {
  const auto it = impl_->by_name.find(name);
  return it != impl_->by_name.end() && impl_->setFailed(*it->second, true);
}

bool Simulation::recoverRobot(const std::string& name) {
  const auto it = impl_->by_name.find(name);
  return it != impl_->by_name.end() && impl_->setFailed(*it->second, false);
}

}  // namespace collbing::app
