// Steps the robots' decide and act phases (docs/architecture.md, "The turn", 3 and 4) on one or
// more threads with the same results whatever their number (RunOptions::threads).
//
// Within a phase a robot reads its own state, last turn's inbox and a world nobody moves, and
// writes its own state and commands. What else it does goes through its RobotChannel:
// - what others see of it later (trace records, task-state changes, messages it sends) is
//   buffered per robot while the phase runs on several threads, and passed on after the phase
//   in robot order: the same calls, in the same order, as one thread makes;
// - before a capability reads or changes world state another robot's phase may change (block
//   holders and grabs, drops, block identification, structure occupancy) it waits until every
//   robot before it has finished the phase (awaitWorld). Each thread takes its robots in
//   increasing order, so such accesses happen in robot order, each seeing what one thread would
//   show it, and the lowest unfinished robot never waits.
// Random draws come from per-robot streams already. A team allocator whose members share state
// (the central planner) runs its phases on one thread.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "collbing/app/simulation.h"
#include "robot.h"

namespace collbing::app::detail {

/// Where a RobotChannel passes reports on: the simulation.
class ReportSink : public RobotEvents {
 public:
  /// A task model changed state; `by` is the holder the trace names (read when it changed).
  virtual void taskState(const core::AgentId& agent, const core::Task& task, core::TaskState from,
                         core::TaskState to, core::Turn now, std::string_view by) = 0;
  /// The holder a task_state record of `agent` names for a change to `to`, read now.
  virtual std::string holderOf(const core::AgentId& agent, const core::Task& task,
                               core::TaskState to) const = 0;
};

class RobotStepper;

/// One robot's reports: passed on at once, or buffered while its phase runs on several threads.
/// A buffered report keeps a reference to the robot name it was given (the Robot's own), copies
/// of everything else.
class RobotChannel final : public RobotEvents, public core::Observer {
 public:
  RobotChannel(ReportSink& sink, const RobotStepper& stepper, std::size_t index)
      : sink_(sink), stepper_(stepper), index_(index) {}

  // RobotEvents
  void planStarted(const std::string& robot, const core::Task& task) override;
  void planStopped(const std::string& robot, const core::Task& task, std::string_view why) override;
  void blockEvent(const std::string& robot, std::string_view what, physics::BlockId block) override;
  void goalEvent(const std::string& robot, const core::Task& task, std::string_view event,
                 const core::TaskParams& params) override;
  void goalEvents(const std::string& robot, const core::Task& task, std::string_view event,
                  std::string_view param, int first, int last) override;
  void send(const std::string& robot, physics::RobotId from, SharedMessage m) override;
  void awaitWorld() override;
  // core::Observer (the simulation wants task-state changes only)
  void taskStateChanged(const core::AgentId& agent, const core::Task& task, core::TaskState from,
                        core::TaskState to, core::Turn now) override;

  /// Passes on what was buffered, in report order, and forgets it.
  void replay();
  /// Reports buffered.
  std::size_t pending() const;

 private:
  bool buffering() const;
  ReportSink& sink_;
  const RobotStepper& stepper_;
  std::size_t index_;
  std::vector<std::function<void(ReportSink&)>> pending_;
};

/// Runs a phase's per-robot work on `threads` threads (the caller and threads - 1 workers):
/// robot i on thread i mod threads, each thread's robots in increasing order.
class RobotStepper {
 public:
  /// REQUIRES: threads >= 1.
  explicit RobotStepper(int threads);
  ~RobotStepper();
  RobotStepper(const RobotStepper&) = delete;
  RobotStepper& operator=(const RobotStepper&) = delete;

  int threads() const { return threads_; }
  /// The channel of the next robot (robots join in id order); lives as long as the stepper.
  RobotChannel& join(ReportSink& sink);

  /// Calls work(i) once for every robot i, then replays every channel in robot order. On one
  /// thread (or with `parallel` false) in order on the caller's thread, reports passed on at
  /// once; otherwise on every thread.
  void run(const std::function<void(std::size_t)>& work, bool parallel = true);

  /// True while a phase runs on several threads (channels buffer).
  bool parallel() const { return parallel_; }
  /// Returns once every robot before `index` has finished the running phase.
  void awaitTurn(std::size_t index) const;

  /// Measure how the phases use their threads (RunOptions::profile): two thread-CPU clock reads
  /// per thread per phase, two wall-clock reads per wait.
  void setProfiling(bool on) { profiling_ = on; }
  ThreadTimes times() const;

 private:
  using Clock = std::chrono::steady_clock;
  /// One thread's counters, on a cache line of its own.
  struct alignas(64) Slot {
    double phase_cpu = 0.0;                              // this phase
    double busy_cpu = 0.0;                               // all phases
    std::chrono::steady_clock::time_point began, ended;  // this phase
    std::uint64_t awaits = 0;
    std::uint64_t waits = 0;
    double wait_s = 0.0;
  };
  void workerLoop(const std::stop_token& stop, int thread);
  void work(int thread);
  void finished(std::size_t index);

  int threads_;
  std::vector<std::unique_ptr<RobotChannel>> channels_;
  bool parallel_ = false;
  const std::function<void(std::size_t)>* work_ = nullptr;
  std::size_t count_ = 0;
  std::atomic<std::size_t> prefix_{0};  // robots [0, prefix_) have finished the phase
  std::vector<unsigned char> done_;     // per robot, under mutex_
  mutable std::mutex mutex_;
  mutable std::condition_variable turn_;  // prefix_ advanced
  std::condition_variable start_;         // a phase began (generation_) or stop
  std::condition_variable end_;           // a worker finished its part
  std::uint64_t generation_ = 0;          // phases begun, under mutex_
  int busy_ = 0;                          // workers in the running phase, under mutex_
  mutable int waiting_ = 0;               // robots waiting in awaitTurn, under mutex_
  static thread_local Slot* t_slot;       // the running thread's, while profiling
  bool profiling_ = false;
  mutable std::vector<Slot> slots_;    // per thread
  ThreadTimes totals_;                 // the phase-wide figures of times()
  std::vector<std::jthread> workers_;  // last: stopped and joined first
};

}  // namespace collbing::app::detail
