// Sweep expansion, sharding, per-seed failures, robot shuffling and experiment files.
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <set>

#include "batch_run.h"
#include "batch_sweep.h"
#include "batch_test_util.h"

using namespace collbing;
using namespace collbing::app;

namespace {

Sweep smallSweep() {
  Sweep s;
  s.scenarios = {ScenarioSpec{}};
  s.allocators = {"demircf"};
  s.failures = {FailureSetting{"0", 0, {}, 0}, FailureSetting{"1", 1, {}, 0}};
  s.losses = {0.0, 0.5};
  s.seeds = {1, 2, 3};
  return s;
}

caps::AgentsConfig defaultTeam() {
  auto load = loadScenario({});
  REQUIRE(load.scenario);
  return load.scenario->agents;
}

}  // namespace

TEST_CASE("expanding a sweep gives the cross product with seeds varying fastest") {
  const auto runs = expandSweep(smallSweep());
  REQUIRE(runs.size() == 12);
  CHECK(runs[0].key == RunKey{"default", "demircf", "0", 0.0, 1});
  CHECK(runs[1].key == RunKey{"default", "demircf", "0", 0.0, 2});
  CHECK(runs[3].key == RunKey{"default", "demircf", "0", 0.5, 1});
  CHECK(runs[6].key == RunKey{"default", "demircf", "1", 0.0, 1});
  CHECK(runs[6].failure == 1);
  CHECK(runs[11].key == RunKey{"default", "demircf", "1", 0.5, 3});
}

TEST_CASE("shards are disjoint and together hold every run of the sweep") {
  const auto runs = expandSweep(smallSweep());
  for (int n : {1, 2, 5, 12, 20}) {
    std::vector<RunKey> all;
    for (int i = 1; i <= n; ++i) {
      const auto part = shardRuns(runs, Shard{i, n});
      CHECK(part.size() >= runs.size() / n);
      CHECK(part.size() <= runs.size() / n + 1);
      for (const auto& r : part) {
        all.push_back(r.key);
      }
    }
    REQUIRE(all.size() == runs.size());
    for (const auto& r : runs) {
      CHECK(std::count(all.begin(), all.end(), r.key) == 1);
    }
  }
}

TEST_CASE("a shard is written I/N and counted from one") {
  std::string error;
  const auto s = parseShard("3/16", &error);
  REQUIRE(s);
  CHECK(s->index == 3);
  CHECK(s->count == 16);
  for (const char* bad : {"0/4", "5/4", "1/0", "x/2", "2", "1/-3", ""}) {
    CAPTURE(bad);
    CHECK_FALSE(parseShard(bad, &error));
    CHECK(error.find("--shard") != std::string::npos);
  }
  CHECK(parseShard("0/4", &error) == std::nullopt);
  CHECK(error.find("numbered from 1") != std::string::npos);
}

TEST_CASE("per-seed failures are reproducible, inside the window, and spare every agent type") {
  const auto team = defaultTeam();
  REQUIRE(maxFailures(team) == 3);  // 2 searchers, 2 AC, 2 B
  std::set<std::string> chosen;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    std::string error;
    const auto a = chooseFailures(team, 3, seed, {100, 1500}, &error);
    const auto b = chooseFailures(team, 3, seed, {100, 1500}, &error);
    REQUIRE(a);
    REQUIRE(b);
    CHECK(formatSchedule(*a) == formatSchedule(*b));
    REQUIRE(a->size() == 3);
    std::map<std::string, int> dead;
    for (const auto& f : *a) {
      CHECK(f.turn >= 100);
      CHECK(f.turn <= 1500);
      CHECK_FALSE(f.recover);
      chosen.insert(f.robot);
      for (const auto& agent : team.agents) {
        if (agent.name == f.robot) {
          ++dead[agent.type];
        }
      }
    }
    for (const auto& [type, n] : dead) {
      CHECK(n == 1);  // each type had two robots: one always survives
    }
    CHECK(std::is_sorted(a->begin(), a->end(), [](const FailureSpec& x, const FailureSpec& y) {
      return x.turn < y.turn;
    }));
    // The first pick of a seed does not depend on how many robots fail.
    const auto one = chooseFailures(team, 1, seed, {100, 1500}, &error);
    REQUIRE(one);
    CHECK(std::any_of(a->begin(), a->end(), [&](const FailureSpec& f) {
      return f.robot == one->front().robot && f.turn == one->front().turn;
    }));
  }
  CHECK(chosen.size() == team.agents.size());  // every robot is sometimes picked
}

