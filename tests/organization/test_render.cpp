// Printing goal trees as text and Graphviz DOT.
#include <doctest/doctest.h>

#include "collbing/organization/render.h"
#include "conformance.h"

using namespace collbing::org;
using namespace collbing::org::testing;

namespace {
const char* kModel = R"(<goalModel name="demo">
  <goal name="Root" type="and">
    <goal name="Setup" auctioned="false">
      <trigger event="go" target="Work"><parameter name="n"/></trigger>
      <precedes target="Wrap"/>
    </goal>
    <goal name="Work"><parameter name="n"/></goal>
    <goal name="Wrap"/>
  </goal></goalModel>)";
}  // namespace

TEST_CASE("the specification tree prints as indented text with its relations") {
  const std::string text = specTreeText(modelFrom(kModel));
  CHECK(text ==
        "goal model demo\n"
        "  Root [AND]\n"
        "    Setup [not auctioned] --go(n)--> Work precedes Wrap\n"
        "    Work(n) [triggered]\n"
        "    Wrap\n");
}

TEST_CASE("the instance tree prints each instance with its parameters and state") {
  GoalTree tree(modelFrom(kModel));
  tree.initialize();
  raise(tree, "Setup[1]", "go", {{"n", "7"}});
  CHECK(instanceTreeText(tree) ==
        "Root[1] Active\n"
        "  Setup[1] Active\n"
        "  Wrap[1] Triggered\n"
        "  Work[1](n=7) Active\n");
}

TEST_CASE("both trees print as Graphviz digraphs") {
  GoalTree tree(modelFrom(kModel));
  tree.initialize();
  const std::string spec = specTreeDot(tree.model());
  CHECK(spec.rfind("digraph \"demo\" {", 0) == 0);
  CHECK(spec.find("style=dashed, label=\"go(n)\"") != std::string::npos);
  CHECK(spec.find("style=dotted") != std::string::npos);
  const std::string inst = instanceTreeDot(tree);
  CHECK(inst.find("Wrap[1]\\nTriggered") != std::string::npos);
  CHECK(inst.find("i0 -> i1;") != std::string::npos);
}
