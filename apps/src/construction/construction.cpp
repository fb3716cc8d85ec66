// The object construction application (the seed report's section 3): blocks A, B and C found in
// the search area and built into one tower on the building site, B and C by way of their own
// towers. Its goal and role models, cost functions, agents and environment are the files of
// configs/; its plans are plans.cpp, its vocabulary collbing/app/construction/vocabulary.h; its
// oracle is oracle.cpp, its impossibility rules and reasons mission_end.cpp (both in this folder).
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "allocator.h"
#include "application.h"
#include "collbing/app/construction/oracle.h"
#include "collbing/app/construction/vocabulary.h"
#include "collbing/app/simulation.h"
#include "collbing/capabilities/default_configs.h"
#include "mission_end.h"
#include "plans.h"

namespace collbing::app::detail {

namespace {

constexpr std::array<construction::BlockType, 3> kTypes = {
    construction::BlockType::A, construction::BlockType::B, construction::BlockType::C};

/// The blocks of each type in the scenario (the seed's LoadScenarioPlan reads them from the
/// environment), how many of a type the team has found (the Push-object-X goals the robot's
/// allocator knows) and which blocks its goals are about (Push-object-X and Add-object-X by
/// their object parameter), and which blocks it believes placed on the building (placed()).
class ConstructionKnowledge final : public construction::ConstructionKnowledge {
 public:
  ConstructionKnowledge(const Scenario& scenario, std::function<const Allocator&()> allocator)
      : allocator_(std::move(allocator)) {
    const auto spec = [&](std::string_view kind, char type) {
      return scenario.goals.find(std::string(kind) + type).value_or(static_cast<org::SpecId>(-1));
    };
    for (construction::BlockType t : kTypes) {
      const auto i = static_cast<std::size_t>(t);
      const char type = static_cast<char>('A' + static_cast<int>(t));
      push_specs_[i] = spec("Push-object-", type);
      add_specs_[i] = spec("Add-object-", type);
      totals_[i] = scenario.environment.count(t);
      for (const char* kind :
           {t == construction::BlockType::A ? "Push-object-" : "Add-object-", "Replace-object-"}) {
        // A user's goal model may have no Replace-object-X goals (or none of these).
        if (const auto id = scenario.goals.find(std::string(kind) + type)) {
          placing_specs_[i].push_back(*id);
        }
      }
    }
  }
  int total(physics::ObjectKind type) const override { return totals_[type.value]; }
  /// The distinct blocks of `type` that Push tasks are about, not the Push tasks: with a bounded
  /// radio range a searcher that never heard of a block's Push task reports the block again
  /// (FindObjectPlan, kReportAgainTurns), and the second task for it is no second block. Counted
  /// again only when a Push task was created since (instances are never deleted and keep their
  /// parameters), so the searchers' per-turn question stays cheap.
  int found(physics::ObjectKind type) const override {
    const std::size_t i = type.value;
    const Allocator& a = allocator_();
    const std::size_t n = a.instances(push_specs_[i]);
    if (n != counted_[i]) {
      counted_[i] = n;
      distinct_[i] = static_cast<int>(a.distinctInstances(push_specs_[i], "object"));
    }
    return distinct_[i];
  }
  bool covered(physics::ObjectKind type, physics::BlockId block) const override {
    const std::size_t i = type.value;
    const std::string object = std::to_string(block.value);
    const Allocator& a = allocator_();
    return a.knowsInstance(push_specs_[i], "object", object) ||
           a.knowsInstance(add_specs_[i], "object", object);
  }
  /// Every goal placing the block on the building that the allocator knows (Push-object-A or
  /// Add-object-B/C, and Replace-object-X) is achieved, and there is at least one. Asked only
  /// for blocks the sonar sees near the building and out of its cells (DeliverPlan).
  std::optional<construction::BlockType> placed(physics::BlockId block) const override {
    const std::string object = std::to_string(block.value);
    const Allocator& a = allocator_();
    for (construction::BlockType t : kTypes) {
      bool known = false, all_achieved = true;
      for (const org::SpecId spec : placing_specs_[static_cast<std::size_t>(t)]) {
        a.forEachInstance(spec, [&](const org::InstanceGoal& g) {
          const auto it = g.params.find("object");
          if (it == g.params.end() || it->second != object || g.state == org::GoalState::kRemoved) {
            return true;
          }
          known = true;
          all_achieved = g.state == org::GoalState::kAchieved;
          return all_achieved;
        });
        if (!all_achieved) {
          break;
        }
      }
      if (known) {
        return all_achieved ? std::optional(t) : std::nullopt;  // a block has one type
      }
    }
    return std::nullopt;
  }

