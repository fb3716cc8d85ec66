// OMACS: role inheritance, rcf variants, capable, potential and eligibility, and the
// application role model in configs/.
#include <doctest/doctest.h>

#include "collbing/organization/model_io.h"
#include "collbing/organization/role_model.h"

using namespace collbing;
using namespace collbing::org;

namespace {

RoleModel loadConfig() {
  core::Diagnostics diags;
  auto model = loadRoleModel("configs/CollBingRoles.xml", diags);
  INFO(diags.str());
  REQUIRE(model.has_value());
  return *model;
}

RoleModel small() {
  RoleModelBuilder b("small");
  b.addCapability("move");
  b.addCapability("lift");
  b.addCapability("see");
  b.addRole("Base");
  b.addRequires("Base", "move");
  b.addRole("Lifter");
  b.addExtends("Lifter", "Base");
  b.addRequires("Lifter", "lift");
  b.addAchieves("Lifter", "Carry", 0.5);
  b.addRole("Looker");
  b.addRequires("Looker", "see");
  b.addAchieves("Looker", "Carry", 1.0);
  core::Diagnostics diags;
  auto m = b.build(diags);
  INFO(diags.str());
  REQUIRE(m.has_value());
  return *m;
}

}  // namespace

TEST_CASE("a role inherits the requirements of the role it extends but not its achieves") {
  RoleModel m = loadConfig();
  CHECK(m.requiredCapabilities("BaseRole").size() == 10);
  CHECK(m.requiredCapabilities("Scanner") == m.requiredCapabilities("BaseRole"));
  auto b = m.requiredCapabilities("ConstructorObjectB");
  CHECK(b.size() == 11);
  CHECK(std::find(b.begin(), b.end(), "BProd") != b.end());
  CHECK(m.achieves("BaseRole", "Load-scenario") == 1.0);
  CHECK(m.achieves("Scanner", "Load-scenario") == 0.0);
  CHECK(m.rolesAchieving("Find-object-A") ==
        std::vector<std::string>{"ConstructorObjectA", "Scanner"});
}

TEST_CASE("the task role of a goal is the achieving role with the fewest requirements") {
  RoleModel m = loadConfig();
  CHECK(m.taskRole("Find-object-A") == std::optional<std::string>("Scanner"));
  CHECK(m.taskRole("Push-object-A") == std::optional<std::string>("ConstructorObjectA"));
  CHECK(m.taskRole("Add-object-B") == std::optional<std::string>("ConstructorObjectB"));
  CHECK(m.taskRole("Load-scenario") == std::optional<std::string>("BaseRole"));
  CHECK_FALSE(m.taskRole("Fly").has_value());
}

TEST_CASE(
    "rcf is the geometric mean by default, the arithmetic mean on request and 0 when a "
    "capability is missing") {
  const Possesses a{{"x", 0.25}, {"y", 1.0}};
  CHECK(rcf(a, {"x", "y"}) == doctest::Approx(0.5));
  CHECK(rcf(a, {"x", "y"}, RcfKind::kArithmeticMean) == doctest::Approx(0.625));
  CHECK(rcf(a, {"x"}) == doctest::Approx(0.25));
  CHECK(rcf(a, {"x", "z"}) == 0.0);
  CHECK(rcf(a, {"x", "z"}, RcfKind::kArithmeticMean) == 0.0);
  CHECK(rcf({{"x", 0.0}}, {"x"}) == 0.0);
  CHECK(rcf(a, {}) == 1.0);
}

TEST_CASE("capable and potential combine rcf with the achieves score") {
  Organization org(small());
  org.setAgent("strong", {{"move", 1.0}, {"lift", 0.81}});
  org.setAgent("weak", {{"move", 1.0}});
  CHECK(org.capable("strong", "Lifter") == doctest::Approx(0.9));
  CHECK(org.potential("strong", "Lifter", "Carry") == doctest::Approx(0.45));
  CHECK(org.capable("weak", "Lifter") == 0.0);
  CHECK(org.potential("weak", "Lifter", "Carry") == 0.0);
  CHECK(org.capable("nobody", "Lifter") == 0.0);
  CHECK(org.eligible("strong", "Carry"));
  CHECK_FALSE(org.eligible("weak", "Carry"));
  CHECK(org.bestRole("strong", "Carry") == std::optional<std::string>("Lifter"));
  org.setAgent("seer", {{"see", 0.7}, {"move", 1.0}, {"lift", 1.0}});
  CHECK(org.bestRole("seer", "Carry") == std::optional<std::string>("Looker"));

  Organization arithmetic(small(), RcfKind::kArithmeticMean);
  arithmetic.setAgent("strong", {{"move", 1.0}, {"lift", 0.8}});
  CHECK(arithmetic.capable("strong", "Lifter") == doctest::Approx(0.9));
}

