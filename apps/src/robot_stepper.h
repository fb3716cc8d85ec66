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
//   show it, and the lowest unfinished robot never waits;
// - identifying a block (the only access that marks blocks, and it reads only the marks of the
//   block it identifies) waits only for the earlier robots within reach of that block
//   (awaitWorldNear): positions do not change in a phase, and an earlier robot farther away
//   cannot identify it, so every two identifications of a block still happen in robot order.
// Random draws come from per-robot streams already. A team allocator whose members share state
// (the central planner) runs its phases on one thread.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <span>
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
  RobotChannel(ReportSink& sink, RobotStepper& stepper, std::size_t index)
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
  void reachesWithin(double reach) override;
  void awaitWorldNear(core::Vec2 at, double radius) override;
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
  RobotStepper& stepper_;
  std::size_t index_;
  std::vector<std::function<void(ReportSink&)>> pending_;
};

/// Runs a phase's per-robot work on `threads` threads (the caller and threads - 1 workers):
/// robot i on thread i mod threads, each thread's robots in increasing order.
///
/// Nothing is locked while a phase runs: each thread publishes the index of its next unfinished
/// robot (written by it alone, on a cache line of its own), and a robot that must wait for the
/// robots before it (awaitTurn) reads the other threads' indices. Waits (a robot for the robots
/// before it, a worker for the next phase, the caller for the workers) spin briefly, then sleep
/// on the atomic (a futex); a thread wakes a sleeper only when one is sleeping.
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
  /// `positions`: every robot's position, unchanged while the phase runs (for awaitNear; empty:
  /// awaitNear waits as awaitTurn does).
  void run(const std::function<void(std::size_t)>& work, bool parallel = true,
           std::span<const core::Vec2> positions = {});

  /// True while a phase runs on several threads (channels buffer).
  bool parallel() const { return parallel_; }
  /// Returns once every robot before `index` has finished the running phase. Called by robot
  /// `index` itself, on its thread.
  void awaitTurn(std::size_t index) const;
  /// Returns once every robot before `index` that might reach objects within `radius` of `at`
  /// has finished the running phase: every robot within radius plus the largest reach declared
  /// (reachesWithin) of `at`. Called by robot `index` itself, on its thread.
  void awaitNear(std::size_t index, core::Vec2 at, double radius) const;
  /// A robot's near accesses reach this far from it (the stepper keeps the largest).
  void reachesWithin(double reach) { reach_ = std::max(reach_, reach); }

  /// Measure how the phases use their threads (RunOptions::profile): two thread-CPU clock reads
  /// per thread per phase, two wall-clock reads per wait.
  void setProfiling(bool on) { profiling_ = on; }
  ThreadTimes times() const;

 private:
  using Clock = std::chrono::steady_clock;
  /// One thread's counters, on a cache line of its own.
  struct alignas(64) Slot {
    double phase_cpu = 0.0;          // this phase
    double busy_cpu = 0.0;           // all phases
    Clock::time_point began, ended;  // this phase
    std::uint64_t awaits = 0;
    std::uint64_t waits = 0;
    double wait_s = 0.0;
    double wait_cpu = 0.0;  // spinning in waits (left out of phase_cpu)
  };
  /// A thread's progress in the running phase: its robots before `next` have finished (`next`
  /// is the index of its next unfinished robot, count_ once all have).
  struct alignas(64) Progress {
    std::atomic<std::uint32_t> next{0};
    std::atomic<std::uint32_t> sleepers{0};  // robots of other threads sleeping on `next`
  };
  void workerLoop(const std::stop_token& stop, int thread);
  void work(int thread);

  int threads_;
  std::vector<std::unique_ptr<RobotChannel>> channels_;
  // Written by the caller between phases; read by the workers after `generation_` moved.
  bool parallel_ = false;
  const std::function<void(std::size_t)>* work_ = nullptr;
  std::uint32_t count_ = 0;
  std::span<const core::Vec2> positions_;
  double reach_ = 0.0;                                    // the largest reachesWithin()
  std::unique_ptr<Progress[]> progress_;                  // per thread
  alignas(64) std::atomic<std::uint32_t> generation_{0};  // phases begun (wraps)
  std::atomic<std::uint32_t> start_sleepers_{0};          // workers sleeping on generation_
  std::atomic<bool> stopping_{false};
  alignas(64) std::atomic<std::uint32_t> busy_{0};  // workers in the running phase
  std::atomic<std::uint32_t> end_sleepers_{0};      // the caller, sleeping on busy_
  static thread_local Slot* t_slot;                 // the running thread's, while profiling
  bool profiling_ = false;
  mutable std::vector<Slot> slots_;    // per thread
  ThreadTimes totals_;                 // the phase-wide figures of times()
  std::vector<std::jthread> workers_;  // last: stopped and joined first
};

}  // namespace collbing::app::detail