 private:
  std::function<const Allocator&()> allocator_;
  /// The goals that place a block of each type on the building (placed()).
  std::array<std::vector<org::SpecId>, 3> placing_specs_;
  std::array<org::SpecId, 3> push_specs_{};  // Push-object-A/B/C spec ids (found(), covered())
  std::array<org::SpecId, 3> add_specs_{};   // Add-object-A/B/C spec ids (covered()); none for A
  std::array<int, 3> totals_{};              // blocks of each type in the scenario (total())
  mutable std::array<std::size_t, 3> counted_{};  // Push instances when distinct_ was counted
  mutable std::array<int, 3> distinct_{};         // distinct Push objects then (found())
};

class Construction final : public Application {
 public:
  BuiltinConfig builtinConfig(ConfigFile file) const override {
    switch (file) {
      case ConfigFile::kEnvironment:
        return {builtinName("CollBingEnvironment.xml"), caps::defaultEnvironmentXml()};
      case ConfigFile::kAgents:
        return {builtinName("CollBing-Agents.xml"), caps::defaultAgentsXml()};
      case ConfigFile::kCosts:
        return builtin("CollBing-CostFunctions.xml");
      case ConfigFile::kGoals:
        return builtin("CollBingGoals.xml");
      case ConfigFile::kRoles:
        return builtin("CollBingRoles.xml");
    }
    return {};
  }
  const plans::PlanRegistry& plans() const override { return construction::planRegistry(); }
  const CostFunctionRegistry& costFunctions() const override {
    return CostFunctionRegistry::builtin();
  }
  CostSettings costSettings(const Scenario& scenario, std::uint64_t seed) const override {
    return CostSettings{scenario.environment.zone(construction::kBuilding).cellCentre(0), seed};
  }
  physics::EnvironmentVocabulary environmentVocabulary() const override {
    return construction::environmentVocabulary();
  }
  /// The base capabilities, the two prods and the three status capabilities.
  const caps::CapabilityRegistry& capabilities() const override {
    using construction::BlockType;
    static const caps::CapabilityRegistry r = [] {
      caps::CapabilityRegistry reg = caps::CapabilityRegistry::base();
      reg.addProd("ACProd", "a prod holding blocks A and C", {BlockType::A, BlockType::C});
      reg.addProd("BProd", "a prod holding blocks B", {BlockType::B});
      reg.addZoneStatus("BuildingStatus", "the building site's cells and blocks",
                        construction::kBuilding);
      reg.addZoneStatus("ObjectBTowerStatus", "the B tower's cells and blocks",
                        construction::kBTower);
      reg.addZoneStatus("ObjectCTowerStatus", "the C tower's cells and blocks",
                        construction::kCTower);
      return reg;
    }();
    return r;
  }
  /// An A block: its distance to the building's row; a B or C block: to its tower's row, then
  /// from the tower to the building (from its tower on, the distance to the building).
  double objectPotential(const physics::World& world, physics::BlockId block) const override {
    using construction::BlockType;
    const auto& building = world.zone(construction::kBuilding);
    const physics::Vec2 p = world.blockPosition(block);
    if (!world.holder(block) && building.cellOf(p)) {
      return 0.0;
    }
    const BlockType t = world.objectKind(block);
    if (t == BlockType::A) {
      return building.distanceToRow(p);
    }
    const auto& tower =
        world.zone(t == BlockType::B ? construction::kBTower : construction::kCTower);
    if (!world.holder(block) && tower.cellOf(p)) {
      return building.distanceToRow(p);
    }
    return tower.distanceToRow(p) + building.distanceToRow(tower.cellCentre(0));
  }

