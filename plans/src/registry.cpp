#include "collbing/plans/registry.h"

#include <cassert>

#include "construction/plans.h"

namespace collbing::plans {

namespace {

using P = PlanCapabilities;

template <BlockType T>
std::unique_ptr<Plan> findObject(const PlanEnv& env) {
  return detail::makeFindPlan(env, T);
}

template <BlockType T, caps::StructureStatus* P::*Dest, bool Gate>
std::unique_ptr<Plan> deliver(const PlanEnv& env) {
  return detail::makeDeliverPlan(env, T, Dest, Gate);
}

/// What every delivery plan reads: the block's id and where it was when the task was made.
std::vector<ParamDecl> blockAt() {
  return {{"object", ParamType::kInteger, true, "the block's id"},
          {"x", ParamType::kNumber, true, "where the block was seen, m"},
          {"y", ParamType::kNumber, true, "where the block was seen, m"}};
}

/// Find reads which of the objects of its type it stands for (its sector of the search area).
std::vector<ParamDecl> findParams() {
  return {{"n", ParamType::kInteger, false, "which object of its type, 1.., picks the sector"}};
}

}  // namespace

const PlanRegistry& PlanRegistry::builtin() {
  static const PlanRegistry r = [] {
    PlanRegistry reg;
    reg.add({"Load-scenario",
             "raises loadA/B/C(n) once per object of each type",
             {},
             &detail::makeLoadScenarioPlan});
    reg.add(
        {"Find-object-A",
         "sweeps its sector of the search area, then the rest, until it identifies an unclaimed A",
         findParams(), &findObject<BlockType::A>});
    reg.add(
        {"Find-object-B",
         "sweeps its sector of the search area, then the rest, until it identifies an unclaimed B",
         findParams(), &findObject<BlockType::B>});
    reg.add(
        {"Find-object-C",
         "sweeps its sector of the search area, then the rest, until it identifies an unclaimed C",
         findParams(), &findObject<BlockType::C>});
    reg.add({"Push-object-A", "pushes an A to the next free building cell", blockAt(),
             &deliver<BlockType::A, &P::building, false>});
    reg.add({"Push-object-B", "pushes a B to the B tower; raises adjacentB", blockAt(),
             &deliver<BlockType::B, &P::b_tower, false>});
    reg.add({"Push-object-C", "pushes a C to the C tower; raises adjacentC", blockAt(),
             &deliver<BlockType::C, &P::c_tower, false>});
    reg.add({"Add-object-B", "moves a B from its tower onto the building once every A is placed",
             blockAt(), &deliver<BlockType::B, &P::building, true>});
    reg.add({"Add-object-C",
             "moves a C from its tower onto the building once every A and B is placed", blockAt(),
             &deliver<BlockType::C, &P::building, true>});
    return reg;
  }();
  return r;
}

void PlanRegistry::add(PlanInfo info) {
  assert(info.make != nullptr && find(info.goal) == nullptr);
  entries_.push_back(std::move(info));
}

const PlanInfo* PlanRegistry::find(std::string_view goal) const {
  for (const auto& e : entries_) {
    if (e.goal == goal) {
      return &e;
    }
  }
  return nullptr;
}

std::unique_ptr<Plan> PlanRegistry::make(std::string_view goal, const PlanEnv& env) const {
  const PlanInfo* info = find(goal);
  if (info == nullptr) {
    return nullptr;
  }
  std::unique_ptr<Plan> plan = info->make(env);
  plan->declared_ = info->params;
  return plan;
}

std::unique_ptr<Plan> makePlan(std::string_view goal, const PlanEnv& env) {
  return PlanRegistry::builtin().make(goal, env);
}

}  // namespace collbing::plans
