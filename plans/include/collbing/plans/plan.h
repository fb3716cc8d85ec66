// Plans: one preemptable state machine per leaf goal of an application (the applications' plans
// live in their folders: apps/src/construction/plans.cpp, apps/src/foraging/plans.cpp). A plan
// sees the world only through the robot's capability interfaces (never Box2D), raises goal
// events through GoalEvents, and asks MissionKnowledge what the robot knows of the mission.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "collbing/capabilities/blob_finder.h"
#include "collbing/capabilities/clock.h"
#include "collbing/capabilities/interfaces_by_type.h"
#include "collbing/capabilities/location.h"
#include "collbing/capabilities/movement.h"
#include "collbing/capabilities/prod.h"
#include "collbing/capabilities/sonar.h"
#include "collbing/capabilities/structure_status.h"
#include "collbing/core/random.h"
#include "collbing/core/task.h"
#include "collbing/physics/geometry.h"
#include "collbing/plans/parameters.h"

namespace collbing::plans {

using core::Vec2;

enum class PlanStatus {
  kRunning,       ///< Not done yet: tick again next turn.
  kAchieved,      ///< The goal is achieved.
  kUnachievable,  ///< This robot cannot achieve the goal (e.g. its prod cannot hold the block).
};

std::string_view nameOf(PlanStatus s);

/// The capabilities a plan may use; a null member means the robot lacks it.
struct PlanCapabilities {
  caps::Movement* movement = nullptr;
  caps::Location* location = nullptr;
  caps::Sonar* sonar = nullptr;
  caps::BlobFinder* blob_finder = nullptr;
  caps::Prod* prod = nullptr;
  caps::Clock* clock = nullptr;
  /// Every zone status the robot has, indexed by zone (the application's order,
  /// its capability registry's zone statuses); null where it lacks one. An application's plans name
  /// their zones by index (construction::kBuilding, foraging::kNest).
  std::vector<caps::StructureStatus*> zones;

  /// Capabilities of interfaces beyond these, by interface type (an application's own:
  /// RobotCapabilities::by_type, collbing/capabilities/interfaces_by_type.h).
  caps::InterfaceTable by_type;

