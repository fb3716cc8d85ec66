// The application registry and the seam Simulation runs: names, the scenario loader's check of
// the name, and the construction application's answers.
#include <doctest/doctest.h>

#include "allocator.h"
#include "application.h"
#include "collbing/app/applications.h"
#include "collbing/app/construction/oracle.h"
#include "collbing/app/construction/vocabulary.h"
#include "collbing/app/scenario.h"
#include "collbing/app/simulation.h"
#include "collbing/organization/goal_tree.h"

using namespace collbing;
using app::ApplicationRegistry;
using File = app::detail::Application::ConfigFile;

TEST_CASE(
    "the registry lists construction first, as the default, then foraging, each with a "
    "description") {
  const auto& reg = ApplicationRegistry::builtin();
  REQUIRE(reg.names() == std::vector<std::string>{"construction", "foraging"});
  for (const auto& e : reg.entries()) {
    CAPTURE(e.name);
    CHECK(!e.description.empty());
    CHECK(static_cast<bool>(e.make));
    CHECK(reg.find(e.name) == &e);
  }
  CHECK(reg.find("") == &reg.entries().front());
  CHECK(reg.find("swarm") == nullptr);
}

TEST_CASE("the application namesText joins the names with commas and the last separator") {
  ApplicationRegistry reg;
  CHECK(reg.find("") == nullptr);
  reg.add({"a", "first", nullptr});
  reg.add({"b", "second", nullptr});
  CHECK(reg.namesText() == "a or b");
  CHECK(reg.namesText(", ") == "a, b");
}

TEST_CASE("the scenario loader refuses an unknown application and names the known ones") {
  app::ScenarioFiles files;
  files.application = "swarm";
  const auto load = app::loadScenario(files);
  CHECK_FALSE(load.scenario.has_value());
  CHECK(load.diagnostics.str() ==
        "--app: unknown application 'swarm' (known: construction, foraging)\n");
}

TEST_CASE("a scenario loaded without an application is the construction application's") {
  const auto load = app::loadScenario(app::ScenarioFiles{});
  REQUIRE_MESSAGE(load.scenario.has_value(), load.diagnostics.str());
  CHECK(load.scenario->application == "construction");
}

TEST_CASE("a run naming the construction application is the default run") {
  app::ScenarioFiles named;
  named.application = "construction";
  const auto a = app::loadScenario(app::ScenarioFiles{});
  const auto b = app::loadScenario(named);
  REQUIRE(a.scenario);
  REQUIRE(b.scenario);
  app::RunOptions o;
  o.max_turns = 200;
  const auto sa = app::Simulation(*a.scenario, o).run();
  const auto sb = app::Simulation(*b.scenario, o).run();
  CHECK(sa.turns == 200);
  CHECK(sa.trace_hash == sb.trace_hash);
  CHECK(sa.world_hash == sb.world_hash);
}

TEST_CASE("the construction application's built-in files are the configs/ files") {
  const auto construction = app::detail::makeApplication("construction");
  CHECK(construction->builtinConfig(File::kGoals).name == "<built-in CollBingGoals.xml>");
  CHECK(construction->builtinConfig(File::kGoals).text == app::builtinConfig("CollBingGoals.xml"));
  CHECK(construction->builtinConfig(File::kEnvironment).name ==
        "<built-in CollBingEnvironment.xml>");
  CHECK(construction->builtinConfig(File::kAgents).name == "<built-in CollBing-Agents.xml>");
  CHECK(!construction->builtinConfig(File::kAgents).text.empty());
}

TEST_CASE("a construction search is a Find-object task and nothing else") {
  const auto construction = app::detail::makeApplication("");
  core::Task find;
  find.kind = "Find-object-B";
  core::Task push;
  push.kind = "Push-object-B";
  core::Task load;
  load.kind = "Load-scenario";
  CHECK(construction->isSearch(find));
  CHECK_FALSE(construction->isSearch(push));
  CHECK_FALSE(construction->isSearch(load));
}

