// The foraging application: robots find items of two kinds, food and ore, in the search area
// and carry them into the nest. Every robot with a Gripper can carry food; ore needs a
// HeavyGripper, which only some robots have, so the OMACS roles decide who may carry what. The
// goal model's Collect-food precedes Carry-ore: ore is found from the start, but no ore is
// carried before every food item is in the nest. Its plans are plans.cpp, its built-in configs
// configs.cpp (both in this folder). See docs/foraging.md.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>

#include "application.h"
#include "collbing/app/simulation.h"
#include "collbing/configio/numbers.h"
#include "failure_schedule.h"
#include "plans.h"
#include "robot.h"

namespace collbing::app::detail {

std::string_view foragingConfig(Application::ConfigFile file);

namespace {

using foraging::kFood;
using foraging::kNest;
using foraging::kOre;

/// What a robot knows: the items of each kind in the scenario, how many of a kind the team has
/// found (the Carry-X goals its allocator knows) and which items its goals are about (Carry-X by
/// its object parameter), by kind (food 0, ore 1).
class ForagingKnowledge final : public foraging::ForagingKnowledge {
 public:
  ForagingKnowledge(const Scenario& scenario, std::function<const Allocator&()> allocator)
      : allocator_(std::move(allocator)) {
    for (const char* g : {"Carry-food", "Carry-ore"}) {
      carry_specs_.push_back(scenario.goals.find(g).value_or(static_cast<org::SpecId>(-1)));
    }
    return_food_ = scenario.goals.find("Return-food");
    totals_ = {scenario.environment.count(kFood), scenario.environment.count(kOre)};
  }
  int total(physics::ObjectKind kind) const override {
    return kind.value < 2 ? totals_[kind.value] : 0;
  }
  /// The distinct items of `kind` Carry tasks are about (a searcher that never heard of an
  /// item's task reports it again: construction's found()), counted again only when a Carry task
  /// was created since.
  int found(physics::ObjectKind kind) const override {
    if (kind.value >= 2) {
      return 0;
    }
    const Allocator& a = allocator_();
    const std::size_t n = a.instances(carry_specs_[kind.value]);
    if (n != counted_[kind.value]) {
      counted_[kind.value] = n;
      distinct_[kind.value] =
          static_cast<int>(a.distinctInstances(carry_specs_[kind.value], "object"));
    }
    return distinct_[kind.value];
  }
  bool covered(physics::ObjectKind kind, physics::BlockId item) const override {
    return kind.value < 2 && allocator_().knowsInstance(carry_specs_[kind.value], "object",
                                                        std::to_string(item.value));
  }
  std::vector<Item> delivered() const override {
    // object -> (kind, whether every Carry goal for it is achieved)
    std::map<std::uint32_t, std::pair<physics::ObjectKind, bool>> items;
    // Carry-food, Carry-ore, then Return-food (food).
    std::vector<std::pair<org::SpecId, physics::ObjectKind>> specs = {{carry_specs_[0], kFood},
                                                                      {carry_specs_[1], kOre}};
    if (return_food_) {
      specs.emplace_back(*return_food_, kFood);
    }
    for (const auto& spec_kind : specs) {
      const physics::ObjectKind kind = spec_kind.second;  // a lambda may not capture a binding
      allocator_().forEachInstance(spec_kind.first, [&](const org::InstanceGoal& g) {
        const auto it = g.params.find("object");
        const auto object =
            it == g.params.end() ? std::nullopt : configio::parseInteger(it->second);
        if (!object || *object < 0 || g.state == org::GoalState::kRemoved) {
          return true;
        }
        auto [at, fresh] = items.try_emplace(static_cast<std::uint32_t>(*object), kind, true);
        at->second.second = at->second.second && g.state == org::GoalState::kAchieved;
        return true;
      });
    }
    std::vector<Item> out;
    for (const auto& [object, v] : items) {
      if (v.second) {
        out.push_back({object, v.first});
      }
    }
    return out;
  }

