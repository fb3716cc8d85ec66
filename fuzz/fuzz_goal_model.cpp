// Fuzzes the goal model loaders (<goalModel> and agentTool III <GoalDiagram>). A model that
// loads is instantiated: the GoalTree is initialized and every active leaf is achieved in turn,
// raising each of its goal's events once with the declared parameters, until nothing is active.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "collbing/organization/goal_tree.h"
#include "collbing/organization/model_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace collbing::org;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  collbing::core::Diagnostics diags;
  std::optional<GoalModel> model = parseGoalModel(text, "fuzz.xml", diags);
  if (model.has_value() != diags.ok()) {
    __builtin_trap();
  }
  if (!model) {
    return 0;
  }
  GoalTree tree(*model, GoalTree::Options{true});
  tree.initialize();
  // Bounded: every round achieves one leaf; events may create more.
  for (int round = 0; round < 64 && !tree.finished(); ++round) {
    const auto leaves = tree.activeLeaves();
    if (leaves.empty()) {
      break;
    }
    const InstanceId leaf = leaves.front();
    for (const TriggerSpec& t : tree.model().triggers()) {
      if (tree.instance(leaf).state != GoalState::kActive ||
          !tree.model().declaresEvent(tree.instance(leaf).spec, t.event)) {
        continue;
      }
      Params params;
      for (const std::string& p : t.params) {
        params[p] = std::to_string(round);
      }
      const std::size_t before = tree.size();
      const TreeChanges changes = tree.raise(leaf, t.event, params);
      if (!changes.ok() && tree.size() != before) {
        __builtin_trap();  // a refused event changes nothing
      }
    }
    if (tree.instance(leaf).state == GoalState::kActive) {
      tree.achieve(leaf);
    }
  }
  return 0;
}