TEST_CASE("asking for more failures than the team can lose is an error") {
  const auto team = defaultTeam();
  std::string error;
  CHECK_FALSE(chooseFailures(team, 4, 1, {100, 1500}, &error));
  CHECK(error.find("at most 3") != std::string::npos);

  Sweep sweep = smallSweep();
  sweep.failures = {FailureSetting{"4", 4, {}, 7}};
  sweep.source = "exp.xml";
  ScenarioCache cache;
  const auto d = prepareRuns(sweep, expandSweep(sweep), cache);
  CHECK(d.mentions("exp.xml:7: failure count 4: at most 3 robots"));
}

TEST_CASE("a schedule naming an unknown robot is reported at its line") {
  Sweep sweep = smallSweep();
  sweep.source = "exp.xml";
  sweep.failures = {FailureSetting{"late", 0, {FailureSpec{"robby", 10, {}}}, 12}};
  ScenarioCache cache;
  const auto d = prepareRuns(sweep, expandSweep(sweep), cache);
  CHECK(d.mentions("exp.xml:12: schedule 'late': no agent called 'robby'"));
}

TEST_CASE("shuffling the start poses permutes them, the same way for the same seed") {
  const auto team = defaultTeam();
  auto a = team;
  auto b = team;
  shuffleStarts(a, 5);
  shuffleStarts(b, 5);
  std::multiset<std::pair<double, double>> before, after;
  bool moved = false;
  for (std::size_t i = 0; i < team.agents.size(); ++i) {
    before.insert({team.agents[i].position.x, team.agents[i].position.y});
    after.insert({a.agents[i].position.x, a.agents[i].position.y});
    CHECK(a.agents[i].position.x == b.agents[i].position.x);
    CHECK(a.agents[i].name == team.agents[i].name);
    moved = moved || a.agents[i].position.x != team.agents[i].position.x;
  }
  CHECK(before == after);
  bool differs_by_seed = false;
  for (std::uint64_t seed = 1; seed < 20 && !differs_by_seed; ++seed) {
    auto c = team;
    shuffleStarts(c, seed);
    differs_by_seed = c.agents[0].position.x != a.agents[0].position.x;
  }
  CHECK((moved || differs_by_seed));
}

TEST_CASE("an experiment file gives its sweep") {
  const char* xml = R"(<experiment name="e" maxTurns="500" range="4">
  <scenario label="rnd" environment="env.xml" shuffleRobots="true"/>
  <allocators values="demircf,central"/>
  <loss values="0, 0.25 0.5"/>
  <failures counts="0 2" from="10" to="20"/>
  <schedule name="b1-late">
    <fail robot="b1" turn="300" recover="400"/>
  </schedule>
  <seeds first="5" count="3"/>
</experiment>)";
  const auto load = parseExperiment(xml, "e.xml", "configs/experiments");
  INFO(load.diagnostics.str());
  REQUIRE(load.sweep);
  const Sweep& s = *load.sweep;
  CHECK(s.name == "e");
  CHECK(s.max_turns == 500);
  REQUIRE(s.range);
  CHECK(*s.range == 4.0);
  REQUIRE(s.scenarios.size() == 1);
  CHECK(s.scenarios[0].label == "rnd");
  CHECK(s.scenarios[0].files.environment == "configs/experiments/env.xml");
  CHECK(s.scenarios[0].files.agents.empty());
  CHECK(s.scenarios[0].shuffle_robots);
  CHECK(s.allocators == std::vector<std::string>{"demircf", "central"});
  CHECK(s.losses == std::vector<double>{0.0, 0.25, 0.5});
  REQUIRE(s.failures.size() == 3);
  CHECK(s.failures[0].label == "0");
  CHECK(s.failures[1].count == 2);
  CHECK(s.failures[2].label == "b1-late");
  REQUIRE(s.failures[2].schedule.size() == 1);
  CHECK(s.failures[2].schedule[0].turn == 300);
  CHECK(s.failures[2].schedule[0].recover == 400);
  CHECK(s.window.from == 10);
  CHECK(s.window.to == 20);
  CHECK(s.seeds == std::vector<std::uint64_t>{5, 6, 7});
  CHECK(expandSweep(s).size() == 1 * 2 * 3 * 3 * 3);
}

