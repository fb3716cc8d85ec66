// XML loaders: format detection by root element, agentTool III .goal/.role files, missing and
// malformed files.
#include <filesystem>

#include <doctest/doctest.h>

#include "collbing/organization/model_io.h"

using namespace collbing;
using namespace collbing::org;

namespace {

// An agentTool III goal diagram written for these tests: the root comes last, a reference
// points forward, and one goal triggers and negatively triggers a sibling.
const char* kAtGoals = R"(<?xml version="1.0" encoding="UTF-8"?>
<GoalDiagram version="1.1" name="Relay Goal Model" embedded="false">
	<Goal id="00000000-0000-0000-0000-0000000000b1" name="Coordinate relay" number="2.1" preference="1.0" x="1" y="2" width="-1" height="-1" definition="" description="" color="No">
		<parameter name="plan" collection="" type="RelayPlan"/>
		<triggers name="addRunner" min="" max="">
			<child>00000000-0000-0000-0000-0000000000b2</child>
			<bendpoint x="3" y="4"/>
			<parameter name="leg" collection="" type="Leg"/>
		</triggers>
		<negative_triggers name="dropRunner" min="" max="">
			<child>00000000-0000-0000-0000-0000000000b2</child>
			<parameter name="leg" collection="" type="Leg"/>
		</negative_triggers>
	</Goal>
	<Goal id="00000000-0000-0000-0000-0000000000b2" name="Run leg" number="2.2" preference="1.0" x="5" y="6" width="-1" height="-1" definition="" description="" color="No">
		<parameter name="leg" collection="" type="Leg"/>
	</Goal>
	<Goal id="00000000-0000-0000-0000-0000000000a0" name="Succeed" number="2.0" preference="1.0" x="7" y="8" width="-1" height="-1" definition="" description="" color="No">
		<and>
			<child>00000000-0000-0000-0000-0000000000b1</child>
		</and>
		<and>
			<child>00000000-0000-0000-0000-0000000000b2</child>
		</and>
	</Goal>
</GoalDiagram>
)";

// The paired role diagram: goal stubs reuse ids of the goal file for different goals, and the
// role refers to capabilities declared after it.
const char* kAtRoles = R"(<?xml version="1.0" encoding="UTF-8"?>
<RoleDiagram version="1.1" name="Relay Role Model" embedded="true">
	<Goal id="00000000-0000-0000-0000-0000000000b2" name="Coordinate relay" number="0" preference="1.0" x="0" y="0" width="-1" height="-1" definition="" description="" color="No">
	</Goal>
	<Goal id="00000000-0000-0000-0000-0000000000b1" name="Run leg" number="1" preference="1.0" x="0" y="0" width="-1" height="-1" definition="" description="" color="No">
	</Goal>
	<Role id="00000000-0000-0000-0000-0000000000c1" name="Coach" x="0" y="0" width="10" height="10">
		<achieves name="achieves" score="1.0">
			<child>00000000-0000-0000-0000-0000000000b2</child>
		</achieves>
		<requires>
			<child>00000000-0000-0000-0000-0000000000d1</child>
		</requires>
	</Role>
	<Role id="00000000-0000-0000-0000-0000000000c2" name="Runner" x="0" y="0" width="10" height="10">
		<requires>
			<child>00000000-0000-0000-0000-0000000000d2</child>
		</requires>
		<achieves name="achieves" score="1.0">
			<child>00000000-0000-0000-0000-0000000000b1</child>
		</achieves>
		<requires>
			<child>00000000-0000-0000-0000-0000000000d1</child>
		</requires>
		<protocol name="talk"><child>00000000-0000-0000-0000-0000000000c1</child></protocol>
	</Role>
	<Capability id="00000000-0000-0000-0000-0000000000d1" name="RadioCapability" x="0" y="0" width="-1" height="-1">
	</Capability>
	<Capability id="00000000-0000-0000-0000-0000000000d2" name="RunCapability" x="0" y="0" width="-1" height="-1">
	</Capability>
</RoleDiagram>
)";

}  // namespace

