// Typed plan parameters: conversion of a task's text parameters to the declared types, the
// type names goal models use, and the declarations of the built-in plans.
#include "collbing/plans/parameters.h"

#include <string_view>

#include <doctest/doctest.h>

#include "collbing/plans/registry.h"
#include "construction/plans.h"

using namespace collbing;
using namespace collbing::plans;

namespace {
const std::vector<ParamDecl> kDecls = {{"object", ParamType::kInteger, true, ""},
                                       {"x", ParamType::kNumber, true, ""},
                                       {"label", ParamType::kText, false, ""}};
}  // namespace

TEST_CASE("declared parameters arrive converted to their types and undeclared ones are dropped") {
  const PlanArgs args(kDecls, {{"object", "12"}, {"x", "3.500"}, {"label", "north"}, {"y", "1"}});
  CHECK(args.integer("object") == 12);
  CHECK(args.number("x") == 3.5);
  CHECK(args.text("label") == "north");
  CHECK_FALSE(args.has("y"));
  CHECK(args.problems().empty());
}

TEST_CASE("a parameter whose text does not convert is absent and named in the problems") {
  const PlanArgs args(kDecls, {{"object", "2.5"}, {"x", "7m"}});
  CHECK_FALSE(args.integer("object").has_value());
  CHECK_FALSE(args.number("x").has_value());
  CHECK_FALSE(args.text("label").has_value());
  CHECK(args.problems() ==
        std::vector<std::string>{"object='2.5' is not an integer", "x='7m' is not a number"});
}

TEST_CASE("a number parameter refuses infinities and empty text") {
  CHECK_FALSE(PlanArgs(kDecls, {{"x", "inf"}}).has("x"));
  CHECK_FALSE(PlanArgs(kDecls, {{"x", ""}}).has("x"));
  CHECK(PlanArgs(kDecls, {{"x", "-0.25"}}).number("x") == -0.25);
}

TEST_CASE("type names round-trip and an integer feeds a number but not the other way") {
  for (ParamType t : {ParamType::kNumber, ParamType::kInteger, ParamType::kText}) {
    CHECK(paramTypeNamed(nameOf(t)) == t);
  }
  CHECK_FALSE(paramTypeNamed("float").has_value());
  CHECK(feeds(ParamType::kInteger, ParamType::kNumber));
  CHECK_FALSE(feeds(ParamType::kNumber, ParamType::kInteger));
  CHECK_FALSE(feeds(ParamType::kText, ParamType::kNumber));
  CHECK(feeds(ParamType::kNumber, ParamType::kText));
}

TEST_CASE("declarations read as name: type with optional ones marked") {
  CHECK(describe(kDecls) == "object: integer, x: number, label?: text");
  CHECK(describe({}).empty());
}

TEST_CASE(
    "every delivery plan reads object, x and y, a find plan its optional n, and load nothing") {
  const auto& reg = construction::planRegistry();
  for (std::string_view goal :
       {"Push-object-A", "Push-object-B", "Push-object-C", "Add-object-B", "Add-object-C"}) {
    CAPTURE(goal);
    REQUIRE(reg.find(goal) != nullptr);
    CHECK(describe(reg.find(goal)->params) == "object: integer, x: number, y: number");
  }
  for (std::string_view goal : {"Find-object-A", "Find-object-B", "Find-object-C"}) {
    CAPTURE(goal);
    REQUIRE(reg.find(goal) != nullptr);
    CHECK(describe(reg.find(goal)->params) == "n?: integer");
  }
  REQUIRE(reg.find("Load-scenario") != nullptr);
  CHECK(reg.find("Load-scenario")->params.empty());
}

TEST_CASE("a registry of one's own takes a plan by name and makes it with its declarations") {
  PlanRegistry reg;
  reg.add(
      {"Wait", "does nothing", {{"turns", ParamType::kInteger, true, ""}}, [](const PlanEnv& env) {
         return makeIdlePlan(env);
       }});
  REQUIRE(reg.find("Wait") != nullptr);
  CHECK(reg.find("Wait")->params.size() == 1);
  CHECK(reg.find("Push-object-A") == nullptr);
  CHECK(reg.make("Push-object-A", PlanEnv{}) == nullptr);
}
