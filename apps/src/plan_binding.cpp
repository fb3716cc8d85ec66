#include "collbing/app/plan_binding.h"

namespace collbing::app {

namespace {

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

std::string article(plans::ParamType t) {
  return t == plans::ParamType::kInteger ? "an integer" : "a " + std::string(nameOf(t));
}

}  // namespace

void checkPlanBindings(const org::GoalModel& goals, const plans::PlanRegistry& plans,
                       core::Diagnostics& diags) {
  for (const auto leaf : goals.leaves()) {
    const org::GoalSpec& spec = goals.goal(leaf);
    const plans::PlanEntry* plan = plans.find(spec.name);
    if (plan == nullptr) {
      diags.add(spec.where.file, spec.where.line,
                "no plan achieves leaf goal " + quoted(spec.name) + " (plans: " +
                    (plans.entries().empty() ? std::string("none") : plans.namesText(", ")) + ")");
      continue;
    }
    for (const plans::ParamDecl& want : plan->params) {
      const org::ParamSpec* have = spec.param(want.name);
      if (have == nullptr) {
        if (want.required) {
          diags.add(spec.where.file, spec.where.line,
                    "goal " + quoted(spec.name) + " has no parameter " + quoted(want.name) +
                        ", which its plan reads (" + article(want.type) + ")");
        }
        continue;
      }
      if (have->type.empty()) {
        continue;
      }
      const auto type = plans::paramTypeNamed(have->type);
      if (!type || !plans::feeds(*type, want.type)) {
        diags.add(have->where.file, have->where.line,
                  "parameter " + quoted(want.name) + " of goal " + quoted(spec.name) +
                      " has type " + quoted(have->type) + ", but its plan reads " +
                      article(want.type) + (type ? "" : " (types: number, integer, text)"));
      }
    }
  }
}

}  // namespace collbing::app