TEST_CASE("the format is chosen by the root element, not the file name") {
  CHECK(toString(detectFormat(kAtGoals)) == "agentTool goal diagram");
  CHECK(toString(detectFormat(kAtRoles)) == "agentTool role diagram");
  CHECK(toString(detectFormat("<goalModel/>")) == "goal model");
  CHECK(toString(detectFormat("<roleModel/>")) == "role model");
  CHECK(toString(detectFormat("<other/>")) == "unknown");
  CHECK(toString(detectFormat("not xml <")) == "unknown");
  core::Diagnostics diags;
  CHECK(parseGoalModel(kAtGoals, "relay.role.xml", diags).has_value());
  CHECK_FALSE(parseGoalModel(kAtRoles, "relay.goal", diags).has_value());
  CHECK(diags.mentions("relay.goal:2: <RoleDiagram> is a role model"));
}

TEST_CASE("an agentTool goal diagram loads with its root, forward references and triggers") {
  core::Diagnostics diags;
  auto m = parseGoalModel(kAtGoals, "relay.goal", diags);
  INFO(diags.str());
  REQUIRE(m.has_value());
  CHECK(m->name() == "Relay Goal Model");
  CHECK(m->goal(m->root()).name == "Succeed");
  CHECK(m->size() == 3);
  CHECK(m->positiveTriggerCount() == 1);
  CHECK(m->negativeTriggerCount() == 1);
  const SpecId leg = *m->find("Run leg");
  CHECK(m->isTriggered(leg));
  CHECK(m->goal(leg).params == std::vector<std::string>{"leg"});
  CHECK(m->triggers().front().params == std::vector<std::string>{"leg"});
  CHECK(m->triggers().front().where.line == 5);
  REQUIRE(m->goal(leg).param("leg") != nullptr);
  CHECK(m->goal(leg).param("leg")->type == "Leg");
  CHECK(m->goal(leg).param("leg")->where.line == 16);
}

TEST_CASE("an agentTool role diagram links roles to goals by name with file-scoped ids") {
  core::Diagnostics diags;
  auto r = parseRoleModel(kAtRoles, "relay.role", diags);
  INFO(diags.str());
  REQUIRE(r.has_value());
  CHECK(r->roles().size() == 2);
  CHECK(r->capabilities().size() == 2);
  CHECK(r->goals().size() == 2);
  CHECK(r->achieves("Coach", "Coordinate relay") == 1.0);
  CHECK(r->achieves("Runner", "Run leg") == 1.0);
  CHECK(r->requiredCapabilities("Runner") ==
        std::vector<std::string>{"RadioCapability", "RunCapability"});
  auto g = parseGoalModel(kAtGoals, "relay.goal", diags);
  REQUIRE(g.has_value());
  checkModels(*g, *r, diags);
  CHECK(diags.ok());
}

TEST_CASE("agentTool files with dangling ids report each one with its line") {
  core::Diagnostics diags;
  auto r = parseRoleModel(R"(<RoleDiagram name="x">
  <Role id="r1" name="A">
    <requires><child>nope</child></requires>
    <achieves score="1.0"><child>g9</child></achieves>
  </Role>
  <Capability id="r1" name="C"/>
</RoleDiagram>)",
                          "x.role", diags);
  INFO(diags.str());
  CHECK_FALSE(r.has_value());
  CHECK(diags.mentions("x.role:3: <requires> of role 'A' refers to unknown capability id 'nope'"));
  CHECK(diags.mentions("x.role:4: <achieves> of role 'A' refers to unknown goal id 'g9'"));
  CHECK(diags.mentions("x.role:6: id 'r1' is used twice"));

  core::Diagnostics gd;
  auto g = parseGoalModel(R"(<GoalDiagram name="y">
  <Goal id="a" name="Root"><and><child>b</child></and><and><child>zz</child></and></Goal>
  <Goal id="b" name="Leaf"/>
</GoalDiagram>)",
                          "y.goal", gd);
  CHECK_FALSE(g.has_value());
  CHECK(gd.mentions("y.goal:2: <and> refers to unknown goal id 'zz'"));
}

