#include "trace_recorder.h"

#include <array>
#include <span>

namespace collbing::app::detail {

void TraceRecorder::start(std::uint64_t seed, int blocks, int schema) {
  trace_.write(0, {{"type", "start"},
                   {"seed", seed},
                   {"robots", robots_.size()},
                   {"blocks", blocks},
                   {"schema", schema}});
}

void TraceRecorder::planStarted(const std::string& robot, const core::Task& task) {
  trace_.write(world_.turn(), {{"type", "plan_start"}, {"robot", robot}, {"task", task.id.value}});
}

void TraceRecorder::planStopped(const std::string& robot, const core::Task& task,
                                std::string_view why) {
  trace_.write(world_.turn(), {{"type", "plan_stop"},
                               {"robot", robot},
                               {"task", task.id.value},
                               {"why", std::string(why)}});
}

void TraceRecorder::blockEvent(const std::string& robot, std::string_view what,
                               physics::BlockId block) {
  const auto p = world_.blockPosition(block);
  trace_.write(world_.turn(), {{"type", std::string(what)},
                               {"robot", robot},
                               {"block", block.value},
                               {"x", p.x},
                               {"y", p.y}});
}

void TraceRecorder::goalEvent(const std::string& robot, const core::Task& task,
                              std::string_view event, const core::TaskParams& params) {
  trace_.write(world_.turn(), {{"type", "goal_event"},
                               {"robot", robot},
                               {"task", task.id.value},
                               {"event", std::string(event)},
                               {"params", params}});
}

void TraceRecorder::goalEvents(const std::string& robot, const core::Task& task,
                               std::string_view event, std::string_view param, int first,
                               int last) {
  trace_.write(world_.turn(), {{"type", "goal_events"},
                               {"robot", robot},
                               {"task", task.id.value},
                               {"event", event},
                               {"param", param},
                               {"first", first},
                               {"last", last}});
}

void TraceRecorder::sent(const std::string& robot, const core::Message& m) {
  std::array<Trace::Field, 6> fields = {
      Trace::Field{"type", "send"}, {"from", robot}, {"message", core::nameOf(m.type)},
      {"task", m.task.id.value},    {"", ""},        {"", ""}};
  std::size_t n = 4;
  if (!m.recipient.empty()) {
    fields[n++] = {"to", m.recipient.value};
  }
  if (m.type == core::MessageType::kBid || m.type == core::MessageType::kExecution ||
      m.type == core::MessageType::kAuction) {
    fields[n++] = {"cost", m.cost};
  }
  if (!m.achieved.empty()) {
    fields[n++] = {"tasks", static_cast<std::int64_t>(m.achieved.size())};  // a batched relay
  }
  trace_.write(world_.turn(), std::span<const Trace::Field>(fields.data(), n));
}

void TraceRecorder::sent(const std::string& robot, const RadioMessage& m) {
  if (const core::Message* c = m.coreMessage()) {
    sent(robot, *c);
    return;
  }
  trace_.write(world_.turn(), {{"type", "send"}, {"from", robot}, {"message", m.name()}});
}

std::string TraceRecorder::holderOf(const core::AgentId& agent, const core::Task& task,
                                    core::TaskState to) const {
  if (to != core::TaskState::kOthersAuctioned && to != core::TaskState::kOthersInexec) {
    return {};
  }
  const auto it = by_name_.find(agent.value);
  return it == by_name_.end() ? std::string() : it->second->allocator().holderOf(task.id);
}

void TraceRecorder::taskState(const core::AgentId& agent, const core::Task& task,
                              core::TaskState from, core::TaskState to, core::Turn now,
                              std::string_view by) {
  if (to == core::TaskState::kOthersAuctioned || to == core::TaskState::kOthersInexec) {
    // Who the model names as auctioneer or executor (OthersInexec(B)).
    trace_.write(now, {{"type", "task_state"},
                       {"robot", agent.value},
                       {"task", task.id.value},
                       {"from", core::nameOf(from)},
                       {"to", core::nameOf(to)},
                       {"by", by}});
    return;
  }
  trace_.write(now, {{"type", "task_state"},
                     {"robot", agent.value},
                     {"task", task.id.value},
                     {"from", core::nameOf(from)},
                     {"to", core::nameOf(to)}});
}

void TraceRecorder::lost(physics::RobotId from, physics::RobotId to, const RadioMessage& m) {
  trace_.write(world_.turn(), {{"type", "lost"},
                               {"from", robots_[from.value]->name()},
                               {"to", robots_[to.value]->name()},
                               {"message", m.name()},
                               {"task", m.task()}});
}

void TraceRecorder::failed(const std::string& robot) {
  trace_.write(world_.turn(), {{"type", "fail"}, {"robot", robot}});
}

void TraceRecorder::recovered(const std::string& robot) {
  trace_.write(world_.turn(), {{"type", "recover"}, {"robot", robot}});
}

void TraceRecorder::overlap(const core::TaskId& task, int robots) {
  trace_.write(world_.turn(), {{"type", "overlap"}, {"task", task.value}, {"robots", robots}});
}

void TraceRecorder::problems() {
  problems_seen_.resize(robots_.size(), 0);
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const auto problems = robots_[i]->allocator().problems();
    for (std::size_t k = problems_seen_[i]; k < problems.size(); ++k) {
      trace_.write(world_.turn(),
                   {{"type", "org_problem"}, {"robot", robots_[i]->name()}, {"what", problems[k]}});
    }
    problems_seen_[i] = problems.size();
  }
}

void TraceRecorder::complete() {
  trace_.write(world_.turn(), {{"type", "complete"}});
}

void TraceRecorder::incomplete(const std::string& reason) {
  trace_.write(world_.turn(), {{"type", "incomplete"}, {"reason", reason}});
}

}  // namespace collbing::app::detail
