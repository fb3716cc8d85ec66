#include "collbing/app/cost_functions.h"

#include <atomic>
#include <cassert>

#include <pugixml.hpp>

#include "collbing/configio/files.h"
#include "collbing/configio/numbers.h"
#include "collbing/configio/xml_reader.h"
#include "collbing/core/random.h"

namespace collbing::app {

namespace {

std::optional<core::Vec2> pickup(const core::Task& t) {
  auto x = t.params.find("x");
  auto y = t.params.find("y");
  if (x == t.params.end() || y == t.params.end()) {
    return std::nullopt;
  }
  const std::optional<double> px = configio::parseReal(x->second);
  const std::optional<double> py = configio::parseReal(y->second);
  if (!px || !py) {
    return std::nullopt;
  }
  return core::Vec2{*px, *py};
}

template <class T>
std::unique_ptr<core::CostFunction> make(const CostSettings& s) {
  return std::make_unique<T>(s);
}

}  // namespace

double DistanceToObjectCost::getCost(const core::Task& task, const core::CostContext& c) const {
  const auto target = pickup(task);
  if (!target) {
    return 0.0;
  }
  const core::Task* cur = c.current_task;
  if (cur == nullptr || cur->id == task.id) {
    return core::distance(c.location, *target);
  }
  const auto cur_pickup = pickup(*cur);
  if (!cur_pickup) {
    return core::distance(c.location, *target) + s_.busy_penalty;
  }
  return core::distance(c.location, *cur_pickup) + core::distance(*cur_pickup, s_.building) +
         core::distance(s_.building, *target);
}

core::Task withPickupAt(const core::Task& task, core::Vec2 at) {
  core::Task out = task;
  auto x = out.params.find("x");
  auto y = out.params.find("y");
  if (x == out.params.end() || y == out.params.end()) {
    return out;
  }
  x->second = configio::formatExact(at.x);
  y->second = configio::formatExact(at.y);
  return out;
}

double RandomCost::getCost(const core::Task& task, const core::CostContext& c) const {
  // DPTSS asks for one task's cost for agent after agent: the task's part of the seed is
  // remembered per thread (robots may decide on several), keyed by what it depends on.
  struct Last {
    std::uint64_t seed = 0;
    std::string task;
    std::uint64_t h = 0;
    bool valid = false;
  };
  thread_local Last last;
  if (!last.valid || last.seed != s_.seed || last.task != task.id.value) {
    last.seed = s_.seed;
    last.task = task.id.value;
    last.h = core::Rng::deriveSeed(s_.seed, task.id.value);
    last.valid = true;
  }
  const std::uint64_t h = core::Rng::deriveSeed(last.h, c.agent.value);
  core::Rng r(h);
  const double busy =
      c.current_task != nullptr && c.current_task->id != task.id ? s_.busy_penalty : 0.0;
  return r.uniform(0.0, 10.0) + busy;
}

void RandomCost::getCosts(std::span<const core::Task* const> tasks,
                          std::span<const core::CostContext> contexts,
                          std::span<double> out) const {
  // getCost's arithmetic, with deriveSeed(h, agent) split into the agent's fnv1a (once per
  // context) and the mix (once per pair).
  thread_local std::vector<std::uint64_t> agent_fnv;
  agent_fnv.resize(contexts.size());
  for (std::size_t j = 0; j < contexts.size(); ++j) {
    agent_fnv[j] = base::fnv1a(contexts[j].agent.value);
  }
  std::size_t k = 0;
  for (const core::Task* task : tasks) {
    const std::uint64_t ht = core::Rng::deriveSeed(s_.seed, task->id.value);
    for (std::size_t j = 0; j < contexts.size(); ++j) {
      const core::CostContext& c = contexts[j];
      core::Rng r(core::Rng::deriveSeedHashed(ht, agent_fnv[j]));
      const double busy =
          c.current_task != nullptr && c.current_task->id != task->id ? s_.busy_penalty : 0.0;
      out[k++] = r.uniform(0.0, 10.0) + busy;
    }
  }
}

const CostFunctionRegistry& CostFunctionRegistry::builtin() {
  static const CostFunctionRegistry r = [] {
    CostFunctionRegistry reg;
    reg.add({"DistanceToObjectCost", "distance from the agent to the pickup location (x, y)",
             &make<DistanceToObjectCost>});
    reg.add({"UpperLayerDistanceCost",
             "DistanceToObjectCost plus 30 m: lower layers' tasks of the same robots go first",
             &make<UpperLayerDistanceCost>});
    reg.add({"RandomCost", "a seeded pseudo-random cost, stable per task and agent",
             &make<RandomCost>});
    return reg;
  }();
  return r;
}

CostMappingLoad parseCostMapping(std::string_view xml, std::string_view filename,
                                 const CostFunctionRegistry& registry) {
  CostMappingLoad out;
  configio::XmlReader reader(xml, filename, out.diagnostics);
  pugi::xml_document doc;
  if (!reader.load(doc)) {
    return out;
  }
  const pugi::xml_node root = doc.document_element();
  if (std::string_view(root.name()) != "cost-functions") {
    reader.report(
        root, "expected root element <cost-functions>, found <" + std::string(root.name()) + ">");
    return out;
  }
  CostMapping m;
  for (pugi::xml_node cf : root.children()) {
    if (cf.type() != pugi::node_element) {
      continue;
    }
    if (std::string_view(cf.name()) != "cost-function") {
      reader.report(cf,
                    "unknown element <" + std::string(cf.name()) + "> (expected <cost-function>)");
      continue;
    }
    const pugi::xml_attribute type = cf.attribute("type");
    if (!type) {
      reader.report(cf, "<cost-function> needs a type attribute");
      continue;
    }
    if (registry.find(type.value()) == nullptr) {
      std::string known;
      for (const auto& e : registry.entries()) {
        known += (known.empty() ? "" : ", ") + e.name;
      }
      reader.report(
          cf, "unknown cost function '" + std::string(type.value()) + "' (known: " + known + ")");
      continue;
    }
    for (pugi::xml_node task : cf.children()) {
      if (task.type() != pugi::node_element) {
        continue;
      }
      if (std::string_view(task.name()) != "task") {
        reader.report(task, "unknown element <" + std::string(task.name()) + "> (expected <task>)");
        continue;
      }
      const pugi::xml_attribute goal = task.attribute("name");
      if (!goal || std::string_view(goal.value()).empty()) {
        reader.report(task, "<task> needs a name attribute (a goal name)");
        continue;
      }
      if (m.by_goal.count(goal.value()) != 0) {
        reader.report(task, "goal '" + std::string(goal.value()) +
                                "' already has a cost function (line " +
                                std::to_string(m.line_of_goal[goal.value()]) + ")");
        continue;
      }
      m.by_goal[goal.value()] = type.value();
      m.line_of_goal[goal.value()] = reader.line(task);
    }
  }
  if (out.diagnostics.ok()) {
    out.mapping = std::move(m);
  }
  return out;
}

CostMappingLoad loadCostMapping(const std::string& path, const CostFunctionRegistry& registry) {
  CostMappingLoad out;
  const auto text = configio::readTextFile(path, out.diagnostics);
  if (!text) {
    return out;
  }
  return parseCostMapping(*text, path, registry);
}

TaskCostFunction::TaskCostFunction(const CostMapping& mapping, const CostFunctionRegistry& registry,
                                   const CostSettings& settings) {
  static std::atomic<std::uint64_t> instances{0};
  serial_ = ++instances;
  std::map<std::string, const core::CostFunction*> by_name;
  by_goal_.reserve(mapping.by_goal.size());
  for (const auto& [goal, name] : mapping.by_goal) {
    auto it = by_name.find(name);
    if (it == by_name.end()) {
      const auto* e = registry.find(name);
      assert(e != nullptr);
      owned_.push_back(e->make(settings));
      it = by_name.emplace(name, owned_.back().get()).first;
    }
    by_goal_[goal] = it->second;
  }
}

double TaskCostFunction::getCost(const core::Task& task, const core::CostContext& c) const {
  // DPTSS asks for one task's cost for agent after agent: remember the last goal's function,
  // per thread (robots may decide on several).
  struct Last {
    std::uint64_t owner = 0;
    std::string kind;
    const core::CostFunction* fn = nullptr;
  };
  thread_local Last last;
  if (last.owner != serial_ || task.kind != last.kind) {
    auto it = by_goal_.find(task.kind);
    assert(it != by_goal_.end() && "no cost function for this goal");
    last.owner = serial_;
    last.kind = task.kind;
    last.fn = it->second;
  }
  return last.fn->getCost(task, c);
}

const core::CostFunction& TaskCostFunction::of(const std::string& kind) const {
  auto it = by_goal_.find(kind);
  assert(it != by_goal_.end() && "no cost function for this goal");
  return *it->second;
}

void TaskCostFunction::getCosts(std::span<const core::Task* const> tasks,
                                std::span<const core::CostContext> contexts,
                                std::span<double> out) const {
  const std::size_t n = contexts.size();
  for (std::size_t i = 0; i < tasks.size();) {
    const std::string& kind = tasks[i]->kind;
    std::size_t end = i + 1;
    while (end < tasks.size() && tasks[end]->kind == kind) {
      ++end;
    }
    of(kind).getCosts(tasks.subspan(i, end - i), contexts, out.subspan(i * n, (end - i) * n));
    i = end;
  }
}

}  // namespace collbing::app
