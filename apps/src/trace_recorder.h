// The run's event records in the trace (docs/trace.md): what robots report (plans, blocks, goal
// events, messages sent), task-state changes of their allocators, lost message copies,
// failures, overlaps, organization problems and how the run ended. It only writes: what a
// record means for the run (a task achieved, progress) is told to the metrics and the run
// limits by the simulation, which wires them. The viewer's records (poses, stages, goal trees,
// agent models) are the ViewRecorder's (view_record.h).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "collbing/app/trace.h"
#include "robot.h"

namespace collbing::app::detail {

class TraceRecorder {
 public:
  /// `robots` (in id order) and `by_name` are the simulation's; both outlive the recorder and
  /// may still be filled after it is made.
  TraceRecorder(Trace& trace, const physics::World& world,
                const std::vector<std::unique_ptr<Robot>>& robots,
                const std::map<std::string, Robot*>& by_name)
      : trace_(trace), world_(world), robots_(robots), by_name_(by_name) {}

  /// The "start" record (turn 0, first line).
  void start(std::uint64_t seed, int blocks, int schema);

  // What robots report (RobotEvents), recorded at the world's turn.
  void planStarted(const std::string& robot, const core::Task& task);
  void planStopped(const std::string& robot, const core::Task& task, std::string_view why);
  void blockEvent(const std::string& robot, std::string_view what, physics::BlockId block);
  void goalEvent(const std::string& robot, const core::Task& task, std::string_view event,
                 const core::TaskParams& params);
  void goalEvents(const std::string& robot, const core::Task& task, std::string_view event,
                  std::string_view param, int first, int last);
  void sent(const std::string& robot, const core::Message& m);
  void sent(const std::string& robot, const RadioMessage& m);

  /// A task model of `agent`'s allocator changed state (core::Observer), recorded at `now`, with
  /// the holder the record names (`holderOf`, read when the state changed).
  void taskState(const core::AgentId& agent, const core::Task& task, core::TaskState from,
                 core::TaskState to, core::Turn now, std::string_view by);
  /// Who a change of `agent`'s model of `task` to `to` names as auctioneer or executor (its
  /// allocator's holderOf, now); empty for states that name nobody.
  std::string holderOf(const core::AgentId& agent, const core::Task& task,
                       core::TaskState to) const;
  /// The radio dropped the copy of `m` from `from` to `to`.
  void lost(physics::RobotId from, physics::RobotId to, const RadioMessage& m);
  void failed(const std::string& robot);
  void recovered(const std::string& robot);
  /// `task` started being executed by `robots` robots at once.
  void overlap(const core::TaskId& task, int robots);
  /// The problems each robot's allocator met since the last call.
  void problems();
  void complete();
  void incomplete(const std::string& reason);

 private:
  Trace& trace_;
  const physics::World& world_;
  const std::vector<std::unique_ptr<Robot>>& robots_;
  const std::map<std::string, Robot*>& by_name_;
  std::vector<std::size_t> problems_seen_;  // per robot: problems already recorded
};

}  // namespace collbing::app::detail