  /// kBaseMaxTurns x (blocks / 7) x (sqrt(arena area) / 20 m) x (4 / constructors), rounded up
  /// to a whole thousand and never below kBaseMaxTurns; constructors have ACProd or BProd.
  core::Turn defaultMaxTurns(const Scenario& scenario) const override {
    const auto& env = scenario.environment;
    int constructors = 0;
    for (const auto& a : scenario.agents.agents) {
      constructors += (a.has("ACProd") || a.has("BProd")) ? 1 : 0;
    }
    const double blocks = static_cast<double>(env.blocks.size());
    const double side = std::sqrt(env.arena_width * env.arena_height);
    const double scaled = kBaseMaxTurns * (blocks / 7.0) * (side / 20.0) *
                          (4.0 / static_cast<double>(std::max(1, constructors)));
    const double rounded = std::ceil(scaled / 1000.0 - 1e-9) * 1000.0;
    return std::max<core::Turn>(kBaseMaxTurns, static_cast<core::Turn>(std::min(rounded, 1e9)));
  }

  std::unique_ptr<plans::MissionKnowledge> knowledge(
      const Scenario& scenario, std::function<const Allocator&()> allocator) const override {
    return std::make_unique<ConstructionKnowledge>(scenario, std::move(allocator));
  }

  /// Load-scenario's events: loadA(n) for n = 1..count(A), then loadB(n), then loadC(n).
  std::vector<std::pair<std::string, core::TaskParams>> setupEvents(
      const Scenario& scenario) const override {
    std::vector<std::pair<std::string, core::TaskParams>> out;
    for (construction::BlockType t : kTypes) {
      const std::string event = std::string("load") + static_cast<char>('A' + static_cast<int>(t));
      for (int n = 1; n <= scenario.environment.count(t); ++n) {
        out.push_back({event, {{"n", std::to_string(n)}}});
      }
    }
    return out;
  }

  MissionState check(const physics::World& world) const override {
    const MissionCheck c = checkMission(world);
    return {c.complete, c.placed, c.missing};
  }
  std::optional<std::string> whyImpossible(const physics::World& world,
                                           const std::vector<std::unique_ptr<Robot>>& robots,
                                           const FailureSchedule& schedule,
                                           int placed) const override {
    return detail::whyImpossible(world, robots, schedule, placed);
  }
  std::string whyStalled(const physics::World& world,
                         const std::vector<std::unique_ptr<Robot>>& robots, int placed,
                         core::Turn window) const override {
    return "no progress for " + std::to_string(window) +
           " turns (no block came closer to its place, none was found or placed, no task "
           "reached a new state, no search covered new ground): " +
           describeStuck(world, robots, placed, 0b111);
  }
  std::string whySearchedOnly(const physics::World& world,
                              const std::vector<std::unique_ptr<Robot>>& robots, int placed,
                              core::Turn window) const override {
    return "nothing but searching for " + std::to_string(window) +
           " turns (the searches swept on, but no block was found, came closer to its place or "
           "was placed, and no other task reached a new state): " +
           describeStuck(world, robots, placed, 0b111);
  }
  /// A Find-object-X task: its plan sweeps the search area.
  bool isSearch(const core::Task& task) const override { return task.kind.rfind("Find-", 0) == 0; }

  /// Blocks A, B, C in Okabe-Ito orange, blue and bluish green; searchers yellow, AC agents
  /// reddish purple, B agents sky blue.
  Appearance appearance() const override {
    return {{{"block A", 'A', 0xE69F00}, {"block B", 'B', 0x0072B2}, {"block C", 'C', 0x009E73}},
            {{"SearcherAgent", "Searcher", 0xF0E442},
             {"ACAgent", "AC agent", 0xCC79A7},
             {"BAgent", "B agent", 0x56B4E9}},
            "blocks placed",
            "site / tower cell",
            "Tower"};
  }

  std::vector<Structure> structures(const physics::EnvironmentDef& env) const override {
    return {{"building", "building site", env.zone(construction::kBuilding)},
            {"B tower", "B tower", env.zone(construction::kBTower)},
            {"C tower", "C tower", env.zone(construction::kCTower)}};
  }

 private:
  static std::string builtinName(std::string_view file) {
    return "<built-in " + std::string(file) + ">";
  }
  static BuiltinConfig builtin(std::string_view file) {
    return {builtinName(file), app::builtinConfig(file)};
  }
};

}  // namespace

ApplicationRegistry::Entry constructionApplication() {
  return {"construction",
          "object construction (the seed's mission): find blocks A, B and C and build them into "
          "one tower, A below B below C",
          [] { return std::unique_ptr<Application>(std::make_unique<Construction>()); }};
}

}  // namespace collbing::app::detail