  /// The status of `zone`, or null when the robot lacks it.
  caps::StructureStatus* zone(caps::ZoneId zone) const {
    return zone.value < zones.size() ? zones[zone.value] : nullptr;
  }
  /// The robot's capability of interface `I`, or null when it lacks it: a base interface's own
  /// member (no look-up), any other from by_type.
  template <class I>
  I* get() const {
    if constexpr (std::is_same_v<I, caps::Movement>) {
      return movement;
    } else if constexpr (std::is_same_v<I, caps::Location>) {
      return location;
    } else if constexpr (std::is_same_v<I, caps::Sonar>) {
      return sonar;
    } else if constexpr (std::is_same_v<I, caps::BlobFinder>) {
      return blob_finder;
    } else if constexpr (std::is_same_v<I, caps::Prod>) {
      return prod;
    } else if constexpr (std::is_same_v<I, caps::Clock>) {
      return clock;
    } else {
      return by_type.find<I>();
    }
  }
};

/// What the robot knows about the mission, by object kind (the world's kind index; the
/// application names them): the scenario's object counts (the seed's LoadScenarioPlan reads
/// them from the environment) and, from its own organization replica (its own plans' events and
/// what it heard by radio, never the world), how many distinct objects of a kind the team has
/// found so far and which objects the team's tasks are about.
class MissionKnowledge {
 public:
  virtual ~MissionKnowledge() = default;
  virtual int total(caps::ObjectKind kind) const = 0;
  virtual int found(caps::ObjectKind kind) const = 0;
  /// Whether a task this robot knows of is about `object` of kind `kind` (construction: a
  /// Push-object-X or Add-object-X goal whose object is `object`). An object some searcher
  /// identified that no known task covers was reported by a robot that died, or its report was
  /// lost (construction's Find-object-X reports it again).
  virtual bool covered(caps::ObjectKind kind, caps::BlockId object) const = 0;
};

/// A run of goal events with one parameter counting up, raised in one go: event(param = first),
/// event(param = first + 1), ..., event(param = last); none when last < first.
struct GoalEventRun {
  std::string event;
  std::string param;
  int first = 1;
  int last = 0;
};
using GoalEventRuns = std::vector<GoalEventRun>;

/// Where plans raise goal events (foundA, adjacentB, loadA, ...) for the task they execute.
class GoalEvents {
 public:
  virtual ~GoalEvents() = default;
  virtual void raise(std::string_view event, const core::TaskParams& params) = 0;
  /// raise() for each event of `runs`, in order; a robot may hand them on in one go, without
  /// making each event (every replica that raises the same runs shares what they create, and
  /// the trace holds one record per run: docs/performance.md).
  virtual void raiseRuns(const GoalEventRuns& runs) {
    for (const GoalEventRun& r : runs) {
      for (int v = r.first; v <= r.last; ++v) {
        raise(r.event, {{r.param, std::to_string(v)}});
      }
    }
  }
};

/// A delivery plan that makes no progress for this many turns (its block gets no closer to its
/// cell, and it holds nothing it did not hold before) gives up and reports its task
/// unachievable, so that DEMiR-CF auctions it again. Waiting for a gate or for a free cell does
/// not count. 1,200 turns is two minutes at 0.1 s a turn: several times a delivery across the
/// default arena, far less than a run.
inline constexpr int kNoProgressTurns = 1200;
/// A delivery plan that cannot see its block searches rings around where it last saw it for at
/// most this many turns (rings out to about 8 m), then reports the block unreachable.
inline constexpr int kSearchTurns = 2000;
/// A searcher that sees a block of its type that someone identified before, but that no task
/// it knows of covers, reports the block again once it has stayed so for this many turns since
/// it first saw it (the finder died with its report, or the report was lost). Long enough that
/// a report that did get out reaches it first: a DEMiR-CF task nobody executes is auctioned
/// again every 25 turns and an executed one announced every 5, so 40 chances at least; all 40
/// lost at loss 0.75 is 1 in 100,000.
inline constexpr int kReportAgainTurns = 1000;

/// Numbers plans need about the body and the world. Units: m, m/s, turns.
struct PlanSettings {
  double turn_seconds = 0.1;
  double robot_radius = 0.25;
  double block_size = 0.4;
  double cruise_speed = 0.8;  ///< Travel speed, m/s.
  double dock_speed = 0.25;   ///< Speed of the last approach to a block or a cell, m/s.
  double avoid_radius = 0.6;  ///< Obstacles closer than this (edge to edge) push the robot away.
  int stall_turns = 60;       ///< No progress for this long: take a detour.
  int detour_turns = 15;      ///< Length of a detour.
  int give_up_turns = kNoProgressTurns;  ///< No progress for this long: report unachievable.
  int search_turns = kSearchTurns;       ///< Block not seen for this long: report unachievable.
  physics::Rect search_area;             ///< Where searchers wander.
  physics::Rect arena;                   ///< Where robots may go.
};

/// Everything a plan is built with. Pointers must outlive the plan.
struct PlanEnv {
  PlanCapabilities caps;
  MissionKnowledge* knowledge = nullptr;
  GoalEvents* events = nullptr;
  core::Rng* rng = nullptr;  ///< This robot's plan random stream (wander targets).
  PlanSettings settings;
};

/// One leaf goal's behaviour. Lifecycle: start(task) once, tick() once per turn until it
/// returns something other than kRunning, halt() when DEMiR-CF cancels or reassigns the task.
class Plan {
 public:
  virtual ~Plan() = default;
  /// Begins work on `task` (its parameters are the instance goal's): converts the parameters
  /// the plan declared (PlanEntry::params) to their types and calls start(task, args).
  void start(const core::Task& task) { start(task, PlanArgs(declared_, task.params)); }
  /// Begins work on `task` with its declared parameters typed.
  virtual void start(const core::Task& task, const PlanArgs& args) = 0;
  virtual PlanStatus tick() = 0;
  /// Stops at once: motion stops and a held block is dropped where it is.
  virtual void halt() = 0;
  /// Turns still needed, by the plan's own reckoning.
  virtual core::Turn estimateRemaining() const = 0;
  /// A short label of what the plan is doing (for traces and frames).
  virtual std::string_view phase() const = 0;
  /// Where the object the task is about is now, as far as the plan knows, for a robot at
  /// `robot`: where the plan last saw it, or `robot` once the robot holds it. Empty when the
  /// task is about no object. (The task's parameters say where it was when the task was made.)
  virtual std::optional<core::Vec2> objectPosition(core::Vec2 robot) const {
    (void)robot;
    return std::nullopt;
  }

 private:
  friend class PlanRegistry;
  std::vector<ParamDecl> declared_;  ///< Set by PlanRegistry::make.
};

/// What a robot runs while it has no task: it keeps clear of the structures' delivery lanes
/// (plans/src/idle.cpp).
std::unique_ptr<Plan> makeIdlePlan(const PlanEnv& env);

}  // namespace collbing::plans