TEST_CASE("the construction setup events are loadA, loadB and loadC once per block, in order") {
  const auto load = app::loadScenario(app::ScenarioFiles{});
  REQUIRE(load.scenario);
  const auto events = app::detail::makeApplication("")->setupEvents(*load.scenario);
  std::vector<std::string> got;
  for (const auto& [event, params] : events) {
    got.push_back(event + "(" + params.at("n") + ")");
  }
  CHECK(got == std::vector<std::string>{"loadA(1)", "loadA(2)", "loadA(3)", "loadB(1)", "loadB(2)",
                                        "loadC(1)", "loadC(2)"});
}

TEST_CASE("the construction check is the oracle's verdict") {
  const auto load = app::loadScenario(app::ScenarioFiles{});
  REQUIRE(load.scenario);
  const physics::World world(load.scenario->environment);
  const auto state = app::detail::makeApplication("")->check(world);
  const auto oracle = app::checkMission(world);
  CHECK_FALSE(state.complete);
  CHECK(state.placed == 0);
  CHECK(state.placed == oracle.placed);
  CHECK(state.missing == "7 of 7 blocks not yet in place");
}

TEST_CASE("the construction turn limit scales with blocks, arena and constructors") {
  const auto load = app::loadScenario(app::ScenarioFiles{});
  REQUIRE(load.scenario);
  CHECK(app::detail::makeApplication("")->defaultMaxTurns(*load.scenario) == 20000);
  CHECK(app::defaultMaxTurns(*load.scenario) == 20000);
}

namespace {

/// An allocator that is only a goal tree: what construction's knowledge reads.
class TreeOnly final : public app::detail::Allocator {
 public:
  explicit TreeOnly(const org::GoalTree& tree) : tree_(tree) {}
  void decide(core::Vec2, const app::detail::Inbox&) override {}
  void raised(const core::TaskId&, const std::string&, const core::TaskParams&) override {}
  void achieved(const core::TaskId&) override {}
  void unachievable(const core::TaskId&) override {}
  void failed(const std::optional<core::Task>&) override {}
  void recovered() override {}
  std::size_t instances(org::SpecId spec) const override { return tree_.count(spec); }
  const org::GoalTree* goalTree() const override { return &tree_; }

 private:
  const org::GoalTree& tree_;
};

}  // namespace

TEST_CASE(
    "construction's found counts the distinct blocks of the Push tasks, not two tasks for one "
    "block") {
  // With a bounded radio range a searcher that never heard of block 3's Push task reports it
  // again (kReportAgainTurns) with its own estimate: a second Push-object-A for block 3. Two
  // A blocks are found, not three, so the searches go on for the default's third A.
  const auto load = app::loadScenario(app::ScenarioFiles{});
  REQUIRE(load.scenario);
  org::GoalTree tree(load.scenario->goals, org::GoalTree::Options{true});
  REQUIRE(tree.initialize().ok());
  const auto setup = tree.findLabel("Load-scenario[1]");
  REQUIRE(setup);
  REQUIRE(tree.raise(*setup, "loadA", {{"n", "1"}}).ok());
  REQUIRE(tree.achieve(*setup).ok());
  const auto find = tree.findLabel("Find-object-A[1]");
  REQUIRE(find);
  for (const auto& [object, x] : {std::pair{"3", "1.000"}, {"3", "1.400"}, {"5", "7.000"}}) {
    REQUIRE(tree.raise(*find, "foundA", {{"object", object}, {"x", x}, {"y", "2.000"}}).ok());
  }
  const TreeOnly allocator(tree);
  const auto knowledge =
      app::detail::makeApplication("construction")
          ->knowledge(*load.scenario, [&]() -> const app::detail::Allocator& { return allocator; });
  CHECK(allocator.instances(*load.scenario->goals.find("Push-object-A")) == 3);
  CHECK(knowledge->found(construction::BlockType::A) == 2);
  CHECK(knowledge->found(construction::BlockType::B) == 0);
  CHECK(knowledge->total(construction::BlockType::A) == 3);
}