 private:
  std::function<const Allocator&()> allocator_;
  std::vector<org::SpecId> carry_specs_;
  std::optional<org::SpecId> return_food_;  ///< A user's goal model may have none.
  std::array<int, 2> totals_{};
  mutable std::array<std::size_t, 2> counted_{};  // Carry instances when distinct_ was counted
  mutable std::array<int, 2> distinct_{};         // distinct Carry objects then (found())
};

/// The item to the nest's cell 0, m: the foraging cost of Carry-X is the way to the item and
/// on to the nest.
class DistanceViaNestCost final : public core::CostFunction {
 public:
  explicit DistanceViaNestCost(CostSettings s) : s_(s) {}
  double getCost(const core::Task& task, const core::CostContext& c) const override {
    const auto x = task.params.find("x");
    const auto y = task.params.find("y");
    if (x == task.params.end() || y == task.params.end()) {
      return 1e9;
    }
    const auto ix = configio::parseReal(x->second);
    const auto iy = configio::parseReal(y->second);
    if (!ix || !iy) {
      return 1e9;
    }
    const core::Vec2 item{*ix, *iy};
    return core::distance(c.location, item) + core::distance(item, s_.building) +
           (c.current_task != nullptr ? s_.busy_penalty : 0.0);
  }

 private:
  CostSettings s_;
};

template <class C>
std::unique_ptr<core::CostFunction> makeCost(const CostSettings& s) {
  return std::make_unique<C>(s);
}

bool inNest(const physics::World& world, physics::BlockId b) {
  return !world.holder(b) && world.zone(kNest).cellOf(world.blockPosition(b)).has_value();
}

class Foraging final : public Application {
 public:
  BuiltinConfig builtinConfig(ConfigFile file) const override {
    static constexpr std::array<const char*, 5> kNames = {
        "ForagingEnvironment.xml", "Foraging-Agents.xml", "Foraging-CostFunctions.xml",
        "ForagingGoals.xml", "ForagingRoles.xml"};
    return {"<built-in foraging/" + std::string(kNames[static_cast<std::size_t>(file)]) + ">",
            foragingConfig(file)};
  }
  const plans::PlanRegistry& plans() const override { return foraging::planRegistry(); }
  const CostFunctionRegistry& costFunctions() const override {
    static const CostFunctionRegistry r = [] {
      CostFunctionRegistry reg;
      reg.add({"DistanceViaNestCost",
               "distance from the agent to the item (x, y), then on to the nest",
               &makeCost<DistanceViaNestCost>});
      for (const auto& e : CostFunctionRegistry::builtin().entries()) {
        if (e.name == "RandomCost") {
          reg.add(e);
        }
      }
      return reg;
    }();
    return r;
  }
  CostSettings costSettings(const Scenario& scenario, std::uint64_t seed) const override {
    return CostSettings{scenario.environment.zone(kNest).cellCentre(0), seed};
  }
  physics::EnvironmentVocabulary environmentVocabulary() const override {
    return {{"food", "ore"}, {{"nest", {}}}};
  }
  /// The base capabilities, the two grippers (a robot with both holds either) and the nest's
  /// status.
  const caps::CapabilityRegistry& capabilities() const override {
    static const caps::CapabilityRegistry r = [] {
      caps::CapabilityRegistry reg = caps::CapabilityRegistry::base();
      reg.addProd("Gripper", "a gripper holding food", {kFood});
      reg.addProd("HeavyGripper", "a gripper holding ore", {kOre});
      reg.addZoneStatus("NestStatus", "the nest's cells and items", kNest);
      return reg;
    }();
    return r;
  }
  double objectPotential(const physics::World& world, physics::BlockId block) const override {
    return inNest(world, block) ? 0.0 : world.zone(kNest).distanceToRow(world.blockPosition(block));
  }
  core::Turn defaultMaxTurns(const Scenario&) const override { return 12000; }

