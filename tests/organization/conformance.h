// Test helpers in the style of a GMoDS conformance harness: build a model from XML text, feed
// it events by instance label ("Spec[n]") and compare every state set after each event.
#pragma once

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "collbing/organization/goal_tree.h"
#include "collbing/organization/model_io.h"

namespace collbing::org::testing {

/// Parses a collbing goal model; fails the test (with the diagnostics) when it is invalid.
inline GoalModel modelFrom(const std::string& xml) {
  core::Diagnostics diags;
  auto model = parseGoalModel(xml, "test.xml", diags);
  INFO(diags.str());
  REQUIRE(model.has_value());
  return *model;
}

/// Space-separated labels, any order.
inline std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) {
    out.push_back(w);
  }
  std::sort(out.begin(), out.end());
  return out;
}

inline std::string joined(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  std::string out;
  for (const auto& s : v) {
    out += (out.empty() ? "" : " ") + s;
  }
  return out;
}

/// The expected content of every state set; sets left empty are expected to be empty.
struct Expect {
  std::string triggered{};
  std::string active{};
  std::string achieved{};
  std::string failed{};
  std::string obviated{};
  std::string removed{};
};

inline void check(const GoalTree& tree, const Expect& e) {
  CHECK(joined(tree.labels(GoalState::kTriggered)) == joined(words(e.triggered)));
  CHECK(joined(tree.labels(GoalState::kActive)) == joined(words(e.active)));
  CHECK(joined(tree.labels(GoalState::kAchieved)) == joined(words(e.achieved)));
  CHECK(joined(tree.labels(GoalState::kFailed)) == joined(words(e.failed)));
  CHECK(joined(tree.labels(GoalState::kObviated)) == joined(words(e.obviated)));
  CHECK(joined(tree.labels(GoalState::kRemoved)) == joined(words(e.removed)));
}

/// Labels of a list of instances, sorted and space-separated.
inline std::string labelsOf(const GoalTree& tree, const std::vector<InstanceId>& ids) {
  std::vector<std::string> v;
  for (InstanceId i : ids) {
    v.push_back(tree.label(i));
  }
  return joined(v);
}

inline InstanceId id(const GoalTree& tree, const std::string& label) {
  auto i = tree.findLabel(label);
  INFO("no instance " << label);
  REQUIRE(i.has_value());
  return *i;
}

inline TreeChanges achieve(GoalTree& tree, const std::string& label) {
  auto c = tree.achieve(id(tree, label));
  INFO(c.error);
  REQUIRE(c.ok());
  return c;
}

inline TreeChanges fail(GoalTree& tree, const std::string& label) {
  auto c = tree.fail(id(tree, label));
  INFO(c.error);
  REQUIRE(c.ok());
  return c;
}

inline TreeChanges raise(GoalTree& tree, const std::string& label, const std::string& event,
                         const Params& params = {}) {
  auto c = tree.raise(id(tree, label), event, params);
  INFO(c.error);
  REQUIRE(c.ok());
  return c;
}

}  // namespace collbing::org::testing