TEST_CASE("agents with and without the capabilities of the application roles") {
  RoleModel m = loadConfig();
  Organization org(m);
  for (const char* type : {"SearcherAgent", "ACAgent", "BAgent"}) {
    org.setAgent(type, m.possesses(type));
  }
  CHECK(m.possesses("ACAgent").size() == 11);
  CHECK(org.eligible("SearcherAgent", "Load-scenario"));
  CHECK(org.eligible("SearcherAgent", "Find-object-C"));
  CHECK_FALSE(org.eligible("SearcherAgent", "Push-object-A"));
  CHECK(org.eligible("ACAgent", "Push-object-A"));
  CHECK(org.eligible("ACAgent", "Add-object-C"));
  CHECK_FALSE(org.eligible("ACAgent", "Push-object-B"));
  CHECK(org.eligible("BAgent", "Add-object-B"));
  CHECK_FALSE(org.eligible("BAgent", "Push-object-C"));
  CHECK(org.capable("BAgent", "ConstructorObjectB") == 1.0);
}

TEST_CASE("an invalid role model reports every problem with its line") {
  core::Diagnostics diags;
  auto m = parseRoleModel(R"(<roleModel>
  <capability name="a"/>
  <capability name="a"/>
  <role name="R" extends="Missing">
    <requires capability="b"/>
    <achieves goal="G" score="1.5"/>
  </role>
  <role name="S" extends="T"/>
  <role name="T" extends="S"/>
  <agent name="X"><possesses capability="c" score="-1"/></agent>
  <team/>
</roleModel>)",
                          "roles.xml", diags);
  INFO(diags.str());
  CHECK_FALSE(m.has_value());
  CHECK(diags.mentions("roles.xml:3: capability 'a' is declared twice"));
  CHECK(diags.mentions("roles.xml:4: role 'R' extends unknown role 'Missing'"));
  CHECK(diags.mentions("roles.xml:5: role 'R' requires unknown capability 'b'"));
  CHECK(diags.mentions("roles.xml:6: achieves score"));
  CHECK(diags.mentions("inheritance cycle"));
  CHECK(diags.mentions("roles.xml:10: agent 'X' possesses unknown capability 'c'"));
  CHECK(diags.mentions("roles.xml:11: unexpected <team>"));
}

TEST_CASE("the application goal and role models agree") {
  core::Diagnostics diags;
  auto goals = loadGoalModel("configs/CollBingGoals.xml", diags);
  auto roles = loadRoleModel("configs/CollBingRoles.xml", diags);
  REQUIRE(goals.has_value());
  REQUIRE(roles.has_value());
  checkModels(*goals, *roles, diags);
  INFO(diags.str());
  CHECK(diags.ok());
}

TEST_CASE("a leaf goal no role achieves is reported") {
  core::Diagnostics diags;
  auto goals = parseGoalModel(
      R"(<goalModel><goal name="R"><goal name="A"/><goal name="B"/></goal></goalModel>)", "g.xml",
      diags);
  auto roles = parseRoleModel(
      R"(<roleModel><role name="X"><achieves goal="A"/><achieves goal="R"/></role></roleModel>)",
      "r.xml", diags);
  REQUIRE(goals.has_value());
  REQUIRE(roles.has_value());
  checkModels(*goals, *roles, diags);
  CHECK(diags.mentions("g.xml:1: leaf goal 'B' is achieved by no role"));
  CHECK(diags.mentions("r.xml:1: role 'X' achieves 'R', which is not a leaf goal"));
}
