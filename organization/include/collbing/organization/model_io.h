// Loading goal and role models from XML: collbing's own formats (<goalModel>, <roleModel>)
// and agentTool III files (<GoalDiagram>, <RoleDiagram>). The format is chosen by the root
// element, never by the file extension. Every problem is reported as "file:line: ..." (all of
// them, not just the first); a missing or unreadable file is a diagnostic too.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "collbing/core/diagnostics.h"
#include "collbing/organization/goal_model.h"
#include "collbing/organization/role_model.h"

namespace collbing::org {

enum class ModelFormat {
  kUnknown,
  kGoalModel,       ///< <goalModel> (collbing)
  kRoleModel,       ///< <roleModel> (collbing)
  kAgentToolGoals,  ///< <GoalDiagram> (agentTool III .goal)
  kAgentToolRoles,  ///< <RoleDiagram> (agentTool III .role)
};

std::string_view toString(ModelFormat format);
constexpr bool isGoalFormat(ModelFormat f) {
  return f == ModelFormat::kGoalModel || f == ModelFormat::kAgentToolGoals;
}
constexpr bool isRoleFormat(ModelFormat f) {
  return f == ModelFormat::kRoleModel || f == ModelFormat::kAgentToolRoles;
}

/// The format of an XML text, from its root element (kUnknown when it is not XML or the
/// root element is not one of the four).
ModelFormat detectFormat(std::string_view xml_text);

/// Reads a whole file; reports "file: cannot read ..." and returns nothing on failure.
std::optional<std::string> readTextFile(const std::filesystem::path& path,
                                        core::Diagnostics& diags);

/// Parses a goal model (<goalModel> or <GoalDiagram>). `file` names it in diagnostics.
std::optional<GoalModel> parseGoalModel(std::string_view text, const std::string& file,
                                        core::Diagnostics& diags);
std::optional<GoalModel> loadGoalModel(const std::filesystem::path& path, core::Diagnostics& diags);

/// Parses a role model (<roleModel> or <RoleDiagram>).
std::optional<RoleModel> parseRoleModel(std::string_view text, const std::string& file,
                                        core::Diagnostics& diags);
std::optional<RoleModel> loadRoleModel(const std::filesystem::path& path, core::Diagnostics& diags);

}  // namespace collbing::org

namespace collbing::org {

/// What one model file holds, for `validate` commands.
struct ModelSummary {
  std::string file;
  ModelFormat format = ModelFormat::kUnknown;
  std::string name;
  std::size_t goals = 0;  ///< Goals (for a role model: goals it refers to).
  std::size_t leaves = 0;
  std::size_t triggers = 0;  ///< Positive triggers.
  std::size_t negative_triggers = 0;
  std::size_t precedes = 0;
  std::size_t roles = 0;
  std::size_t capabilities = 0;
  std::size_t agents = 0;
  /// One line: "file: goal model 'name': 13 goals (9 leaves), 8 triggers, ...".
  std::string str() const;
};

/// Loads every file as a goal or role model, chosen by its root element, and returns a summary
/// for each one that is valid. Every problem goes to `diags`. When exactly one goal model and
/// one role model are given and both are valid, they are also checked against each other
/// (checkModels).
std::vector<ModelSummary> validateModelFiles(const std::vector<std::filesystem::path>& files,
                                             core::Diagnostics& diags);

}  // namespace collbing::org
