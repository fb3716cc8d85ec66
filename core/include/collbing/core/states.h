// The states of DEMiR-CF's finite-state models (docs/demircf.md has the full transition tables).
#pragma once

#include <string_view>

namespace collbing::core {

/// The state of a single-robot task in one agent's model.
enum class TaskState {
  kAvailable,        ///< Not achieved; nobody is known to execute or auction it.
  kSelfAuctioned,    ///< This agent's auction for the task is open.
  kOthersAuctioned,  ///< Another agent's auction for the task is open.
  kAwarded,          ///< Awarded to this agent (or chosen by its own auction); not started yet.
  kSelfInexec,       ///< This agent executes the task.
  kOthersInexec,     ///< Another agent executes the task.
  kUncertain,        ///< Its executor or auctioneer went silent; free to be selected again.
  kAchieved,         ///< Done. Absorbing.
};

/// The state of an agent model: another agent as this agent believes it to be.
enum class AgentState {
  kIdle,       ///< Heard from recently; not known to execute a task.
  kExecuting,  ///< Heard from recently; executing (or committed to) a task.
  kFailed,     ///< Silent for longer than commsTimeout.
};

/// The state of this agent itself (ThisAgentModel).
enum class SelfState {
  kIdle,        ///< No task; broadcasts MyLocation every execMsgCycle.
  kAuctioning,  ///< Idle with an auction of its own open.
  kExecuting,   ///< Executing a task; broadcasts Execution every execMsgCycle.
  kListening,   ///< Just recovered: listens for commsTimeout turns before selecting tasks.
  kFailed,      ///< Silenced by agentFailed(): sends nothing, ignores messages and events.
};

std::string_view nameOf(TaskState s);
std::string_view nameOf(AgentState s);
std::string_view nameOf(SelfState s);

/// True for Available and Uncertain: the states DPTSS calls FREE.
constexpr bool isFree(TaskState s) {
  return s == TaskState::kAvailable || s == TaskState::kUncertain;
}

}  // namespace collbing::core