TEST_CASE("the public agentTool sample pairs load unchanged") {
  const std::filesystem::path dir = "../shared/reference/agenttool-samples";
  if (!std::filesystem::exists(dir)) {
    MESSAGE("agentTool samples not present; skipped");
    return;
  }
  for (const char* base : {"LateralGoalModel.goal", "TicTacToeGoalModel.goal"}) {
    core::Diagnostics diags;
    auto m = loadGoalModel(dir / base, diags);
    INFO(base << "\n" << diags.str());
    CHECK(m.has_value());
  }
  for (const char* base : {"LateralRoleModel.role", "TicTacToeRoleModel.role"}) {
    core::Diagnostics diags;
    auto m = loadRoleModel(dir / base, diags);
    INFO(base << "\n" << diags.str());
    CHECK(m.has_value());
  }
}

TEST_CASE("a missing file is a diagnostic, not a crash") {
  core::Diagnostics diags;
  CHECK_FALSE(loadGoalModel("configs/no-such-model.xml", diags).has_value());
  CHECK_FALSE(loadRoleModel("configs/no-such-roles.xml", diags).has_value());
  CHECK(diags.size() == 2);
  CHECK(diags.mentions("configs/no-such-model.xml: no such file"));
}

TEST_CASE("malformed XML is reported at its line") {
  core::Diagnostics diags;
  CHECK_FALSE(parseGoalModel("<goalModel>\n  <goal name=\"A\">\n</goalModel>\n", "m.xml", diags)
                  .has_value());
  INFO(diags.str());
  CHECK(diags.mentions("m.xml:3: malformed XML"));
}

// --- Hostile input ----------------------------------------------------------------------------

TEST_CASE("a preference or score that is not a finite number is reported at its line") {
  core::Diagnostics diags;
  CHECK_FALSE(parseGoalModel(R"(<goalModel>
<goal name="Root" preference="nan"><goal name="A" preference="1e400"/><goal name="B" preference="-2"/></goal>
</goalModel>)",
                             "p.xml", diags)
                  .has_value());
  INFO(diags.str());
  CHECK(diags.size() == 3);
  CHECK(diags.mentions("p.xml:2: preference='nan' is not a finite number"));
  CHECK(diags.mentions("p.xml:2: preference='1e400' is not a finite number"));
  CHECK(diags.mentions("p.xml:2: preference='-2' must be in [0, 1e6]"));

  core::Diagnostics roles;
  CHECK_FALSE(parseRoleModel(R"(<roleModel>
<capability name="Move"/>
<role name="R"><requires capability="Move"/><achieves goal="G" score="nan"/></role>
<agent name="T"><possesses capability="Move" score="inf"/></agent>
</roleModel>)",
                             "r.xml", roles)
                  .has_value());
  INFO(roles.str());
  CHECK(roles.mentions("r.xml:3: score='nan' is not a finite number"));
  CHECK(roles.mentions("r.xml:4: score='inf' is not a finite number"));
}

TEST_CASE("goals nested more than 100 deep are refused instead of recursing without bound") {
  std::string xml = "<goalModel>";
  for (int i = 0; i < 150; ++i) {
    xml += "<goal name=\"G" + std::to_string(i) + "\">";
  }
  for (int i = 0; i < 150; ++i) {
    xml += "</goal>";
  }
  xml += "</goalModel>";
  core::Diagnostics diags;
  CHECK_FALSE(parseGoalModel(xml, "deep.xml", diags).has_value());
  CHECK(diags.mentions("deep.xml:1: goals nest more than 100 levels deep"));
}

TEST_CASE("a model file with more than 1000 goals or roles is refused") {
  std::string goals = "<goalModel><goal name=\"Root\">";
  for (int i = 0; i < 1001; ++i) {
    goals += "<goal name=\"G" + std::to_string(i) + "\"/>";
  }
  goals += "</goal></goalModel>";
  core::Diagnostics diags;
  CHECK_FALSE(parseGoalModel(goals, "many.xml", diags).has_value());
  CHECK(diags.size() == 1);
  CHECK(diags.mentions("many.xml:1: more than 1000 goals (1002)"));

  std::string roles = "<RoleDiagram>";
  for (int i = 0; i < 1001; ++i) {
    roles += "<Role id=\"r" + std::to_string(i) + "\" name=\"R" + std::to_string(i) + "\"/>";
  }
  roles += "</RoleDiagram>";
  core::Diagnostics rdiags;
  CHECK_FALSE(parseRoleModel(roles, "many.role", rdiags).has_value());
  CHECK(rdiags.size() == 1);
  CHECK(rdiags.mentions("many.role:1: more than 1000 roles (1001)"));
}
