#include "collbing/organization/model_io.h"

namespace collbing::org {

std::string ModelSummary::str() const {
  std::string out = file + ": " + std::string(toString(format));
  if (!name.empty()) {
    out += " '" + name + "'";
  }
  out += ": ";
  if (isGoalFormat(format)) {
    out += std::to_string(goals) + " goals (" + std::to_string(leaves) + " leaves), " +
           std::to_string(triggers) + " triggers, " + std::to_string(negative_triggers) +
           " negative triggers, " + std::to_string(precedes) + " precedes";
  } else {
    out += std::to_string(roles) + " roles, " + std::to_string(capabilities) + " capabilities, " +
           std::to_string(goals) + " goals, " + std::to_string(agents) + " agents";
  }
  return out;
}

std::vector<ModelSummary> validateModelFiles(const std::vector<std::filesystem::path>& files,
                                             core::Diagnostics& diags) {
  std::vector<ModelSummary> out;
  std::vector<GoalModel> goal_models;
  std::vector<RoleModel> role_models;
  for (const auto& path : files) {
    const auto text = readTextFile(path, diags);
    if (!text) {
      continue;
    }
    const std::string file = path.string();
    const ModelFormat format = detectFormat(*text);
    ModelSummary s;
    s.file = file;
    s.format = format;
    if (isRoleFormat(format)) {
      auto m = parseRoleModel(*text, file, diags);
      if (!m) {
        continue;
      }
      s.name = m->name();
      s.roles = m->roles().size();
      s.capabilities = m->capabilities().size();
      s.goals = m->goals().size();
      s.agents = m->agents().size();
      role_models.push_back(std::move(*m));
    } else {
      auto m = parseGoalModel(*text, file, diags);  // also reports unknown formats
      if (!m) {
        continue;
      }
      s.name = m->name();
      s.goals = m->size();
      s.leaves = m->leaves().size();
      s.triggers = m->positiveTriggerCount();
      s.negative_triggers = m->negativeTriggerCount();
      s.precedes = m->precedes().size();
      goal_models.push_back(std::move(*m));
    }
    out.push_back(std::move(s));
  }
  if (goal_models.size() == 1 && role_models.size() == 1) {
    checkModels(goal_models.front(), role_models.front(), diags);
  }
  return out;
}

}  // namespace collbing::org
