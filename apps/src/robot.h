// One simulated robot of the object construction application: capabilities on the World, the
// plan runner (the execution component), and the allocator that decides what it executes.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "allocator.h"
#include "collbing/app/cost_functions.h"
#include "collbing/app/scenario.h"
#include "collbing/capabilities/radio.h"
#include "collbing/capabilities/simulated.h"
#include "collbing/core/random.h"
#include "collbing/organization/control_component.h"
#include "collbing/plans/plan.h"

namespace collbing::app::detail {

class Application;

/// Messages are shared, not copied per receiver: every copy of a broadcast is the same object.
using SharedMessage = std::shared_ptr<const RadioMessage>;
using Radio = caps::Radio<SharedMessage>;

/// What a robot reports to the simulation (for the trace and the metrics), and the messages it
/// puts on the radio.
class RobotEvents {
 public:
  virtual ~RobotEvents() = default;
  virtual void planStarted(const std::string& robot, const core::Task& task) = 0;
  virtual void planStopped(const std::string& robot, const core::Task& task,
                           std::string_view why) = 0;
  virtual void blockEvent(const std::string& robot, std::string_view what,
                          physics::BlockId block) = 0;
  virtual void goalEvent(const std::string& robot, const core::Task& task, std::string_view event,
                         const core::TaskParams& params) = 0;
  /// A plan raised the run of events event(param = first..last) in one go (one record).
  virtual void goalEvents(const std::string& robot, const core::Task& task, std::string_view event,
                          std::string_view param, int first, int last) = 0;
  /// `robot` (world id `from`) broadcasts `m` (a core::Message or an allocator's own).
  virtual void send(const std::string& robot, physics::RobotId from, SharedMessage m) = 0;
  /// Called before the robot's capabilities read or change world state that another robot's
  /// phase may change (block holders, grabs and drops, identification, structure occupancy);
  /// returns when the robot may (robot_stepper.h).
  virtual void awaitWorld() {}
  /// Declares that this robot's near accesses (awaitWorldNear) read or change world state only
  /// within `reach` m of its position (its blob finder: range plus tolerance). Called once, when
  /// the robot is made.
  virtual void reachesWithin(double reach) { (void)reach; }
  /// Called before the robot's capabilities read or change world state that only near accesses
  /// change (which blocks are identified), of objects within `radius` m of `at`; returns when
  /// the robot may: every earlier robot that could reach those objects has finished the phase
  /// (robot_stepper.h).
  virtual void awaitWorldNear(core::Vec2 at, double radius) {
    (void)at;
    (void)radius;
    awaitWorld();
  }
};

class Robot final : public org::ExecutionComponent,
                    public plans::GoalEvents,
                    public core::MessageOutput,
                    public core::Clock,
                    public core::CostFunction {
 public:
  struct Shared {
    physics::World& world;
    const Scenario& scenario;
    const core::CostFunction& costs;
    RobotEvents& events;
    std::uint64_t seed;
    core::LogConfig log;
    core::Observer* observer = nullptr;
    /// Gives the robot its allocator at the end of its construction; outlives the robot.
    TeamAllocator& allocator;
    /// The mission (what the plans know of it, which plan achieves a goal); outlives the robot.
    const Application& application;
  };
  Robot(const Shared& shared, const caps::AgentDef& def);
  ~Robot() override;

  const std::string& name() const { return def_.name; }
  const caps::AgentDef& def() const { return def_; }
  physics::RobotId id() const { return id_; }
  bool failed() const { return failed_; }
  /// The task whose plan runs, if any.
  const std::optional<core::Task>& executing() const { return task_; }
  std::string_view phase() const;
  /// Where the robot really is (an omniscient allocator's view).
  core::Vec2 truePosition() const { return world_.robotPosition(id_); }
  /// Metres travelled so far.
  double distance() const { return distance_; }
  /// Adds this turn's displacement to distance().
  void recordMotion();
  /// The capability scores of the agents file (OMACS possesses).
  org::Possesses scores() const;
  Allocator& allocator() { return *allocator_; }
  const Allocator& allocator() const { return *allocator_; }

  /// Sense and decide: the location and this turn's messages go to the allocator.
  void decide(const Inbox& inbox);
  /// Act: the plan ticks.
  void act();
  void fail();
  void recover();

  // org::ExecutionComponent
  void start(const core::Task& task, const org::Params& params) override;
  void stop(const core::Task& task) override;
  core::Turn estimate(const core::Task& task) override;
  // plans::GoalEvents
  void raise(std::string_view event, const core::TaskParams& params) override;
  void raiseRuns(const plans::GoalEventRuns& runs) override;
  // core::MessageOutput
  void broadcast(core::Message m) override;
  /// Sends an allocator's own message (one that is no core::Message).
  void send(SharedMessage m);
  // core::Clock
  core::Turn now() const override { return world_.turn(); }
  // core::CostFunction: the scenario's cost functions, except that this robot's own costs
  // see the object of the task it executes where its plan knows it is, not where the task
  // says it was found (a robot carrying a block away from that spot is not farther from its
  // work, and must not lose its task to a robot standing there).
  double getCost(const core::Task& task, const core::CostContext& context) const override;
  /// The mission's getCosts, with getCost's own price for this robot's pairs about the task it
  /// executes.
  void getCosts(std::span<const core::Task* const> tasks,
                std::span<const core::CostContext> contexts, std::span<double> out) const override;

 private:
  void endPlan(std::string_view why);

  physics::World& world_;
  const Scenario& scenario_;
  RobotEvents& events_;
  const core::CostFunction& costs_;
  caps::AgentDef def_;
  physics::RobotId id_;
  caps::RobotCapabilities caps_;
  std::unique_ptr<caps::Prod> traced_prod_;
  std::unique_ptr<caps::BlobFinder> blob_finder_;                   // ordered (robot_stepper.h)
  std::vector<std::unique_ptr<caps::StructureStatus>> structures_;  // ordered, one per zone
  core::Rng rng_;
  plans::PlanEnv env_;
  std::unique_ptr<plans::Plan> plan_;
  std::unique_ptr<plans::Plan> idle_;  ///< Runs while no task's plan does.
  std::optional<core::Task> task_;
  bool failed_ = false;
  core::Vec2 last_position_;
  double distance_ = 0.0;
  const Application& application_;
  std::unique_ptr<plans::MissionKnowledge> knowledge_;  // the application's, for the plans
  std::unique_ptr<Allocator> allocator_;  // last: made from this robot, destroyed first
};

class FailureSchedule;

/// Whether some robot of `robots` has `capability` and is alive at `turn` or will recover
/// after it: the question every application's impossibility rules ask.
bool someRobotCan(const std::vector<std::unique_ptr<Robot>>& robots,
                  const FailureSchedule& schedule, core::Turn turn, std::string_view capability);

}  // namespace collbing::app::detail