  std::unique_ptr<plans::MissionKnowledge> knowledge(
      const Scenario& scenario, std::function<const Allocator&()> allocator) const override {
    return std::make_unique<ForagingKnowledge>(scenario, std::move(allocator));
  }
  /// Survey's events: loadFood(n) for n = 1..items of food, then loadOre(n).
  std::vector<std::pair<std::string, core::TaskParams>> setupEvents(
      const Scenario& scenario) const override {
    std::vector<std::pair<std::string, core::TaskParams>> out;
    for (const physics::ObjectKind k : {kFood, kOre}) {
      for (int n = 1; n <= scenario.environment.count(k); ++n) {
        out.push_back({std::string("load") + foraging::eventName(k), {{"n", std::to_string(n)}}});
      }
    }
    return out;
  }

  /// Complete when every item lies, not held, in the nest.
  MissionState check(const physics::World& world) const override {
    MissionState s;
    const int total = static_cast<int>(world.blockCount());
    for (const physics::BlockId b : world.blocks()) {
      s.placed += inNest(world, b) ? 1 : 0;
    }
    s.complete = s.placed == total;
    if (!s.complete) {
      s.missing = std::to_string(total - s.placed) + " of " + std::to_string(total) +
                  " items not in the nest";
    }
    return s;
  }
  /// Impossible when a kind has items outside the nest and no robot alive (or recovering) has
  /// its gripper, or nobody can search any more.
  std::optional<std::string> whyImpossible(const physics::World& world,
                                           const std::vector<std::unique_ptr<Robot>>& robots,
                                           const FailureSchedule& schedule, int) const override {
    const auto can = [&](const char* capability) {
      return someRobotCan(robots, schedule, world.turn(), capability);
    };
    int left[2] = {0, 0};
    for (const physics::BlockId b : world.blocks()) {
      if (!inNest(world, b)) {
        ++left[world.objectKind(b).value];
      }
    }
    if (left[0] > 0 && !can("Gripper")) {
      return std::to_string(left[0]) + " food items left and no living robot has a Gripper";
    }
    if (left[1] > 0 && !can("HeavyGripper")) {
      return std::to_string(left[1]) + " ore items left and no living robot has a HeavyGripper";
    }
    return std::nullopt;
  }
  std::string whyStalled(const physics::World& world,
                         const std::vector<std::unique_ptr<Robot>>& robots, int placed,
                         core::Turn window) const override {
    return "no progress for " + std::to_string(window) +
           " turns (no item came closer to the "
           "nest, none was found, no task reached a new state, no search covered new ground): " +
           describe(world, robots, placed);
  }
  std::string whySearchedOnly(const physics::World& world,
                              const std::vector<std::unique_ptr<Robot>>& robots, int placed,
                              core::Turn window) const override {
    return "nothing but searching for " + std::to_string(window) +
           " turns (the searches swept on, but no item was found, came closer to the nest or "
           "reached it, and no other task reached a new state): " +
           describe(world, robots, placed);
  }
  bool isSearch(const core::Task& task) const override { return task.kind.rfind("Find-", 0) == 0; }
  std::vector<Structure> structures(const physics::EnvironmentDef& env) const override {
    return {{"nest", "nest", env.zone(kNest)}};
  }
  /// Food in Okabe-Ito orange, ore in blue; the robots (SearcherAgent with grippers) yellow.
  Appearance appearance() const override {
    return {{{"food", 'f', 0xE69F00}, {"ore", 'o', 0x0072B2}},
            {{"Collector", "collector", 0xF0E442}},
            "items delivered",
            "nest cell",
            "Foraging"};
  }

 private:
  /// How many items are not in the nest, and what each robot does.
  static std::string describe(const physics::World& world,
                              const std::vector<std::unique_ptr<Robot>>& robots, int placed) {
    std::string busy;
    for (const auto& r : robots) {
      busy += (busy.empty() ? "" : ", ") + r->name() + " " +
              (r->failed()      ? "failed"
               : r->executing() ? r->executing()->kind
                                : "idle");
    }
    return std::to_string(static_cast<int>(world.blockCount()) - placed) +
           " items not in the nest; robots: " + busy;
  }
};

}  // namespace

ApplicationRegistry::Entry foragingApplication() {
  return {"foraging",
          "foraging: find food and ore and carry them to the nest; ore needs a HeavyGripper and "
          "waits until all food is in",
          [] { return std::unique_ptr<Application>(std::make_unique<Foraging>()); }};
}

}  // namespace collbing::app::detail
