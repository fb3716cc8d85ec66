// The seam between the simulator and the mission it runs. Simulation (the turn), the scenario
// loader, the robots and the central planner know nothing of an application's vocabulary (its
// objects, structures, goal names, capabilities): they ask the run's Application. Each
// application is one folder of apps/src/ (the object construction application:
// apps/src/construction/) and one line of apps/src/applications.cpp; see docs/architecture.md,
// "Applications".
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "collbing/app/applications.h"
#include "collbing/app/cost_functions.h"
#include "collbing/app/scenario.h"
#include "collbing/capabilities/registry.h"
#include "collbing/core/task.h"
#include "collbing/physics/world.h"
#include "collbing/plans/plan.h"
#include "collbing/plans/registry.h"

namespace collbing::app::detail {

class Allocator;
class FailureSchedule;
class Robot;

/// The oracle's verdict on the world after a turn.
struct MissionState {
  bool complete = false;
  /// Units of the mission's work done and in place (construction: the finished part of the
  /// tower; foraging: the items in a nest); the summary's items_done and part of the
  /// no-progress watch.
  int placed = 0;
  /// Why the mission is not complete (empty when it is); the turn limit's reason quotes it.
  std::string missing;
};

class Application {
 public:
  virtual ~Application() = default;

  // --- The scenario -----------------------------------------------------------------------
  /// The configuration files of a scenario, for the built-in defaults.
  enum class ConfigFile { kEnvironment, kAgents, kCosts, kGoals, kRoles };
  struct BuiltinConfig {
    std::string name;       ///< How messages call it, e.g. "<built-in CollBingGoals.xml>".
    std::string_view text;  ///< The file's text.
  };
  /// The built-in text of `file`, used when a ScenarioFiles path is empty.
  virtual BuiltinConfig builtinConfig(ConfigFile file) const = 0;
  /// The plans achieving the application's leaf goals (checked at load, made by the robots).
  virtual const plans::PlanRegistry& plans() const = 0;
  /// The cost functions the cost-function file may name.
  virtual const CostFunctionRegistry& costFunctions() const = 0;
  /// What the cost functions are made with.
  virtual CostSettings costSettings(const Scenario& scenario, std::uint64_t seed) const = 0;
  /// What the environment file calls the application's object kinds and zones.
  virtual physics::EnvironmentVocabulary environmentVocabulary() const = 0;
  /// The capabilities its agents file may name and how each is built for a robot: the base
  /// ones (caps::CapabilityRegistry::base()) and its own (prods, zone statuses, ...).
  virtual const caps::CapabilityRegistry& capabilities() const = 0;
  /// The run's turn limit when RunOptions::max_turns is not given.
  virtual core::Turn defaultMaxTurns(const Scenario& scenario) const = 0;

  // --- The robots -------------------------------------------------------------------------
  /// What a robot's plans know of the mission. `allocator()` is the robot's allocator, whose
  /// goals are what the robot knows of the team's (instances, knowsInstance); it may be called
  /// only once the robot is built.
  virtual std::unique_ptr<plans::MissionKnowledge> knowledge(
      const Scenario& scenario, std::function<const Allocator&()> allocator) const = 0;
  /// The goal events the plan of a non-auctioned leaf goal raises from the scenario alone, in
  /// order (construction: Load-scenario's loadX(n)). A team-wide planner raises them itself.
  virtual std::vector<std::pair<std::string, core::TaskParams>> setupEvents(
      const Scenario& scenario) const = 0;

  // --- The record phase (Simulation::step, 6) ---------------------------------------------
  /// The oracle: judges the physical outcome.
  virtual MissionState check(const physics::World& world) const = 0;
  /// Why the mission can no longer be completed, if that is certain (e.g. nobody alive, nor
  /// one the schedule will recover, can do what is left). `placed`: check()'s.
  virtual std::optional<std::string> whyImpossible(
      const physics::World& world, const std::vector<std::unique_ptr<Robot>>& robots,
      const FailureSchedule& schedule, int placed) const = 0;
  /// The run's reason when the no-progress watch saw nothing progress for `window` turns.
  virtual std::string whyStalled(const physics::World& world,
                                 const std::vector<std::unique_ptr<Robot>>& robots, int placed,
                                 core::Turn window) const = 0;
  /// How far `block` is from its place, m (0: in place): a block that comes closer than ever
  /// before is progress (ProgressWatch).
  virtual double objectPotential(const physics::World& world, physics::BlockId block) const = 0;
  /// The run's reason when for `window` turns nothing progressed but the searches (they swept
  /// new ground, but nothing was found, moved closer, placed or done).
  virtual std::string whySearchedOnly(const physics::World& world,
                                      const std::vector<std::unique_ptr<Robot>>& robots, int placed,
                                      core::Turn window) const = 0;
  /// Whether executing `task` is a search (a sweep of the search area whose new ground counts as
  /// progress; ProgressWatch::searching).
  virtual bool isSearch(const core::Task& task) const = 0;

  // --- What is drawn -------------------------------------------------------------------
  /// A structure the scene shows (the viewer's scene record and the frames).
  struct Structure {
    std::string record_name;  ///< Its name in the trace's scene record (docs/trace.md).
    std::string label;        ///< What a frame writes next to it.
    physics::StructureDef def;
  };
  /// The structures of `environment`, in drawing order.
  virtual std::vector<Structure> structures(const physics::EnvironmentDef& environment) const = 0;
  /// How frames show the application's object kinds and agent types, and what they call its
  /// progress (MissionState::placed) and the mission (the run summary). Colours are 0xRRGGBB (the
  /// frames' palette: docs/render.md).
  struct Appearance {
    struct Named {
      std::string name;   ///< The legend's word, e.g. "block A".
      char letter = '?';  ///< Drawn on an object of the kind.
      std::uint32_t rgb = 0;
    };
    /// How an agent type is drawn: the type's name in the agents file (AgentDef::type), the
    /// legend's word for it, its colour.
    struct AgentLook {
      std::string type;    ///< E.g. "ACAgent".
      std::string legend;  ///< E.g. "AC agent".
      std::uint32_t rgb = 0;
    };
    std::vector<Named> kinds;  ///< By object kind.
    /// By agent type name; a robot of a type not listed is drawn as the first (construction: a
    /// searcher).
    std::vector<AgentLook> agent_types;
    std::string progress;  ///< E.g. "blocks placed", "items delivered".
    std::string cell;      ///< The legend's word for a structure's cell.
    /// What the run summary calls the mission: "<mission> complete", e.g. "Tower".
    std::string mission;
  };
  virtual Appearance appearance() const = 0;
};

/// The agent types any agents file of `application` may name without declaring them: those its
/// built-in agents file declares (construction: the seed's SearcherAgent, ACAgent, BAgent).
std::vector<caps::AgentType> builtinAgentTypes(const Application& application);

/// Parses an agents file of `application` (text or, for `path`, the file): its capabilities
/// checked against application.capabilities(), its types declared or builtinAgentTypes().
caps::AgentsLoad parseAgentsOf(const Application& application, std::string_view xml,
                               std::string_view filename);
caps::AgentsLoad loadAgentsOf(const Application& application, const std::string& path);

/// The application a scenario names (Scenario::application; empty: the default). REQUIRES: the
/// name is registered (the scenario loader checks it).
std::unique_ptr<Application> makeApplication(std::string_view name);

}  // namespace collbing::app::detail