TEST_CASE("bad experiment files are reported with their file and line") {
  struct Case {
    const char* xml;
    const char* expect;
  };
  const Case cases[] = {
      {"<experiment>\n  <loss values=\"0 2\"/>\n</experiment>",
       "bad.xml:2: <loss>: values: '2' is not a number in [0, 1]"},
      {"<experiment>\n  <seeds count=\"3\" values=\"1 2\"/>\n</experiment>",
       "bad.xml:2: <seeds>: give either 'count'"},
      {"<experiment>\n\n  <sweep/>\n</experiment>", "bad.xml:3: <sweep>: unknown element"},
      {"<experiment>\n  <failures counts=\"1\" from=\"50\" to=\"10\"/>\n</experiment>",
       "bad.xml:2: <failures>: 'to' must not be smaller"},
      {"<experiment>\n  <schedule name=\"x\"/>\n</experiment>",
       "bad.xml:2: <schedule>: a schedule needs at least one"},
      {"<experiment>\n  <schedule name=\"3\"><fail robot=\"b1\" turn=\"4\"/></schedule>\n"
       "</experiment>",
       "bad.xml:2: schedule name '3' must not be a number"},
      {"<experiment>\n  <allocators values=\"greedy\"/>\n</experiment>",
       "bad.xml:2: <allocators>: unknown allocator 'greedy'"},
      {"<experiment>\n  <loss values=\"0 0\"/>\n</experiment>", "bad.xml: loss 0 is listed twice"},
      {"<experiment>\n  <scenario label=\"a\"/>\n  <scenario label=\"a\"/>\n</experiment>",
       "bad.xml:3: scenario label 'a' is used twice"},
      {"<experiment>\n  <scenario lable=\"a\"/>\n</experiment>",
       "bad.xml:2: <scenario>: unknown attribute 'lable'"},
      {"<experiment>\n  <loss values=\"0\">\n</experiment>", "bad.xml:3: malformed XML"},
      {"<sweep/>", "bad.xml:1: <sweep>: the root element must be <experiment>"},
      // Hostile sizes: a sweep too big to expand, a radio range beyond the limit.
      {"<experiment>\n  <loss values=\"0 0.5\"/>\n  <seeds count=\"1000000\"/>\n</experiment>",
       "bad.xml: the sweep has 2000000 runs; at most 1000000 are allowed"},
      {"<experiment range=\"1e300\"/>",
       "bad.xml:1: <experiment>: attribute 'range' = 1e+300 must be in [0, 1e+06]"},
      {"<experiment>\n  <scenario>\n    <generate robots=\"6\" layout=\"round\"/>\n"
       "  </scenario>\n</experiment>",
       "bad.xml:3: <generate>: attribute 'layout' = \"round\" must be row, middle or scattered"},
      {"<experiment>\n  <scenario><generate placement=\"rows\"/></scenario>\n</experiment>",
       "bad.xml:2: <generate>: give 'robots' or 'team'"},
      {"<experiment>\n  <scenario environment=\"e.xml\">\n    <generate robots=\"6\"/>\n"
       "  </scenario>\n</experiment>",
       "bad.xml:3: <generate>: a generated scenario has no 'environment' or 'agents' file"},
      {"<experiment>\n  <scenario><generate robots=\"6\" blocks=\"1,2\"/></scenario>\n"
       "</experiment>",
       "bad.xml:2: <generate>: attribute 'blocks' = \"1,2\" must be A,B,C block counts"},
      {"<experiment>\n  <scenario><generat robots=\"6\"/></scenario>\n</experiment>",
       "bad.xml:2: <generat>: unknown element inside <scenario> (expected <generate>)"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.xml);
    const auto load = parseExperiment(c.xml, "bad.xml", "");
    CHECK_FALSE(load.sweep);
    INFO(load.diagnostics.str());
    CHECK(load.diagnostics.mentions(c.expect));
  }
  const auto missing = loadExperiment("no/such/experiment.xml");
  CHECK(missing.diagnostics.mentions("no/such/experiment.xml: cannot open"));
}

