// The seam for a capability of an interface the capabilities and plans libraries do not know:
// a test defines the interface (a thermometer), registers its capability, builds it for a robot
// and a plan of its own reads it through PlanCapabilities::get, with no edit of either library.
#include <doctest/doctest.h>

#include <memory>
#include <string>

#include "collbing/capabilities/registry.h"
#include "collbing/physics/world.h"
#include "collbing/plans/plan.h"
#include "collbing/plans/registry.h"

using namespace collbing;

namespace {

/// The new interface: a temperature reading.
class Thermometer {
 public:
  virtual ~Thermometer() = default;
  virtual double celsius() const = 0;
};

/// Reads the clock: one degree a turn, from 0 at turn 0.
class TurnThermometer final : public Thermometer {
 public:
  explicit TurnThermometer(std::unique_ptr<caps::Clock> clock) : clock_(std::move(clock)) {}
  double celsius() const override { return static_cast<double>(clock_->turns()); }

 private:
  std::unique_ptr<caps::Clock> clock_;
};

/// Another interface nobody registers.
class Barometer {
 public:
  virtual ~Barometer() = default;
};

caps::CapabilityRegistry withThermometer() {
  caps::CapabilityRegistry reg = caps::CapabilityRegistry::base();
  reg.add({"Thermometer", "the temperature, one degree a turn",
           [](const caps::CapabilitySite& s, caps::RobotCapabilities& c) {
             c.by_type.put<Thermometer>(
                 std::make_unique<TurnThermometer>(caps::makeClock(s.world)));
           }});
  return reg;
}

/// Achieved once the robot's thermometer reads 3 degrees or more; unachievable without one.
class WaitUntilWarm final : public plans::Plan {
 public:
  explicit WaitUntilWarm(const plans::PlanEnv& env) : thermometer_(env.caps.get<Thermometer>()) {}
  void start(const core::Task&, const plans::PlanArgs&) override {}
  plans::PlanStatus tick() override {
    if (thermometer_ == nullptr) {
      return plans::PlanStatus::kUnachievable;
    }
    return thermometer_->celsius() >= 3.0 ? plans::PlanStatus::kAchieved
                                          : plans::PlanStatus::kRunning;
  }
  void halt() override {}
  core::Turn estimateRemaining() const override { return 0; }
  std::string_view phase() const override { return "waiting"; }

 private:
  Thermometer* thermometer_;
};

/// What the robot gives its plans: the base members and the by-type table.
plans::PlanCapabilities planCapabilities(const caps::RobotCapabilities& c) {
  plans::PlanCapabilities p;
  p.movement = c.movement.get();
  p.location = c.location.get();
  p.clock = c.clock.get();
  p.by_type = c.by_type.table();
  return p;
}

/// Two robots of the thermometer registry in an empty world: t1 with `sensing` capabilities,
/// p1 with `plain` ones.
struct Team {
  Team(const std::string& sensing_caps, const std::string& plain_caps)
      : registry(withThermometer()), world(physics::EnvironmentDef{}) {
    const caps::AgentsLoad load = caps::parseAgents(
        "<agents>\n"
        "  <agentType name=\"Sensing\" capabilities=\"" +
            sensing_caps +
            "\"/>\n"
            "  <agentType name=\"Plain\" capabilities=\"" +
            plain_caps +
            "\"/>\n"
            "  <agent name=\"t1\" type=\"Sensing\" x=\"1\" y=\"1\"/>\n"
            "  <agent name=\"p1\" type=\"Plain\" x=\"3\" y=\"1\"/>\n"
            "</agents>\n",
        "a.xml", registry);
    REQUIRE_MESSAGE(load.agents.has_value(), load.diagnostics.str());
    const auto build = [&](const caps::AgentDef& def) {
      return caps::makeRobotCapabilities(world, world.addRobot(def.position), def,
                                         load.agents->sensors, 1, registry);
    };
    sensing = build(load.agents->agents[0]);
    plain = build(load.agents->agents[1]);
  }
  caps::CapabilityRegistry registry;
  physics::World world;
  caps::RobotCapabilities sensing;
  caps::RobotCapabilities plain;
};

}  // namespace

TEST_CASE("a capability of a new interface is built by its factory and found by type") {
  Team team("CBMovement Thermometer", "CBMovement");
  const caps::RobotCapabilities& sensing = team.sensing;
  const caps::RobotCapabilities& plain = team.plain;
  REQUIRE(sensing.by_type.find<Thermometer>() != nullptr);
  CHECK(sensing.by_type.table().size() == 1);
  CHECK(sensing.by_type.find<Barometer>() == nullptr);
  CHECK(plain.by_type.find<Thermometer>() == nullptr);
  CHECK(plain.by_type.table().empty());

  const plans::PlanCapabilities p = planCapabilities(sensing);
  CHECK(p.get<Thermometer>() == sensing.by_type.find<Thermometer>());
  CHECK(p.get<Barometer>() == nullptr);
  CHECK(p.get<caps::Movement>() == sensing.movement.get());
  CHECK(p.get<caps::Sonar>() == nullptr);
}

TEST_CASE("a plan reads a capability of a new interface through PlanCapabilities::get") {
  Team team("Thermometer", "Clock");
  physics::World& world = team.world;
  plans::PlanRegistry plans;
  plans.add({"Wait-until-warm", "waits for 3 degrees", {}, [](const plans::PlanEnv& env) {
               return std::unique_ptr<plans::Plan>(std::make_unique<WaitUntilWarm>(env));
             }});
  plans::PlanEnv env;
  env.caps = planCapabilities(team.sensing);
  auto warm = plans.make("Wait-until-warm", env);
  env.caps = planCapabilities(team.plain);
  auto cold = plans.make("Wait-until-warm", env);
  REQUIRE(warm != nullptr);
  REQUIRE(cold != nullptr);
  warm->start(core::Task{});
  cold->start(core::Task{});
  CHECK(cold->tick() == plans::PlanStatus::kUnachievable);
  int turns = 0;
  while (warm->tick() == plans::PlanStatus::kRunning) {
    world.step();
    ++turns;
    REQUIRE(turns < 10);
  }
  CHECK(turns == 3);
  CHECK(world.turn() == 3);
}
