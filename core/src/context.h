// Internal: what every DEMiR-CF module of one instance shares. Not part of the public API.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <utility>

#include <spdlog/logger.h>
#include <spdlog/spdlog.h>

#include "collbing/core/demircf.h"
#include "id_index.h"

namespace collbing::core::detail {

/// One logger per module, named like the seed's Java packages.
struct Loggers {
  std::shared_ptr<spdlog::logger> root, allocation, consistency, dptss, model, modelupdate, event;
  static Loggers create(const AgentId& self, const LogConfig& config);
};

// Logging macros that cost one branch when a level is disabled or logging is off.
#define COLLBING_LOG(logger, lvl, ...)           \
  do {                                           \
    if ((logger) && (logger)->should_log(lvl)) { \
      (logger)->log(lvl, __VA_ARGS__);           \
    }                                            \
  } while (0)
#define CB_DEBUG(logger, ...) COLLBING_LOG(logger, spdlog::level::debug, __VA_ARGS__)
#define CB_INFO(logger, ...) COLLBING_LOG(logger, spdlog::level::info, __VA_ARGS__)
#define CB_WARN(logger, ...) COLLBING_LOG(logger, spdlog::level::warn, __VA_ARGS__)

struct Context {
  Context(AgentId self_id, CapabilitySet caps, TimingConfig timing_config,
          DEMiRCF::Dependencies deps, const LogConfig& log_config)
      : self(std::move(self_id)),
        capabilities(std::move(caps)),
        timing(timing_config),
        agent(deps.agent),
        output(deps.output),
        clock(deps.clock),
        costs(deps.costs),
        observer(deps.observer),
        log(Loggers::create(self, log_config)) {}

  AgentId self;
  CapabilitySet capabilities;
  TimingConfig timing;
  Agent& agent;
  MessageOutput& output;
  const Clock& clock;
  const CostFunction& costs;
  Observer* observer;
  Loggers log;

  Vec2 location;
  double resource_capacity = 0.0;  ///< 0: no resource; tasks that need capacity are ineligible
  bool silenced = false;
  Counters counters;

  Turn now() const { return clock.now(); }

  /// A message from this agent, with sender, capabilities, location and time filled in.
  Message makeMessage(MessageType type, const Task* task = nullptr) const {
    Message m;
    m.type = type;
    m.sender = self;
    m.sender_capabilities = capabilities;
    m.sender_location = location;
    m.sent_at = now();
    if (task != nullptr) {
      m.task = *task;
      m.task_id_hash = idHash(task->id.value);  // once here, not at each receiver
    }
    return m;
  }

  /// Broadcasts `m` unless this agent is silenced.
  void send(Message m) {
    if (silenced) {
      return;
    }
    ++counters.sent;
    ++counters.sent_by_type[static_cast<std::size_t>(m.type)];
    if (m.type == MessageType::kWarning) {
      ++counters.warnings;
      if (observer != nullptr) {
        observer->warningIssued(self, m);
      }
    }
    if (observer != nullptr) {
      observer->messageSent(m);
    }
    CB_DEBUG(log.root, "send {} task='{}' to='{}' cost={}", nameOf(m.type), m.task.id.value,
             m.recipient.value, m.cost);
    output.broadcast(std::move(m));
  }

  /// This agent's cost for `task`, given what it is committed to.
  double ownCost(const Task& task, const Task* current,
                 const std::vector<AgentView>* others) const {
    return costs.getCost(task, costContext(current, others));
  }

  /// This agent's costs of `tasks` given `current` (one CostFunction::getCosts call):
  /// out[i] == ownCost(*tasks[i], current, others).
  void ownCosts(std::span<const Task* const> tasks, const Task* current,
                const std::vector<AgentView>* others, std::span<double> out) const {
    const CostContext ctx = costContext(current, others);
    costs.getCosts(tasks, std::span<const CostContext>(&ctx, 1), out);
  }

  /// What a cost function sees of this agent now, committed to `current`.
  CostContext costContext(const Task* current, const std::vector<AgentView>* others) const {
    CostContext ctx;
    ctx.agent = self;
    ctx.location = location;
    ctx.current_task = current;
    ctx.others = others;
    ctx.now = now();
    return ctx;
  }

  bool canExecute(const Task& task) const {
    return capabilities.containsAll(task.required) && hasCapacityFor(task);
  }
  /// canExecute's resource part.
  bool hasCapacityFor(const Task& task) const {
    return task.required_capacity <= 0.0 || task.required_capacity <= resource_capacity;
  }
};

/// Lower cost wins; equal costs go to the lower agent id. True when (a_cost, a) beats (b_cost, b).
inline bool beats(double a_cost, const AgentId& a, double b_cost, const AgentId& b) {
  if (a_cost != b_cost) {
    return a_cost < b_cost;
  }
  return a < b;
}

}  // namespace collbing::core::detail