TEST_CASE("the shipped experiment files load and their scenarios load for every seed") {
  for (const char* path :
       {"configs/experiments/seed-design.xml", "configs/experiments/random-placement.xml",
        "configs/experiments/smoke.xml", "configs/experiments/scale.xml",
        "configs/experiments/scale-rows.xml", "configs/experiments/layouts.xml"}) {
    CAPTURE(path);
    const auto load = loadExperiment(path);
    INFO(load.diagnostics.str());
    REQUIRE(load.sweep);
    ScenarioCache cache;
    const auto runs = expandSweep(*load.sweep);
    const auto d = prepareRuns(*load.sweep, runs, cache);
    INFO(d.str());
    CHECK(d.ok());
  }
  const auto design = loadExperiment("configs/experiments/seed-design.xml");
  REQUIRE(design.sweep);
  // Loss x failures x seeds, with DEMiR-CF, the central baseline and CBBA.
  CHECK(design.sweep->allocators == std::vector<std::string>{"demircf", "central", "cbba"});
  CHECK(expandSweep(*design.sweep).size() == 4 * 3 * 30 * 3);
}

TEST_CASE(
    "the completion sweep covers four team sizes, both allocators, three losses and two "
    "failure counts over ten seeds") {
  const auto load = loadExperiment("configs/experiments/scale.xml");
  REQUIRE(load.sweep);
  CHECK(expandSweep(*load.sweep).size() == 4 * 2 * 3 * 2 * 10);
  CHECK_FALSE(load.sweep->max_turns.has_value());  // each scenario's default limit
  std::vector<int> robots;
  for (const auto& s : load.sweep->scenarios) {
    REQUIRE(s.generate);
    CHECK(s.generate->placement == Placement::kRandom);
    robots.push_back(s.generate->robots);
  }
  CHECK(robots == std::vector<int>{6, 12, 30, 60});
}

TEST_CASE(
    "the layouts sweep covers the middle and scattered layouts with four team sizes and three "
    "allocators over ten seeds, random placement, no loss and no failures") {
  const auto load = loadExperiment("configs/experiments/layouts.xml");
  REQUIRE(load.sweep);
  CHECK(expandSweep(*load.sweep).size() == 2 * 4 * 3 * 10);
  CHECK(load.sweep->allocators == std::vector<std::string>{"central", "demircf", "cbba"});
  CHECK_FALSE(load.sweep->max_turns.has_value());  // each scenario's default limit
  std::vector<int> robots;
  std::vector<StructureLayout> layouts;
  for (const auto& s : load.sweep->scenarios) {
    REQUIRE(s.generate);
    CHECK(s.generate->placement == Placement::kRandom);
    CHECK_FALSE(s.generate_seed);  // the run's seed generates the scenario
    robots.push_back(s.generate->robots);
    layouts.push_back(s.generate->layout);
  }
  CHECK(robots == std::vector<int>{6, 12, 30, 60, 6, 12, 30, 60});
  const auto m = StructureLayout::kMiddle;
  const auto c = StructureLayout::kScattered;
  CHECK(layouts == std::vector<StructureLayout>{m, m, m, m, c, c, c, c});
}

TEST_CASE("a generated scenario takes the run's seed unless its <generate> fixes one") {
  const char* xml = R"(<experiment>
  <scenario label="free"><generate robots="12" placement="random" layout="middle"/></scenario>
  <scenario label="fixed"><generate team="2,3,3" blocks="4,2,2" seed="5"/></scenario>
  <seeds values="1 2"/>
</experiment>)";
  const auto load = parseExperiment(xml, "g.xml", "");
  INFO(load.diagnostics.str());
  REQUIRE(load.sweep);
  ScenarioCache cache;
  const auto runs = expandSweep(*load.sweep);
  REQUIRE(runs.size() == 4);
  REQUIRE(prepareRuns(*load.sweep, runs, cache).ok());
  const RunPlan free1 = planRun(*load.sweep, runs[0], cache);
  const RunPlan free2 = planRun(*load.sweep, runs[1], cache);
  const RunPlan fixed1 = planRun(*load.sweep, runs[2], cache);
  const RunPlan fixed2 = planRun(*load.sweep, runs[3], cache);
  GeneratorOptions o;
  o.robots = 12;
  o.placement = Placement::kRandom;
  o.layout = StructureLayout::kMiddle;
  o.seed = 2;
  const auto expected = generateScenario(o);
  REQUIRE(expected.scenario);
  CHECK(environmentXml(free2.scenario.environment, "") ==
        environmentXml(expected.scenario->environment, ""));
  CHECK(agentsXml(free2.scenario.agents, "") == agentsXml(expected.scenario->agents, ""));
  CHECK(free1.scenario.environment.blocks[0].position !=
        free2.scenario.environment.blocks[0].position);
  CHECK(fixed1.scenario.agents.agents.size() == 8);
  CHECK(fixed1.scenario.environment.blocks.size() == 8);
  CHECK(fixed1.scenario.environment.blocks[0].position ==
        fixed2.scenario.environment.blocks[0].position);
  CHECK(fixed2.options.seed == 2);  // the run's own seed still drives the run
}

