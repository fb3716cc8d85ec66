#include "view_record.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "application.h"
#include "robot.h"

namespace collbing::app::detail {

namespace {

std::int64_t milli(double v) {
  return std::isfinite(v) ? static_cast<std::int64_t>(std::llround(v * 1000.0)) : 0;
}

nlohmann::json structureJson(const char* name, const physics::StructureDef& s) {
  return {{"name", name},
          {"origin", {s.origin.x, s.origin.y}},
          {"direction", {s.direction.x, s.direction.y}},
          {"cell_size", s.cell_size},
          {"cells", s.cell_count}};
}

}  // namespace

void ViewRecorder::scene(Trace& trace, const Scenario& scenario,
                         const std::vector<std::unique_ptr<Robot>>& robots) {
  if (!trace.recording()) {
    return;
  }
  const Trace::ViewScope view(trace);
  const auto& env = scenario.environment;
  nlohmann::json j;
  j["type"] = "scene";
  j["pose_period"] = pose_period_;
  j["turn_seconds"] = env.physics.turn_seconds;
  j["arena"] = {
      {"width", env.arena_width}, {"height", env.arena_height}, {"wall", env.wall_thickness}};
  nlohmann::json structures = nlohmann::json::array();
  for (const auto& st : makeApplication(scenario.application)->structures(env)) {
    structures.push_back(structureJson(st.record_name.c_str(), st.def));
  }
  j["structures"] = structures;
  if (!env.obstacles.empty()) {  // static boxes, each as [min x, min y, max x, max y]
    nlohmann::json boxes = nlohmann::json::array();
    for (const auto& o : env.obstacles) {
      boxes.push_back({o.min.x, o.min.y, o.max.x, o.max.y});
    }
    j["obstacles"] = boxes;
  }
  j["block_size"] = env.block_settings.size;
  std::string types;
  for (const auto& b : env.blocks) {
    types += env.kindName(b.kind).front();
  }
  j["blocks"] = types;
  j["robot_radius"] = env.robots.radius;
  j["sonar"] = {{"rays", scenario.agents.sensors.sonar_rays},
                {"range", scenario.agents.sensors.sonar_range}};
  nlohmann::json rs = nlohmann::json::array();
  for (const auto& r : robots) {
    nlohmann::json caps = nlohmann::json::array();
    for (const auto& c : r->def().capabilities) {
      caps.push_back(c.name);
    }
    rs.push_back({{"name", r->name()}, {"type", r->def().type}, {"capabilities", caps}});
  }
  j["robots"] = rs;
  trace.writeJson(0, j);
}

void ViewRecorder::afterTurn(Trace& trace, const physics::World& world,
                             const std::vector<std::unique_ptr<Robot>>& robots, bool last) {
  if (!trace.recording()) {
    return;
  }
  const Trace::ViewScope view(trace);
  const core::Turn now = world.turn();
  stages(trace, now, robots);
  goals(trace, now, robots);
  if (now % pose_period_ == 0 || last) {
    poses(trace, world, robots);
  }
  if (robots.size() <= kAgentModelsUpTo && (now % kAgentModelPeriod == 0 || last)) {
    agentModels(trace, now, robots);
  }
}

void ViewRecorder::stages(Trace& trace, core::Turn now,
                          const std::vector<std::unique_ptr<Robot>>& robots) {
  stages_.resize(robots.size());
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const Robot& r = *robots[i];
    const std::string_view task = r.executing() ? std::string_view(r.executing()->id.value) : "";
    const std::string_view phase = r.phase();
    key_.assign(task);
    key_ += '\n';
    key_.append(phase);
    if (key_ != stages_[i]) {
      stages_[i] = key_;
      trace.write(now, {{"type", "stage"}, {"robot", r.name()}, {"task", task}, {"stage", phase}});
    }
  }
}

void ViewRecorder::goals(Trace& trace, core::Turn now,
                         const std::vector<std::unique_ptr<Robot>>& robots) {
  goal_states_.resize(robots.size());
  goal_changes_.resize(robots.size(), ~std::uint64_t{0});
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const org::GoalTree* replica = robots[i]->allocator().goalTree();
    if (replica == nullptr) {
      continue;
    }
    const org::GoalTree& tree = *replica;
    if (tree.changes() == goal_changes_[i]) {
      continue;
    }
    goal_changes_[i] = tree.changes();
    const auto& instances = tree.instances();
    auto& seen = goal_states_[i];
    for (std::size_t k = 0; k < instances.size(); ++k) {
      const org::InstanceGoal& g = instances[k];
      if (k >= seen.size()) {
        const std::int64_t parent = g.parent ? static_cast<std::int64_t>(*g.parent) : -1;
        trace.write(now, {{"type", "goal"},
                          {"robot", robots[i]->name()},
                          {"id", k},
                          {"goal", tree.label(k)},
                          {"parent", parent},
                          {"state", org::toString(g.state)},
                          {"params", g.params}});
        seen.push_back(g.state);
      } else if (seen[k] != g.state) {
        trace.write(now, {{"type", "goal"},
                          {"robot", robots[i]->name()},
                          {"id", k},
                          {"state", org::toString(g.state)}});
        seen[k] = g.state;
      }
    }
  }
}

void ViewRecorder::poses(Trace& trace, const physics::World& world,
                         const std::vector<std::unique_ptr<Robot>>& robots) {
  robot_poses_.clear();
  for (const auto& r : robots) {
    const auto p = world.robotPosition(r->id());
    robot_poses_.insert(robot_poses_.end(),
                        {milli(p.x), milli(p.y), milli(world.robotHeading(r->id()))});
  }
  block_poses_.clear();
  for (const auto b : world.blocks()) {
    const auto p = world.blockPosition(b);
    const std::int64_t flags =
        (world.identified(b) ? 1 : 0) | (world.holder(b).has_value() ? 2 : 0);
    block_poses_.insert(block_poses_.end(),
                        {milli(p.x), milli(p.y), milli(world.blockAngle(b)), flags});
  }
  trace.write(world.turn(),
              {{"type", "poses"}, {"robots", robot_poses_}, {"blocks", block_poses_}});
}

void ViewRecorder::agentModels(Trace& trace, core::Turn now,
                               const std::vector<std::unique_ptr<Robot>>& robots) {
  for (const auto& r : robots) {
    if (r->failed() || !r->allocator().beliefs(beliefs_)) {
      continue;
    }
    nlohmann::json models = nlohmann::json::array();
    for (const auto& a : beliefs_.agents) {
      models.push_back(
          {a.name, a.state, milli(a.location.x), milli(a.location.y), a.task, a.last_heard});
    }
    trace.writeJson(
        now,
        {{"type", "agents"}, {"robot", r->name()}, {"self", beliefs_.self}, {"models", models}});
  }
}

}  // namespace collbing::app::detail