TEST_CASE("an unsound generated scenario is reported at its <scenario> line") {
  const char* xml =
      "<experiment>\n  <scenario label=\"g\"><generate team=\"2,0,2\"/></scenario>"
      "\n</experiment>";
  const auto load = parseExperiment(xml, "u.xml", "");
  REQUIRE(load.sweep);
  ScenarioCache cache;
  const auto d = prepareRuns(*load.sweep, expandSweep(*load.sweep), cache);
  INFO(d.str());
  CHECK(
      d.mentions("u.xml:2: scenario 'g': A and C blocks need at least one ACAgent (the team "
                 "has none) (--team 2,0,2 --layout row --placement rows --seed 1)"));
}

TEST_CASE("random placement puts the blocks differently for different seeds") {
  const auto load = loadExperiment("configs/experiments/random-placement.xml");
  REQUIRE(load.sweep);
  Sweep sweep = *load.sweep;
  sweep.seeds = {1, 2};
  sweep.losses = {0.0};
  sweep.failures = {FailureSetting{"0", 0, {}, 0}};
  ScenarioCache cache;
  const auto runs = expandSweep(sweep);
  REQUIRE(prepareRuns(sweep, runs, cache).ok());
  const RunPlan a = planRun(sweep, runs[0], cache);
  const RunPlan b = planRun(sweep, runs[1], cache);
  REQUIRE(a.scenario.environment.blocks.size() == 7);
  CHECK(a.scenario.environment.blocks[0].position.x != b.scenario.environment.blocks[0].position.x);
  CHECK(a.options.seed == 1);
  CHECK(b.options.seed == 2);
}

TEST_CASE("command-line lists parse and reject bad values clearly") {
  std::string error;
  CHECK(parseLossList("0,0.25, 0.5 0.75", "--loss", &error) ==
        std::vector<double>{0, 0.25, 0.5, 0.75});
  CHECK_FALSE(parseLossList("0,abc", "--loss", &error));
  CHECK(error == "--loss: 'abc' is not a number in [0, 1]");
  CHECK(parseCountList("0,1,2", "--failures", &error) == std::vector<int>{0, 1, 2});
  CHECK_FALSE(parseCountList("1,-2", "--failures", &error));
  CHECK(parseSeedList("4,9", "--seed-list", &error) == std::vector<std::uint64_t>{4, 9});
  CHECK(firstSeeds(3) == std::vector<std::uint64_t>{1, 2, 3});
  const auto w = parseWindow("10-20", &error);
  REQUIRE(w);
  CHECK(w->from == 10);
  CHECK_FALSE(parseWindow("20-10", &error));
  CHECK(formatReal(0.25) == "0.25");
  CHECK(formatReal(0.1) == "0.1");
}

TEST_CASE("a generated scenario in an experiment file takes its obstacle count") {
  const char* xml = R"(<experiment>
  <scenario label="obs"><generate robots="12" placement="random" obstacles="5"/></scenario>
</experiment>)";
  const auto load = parseExperiment(xml, "e.xml", "configs/experiments");
  INFO(load.diagnostics.str());
  REQUIRE(load.sweep);
  REQUIRE(load.sweep->scenarios.size() == 1);
  REQUIRE(load.sweep->scenarios[0].generate);
  CHECK(load.sweep->scenarios[0].generate->obstacles == 5);
  CHECK(load.sweep->scenarios[0].generate->robots == 12);
}
