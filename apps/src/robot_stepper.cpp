#include "robot_stepper.h"

#include <time.h>

#include <algorithm>
#include <cassert>

namespace collbing::app::detail {

namespace {

double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

}  // namespace

// --- RobotChannel -------------------------------------------------------------------------

bool RobotChannel::buffering() const {
  return stepper_.parallel();
}

void RobotChannel::planStarted(const std::string& robot, const core::Task& task) {
  if (!buffering()) {
    sink_.planStarted(robot, task);
    return;
  }
  pending_.emplace_back([&robot, task](ReportSink& s) { s.planStarted(robot, task); });
}

void RobotChannel::planStopped(const std::string& robot, const core::Task& task,
                               std::string_view why) {
  if (!buffering()) {
    sink_.planStopped(robot, task, why);
    return;
  }
  pending_.emplace_back(
      [&robot, task, why = std::string(why)](ReportSink& s) { s.planStopped(robot, task, why); });
}

void RobotChannel::blockEvent(const std::string& robot, std::string_view what,
                              physics::BlockId block) {
  if (!buffering()) {
    sink_.blockEvent(robot, what, block);
    return;
  }
  // The block's position is read when this is passed on: nothing moves during a phase.
  pending_.emplace_back([&robot, what = std::string(what), block](ReportSink& s) {
    s.blockEvent(robot, what, block);
  });
}

void RobotChannel::goalEvent(const std::string& robot, const core::Task& task,
                             std::string_view event, const core::TaskParams& params) {
  if (!buffering()) {
    sink_.goalEvent(robot, task, event, params);
    return;
  }
  pending_.emplace_back([&robot, task, event = std::string(event), params](ReportSink& s) {
    s.goalEvent(robot, task, event, params);
  });
}

void RobotChannel::goalEvents(const std::string& robot, const core::Task& task,
                              std::string_view event, std::string_view param, int first, int last) {
  if (!buffering()) {
    sink_.goalEvents(robot, task, event, param, first, last);
    return;
  }
  pending_.emplace_back(
      [&robot, task, event = std::string(event), param = std::string(param), first,
       last](ReportSink& s) { s.goalEvents(robot, task, event, param, first, last); });
}

void RobotChannel::send(const std::string& robot, physics::RobotId from, SharedMessage m) {
  if (!buffering()) {
    sink_.send(robot, from, std::move(m));
    return;
  }
  // The radio reads the sender's position, failed flag and the turn: none changes in a phase.
  pending_.emplace_back([&robot, from, m = std::move(m)](ReportSink& s) mutable {
    s.send(robot, from, std::move(m));
  });
}

void RobotChannel::awaitWorld() {
  if (buffering()) {
    stepper_.awaitTurn(index_);
  }
}

void RobotChannel::taskStateChanged(const core::AgentId& agent, const core::Task& task,
                                    core::TaskState from, core::TaskState to, core::Turn now) {
  // The holder is read now: the robot's model may change again before the phase ends.
  std::string by = sink_.holderOf(agent, task, to);
  if (!buffering()) {
    sink_.taskState(agent, task, from, to, now, by);
    return;
  }
  pending_.emplace_back([agent, task, from, to, now, by = std::move(by)](ReportSink& s) {
    s.taskState(agent, task, from, to, now, by);
  });
}

std::size_t RobotChannel::pending() const {
  return pending_.size();
}

void RobotChannel::replay() {
  for (auto& p : pending_) {
    p(sink_);
  }
  pending_.clear();
}

// --- RobotStepper -------------------------------------------------------------------------

thread_local RobotStepper::Slot* RobotStepper::t_slot = nullptr;

RobotStepper::RobotStepper(int threads) : threads_(threads) {
  assert(threads >= 1);
  slots_.resize(static_cast<std::size_t>(threads_));
  for (int t = 1; t < threads_; ++t) {
    workers_.emplace_back([this, t](const std::stop_token& stop) { workerLoop(stop, t); });
  }
}

RobotStepper::~RobotStepper() {
  for (auto& w : workers_) {
    w.request_stop();
  }
  {
    const std::lock_guard lock(mutex_);
    start_.notify_all();
  }
  workers_.clear();  // joins
}

RobotChannel& RobotStepper::join(ReportSink& sink) {
  channels_.push_back(std::make_unique<RobotChannel>(sink, *this, channels_.size()));
  return *channels_.back();
}

void RobotStepper::run(const std::function<void(std::size_t)>& work, bool parallel) {
  const std::size_t n = channels_.size();
  if (threads_ == 1 || !parallel || n < 2) {
    const double c0 = profiling_ ? threadCpuSeconds() : 0.0;
    const auto w0 = profiling_ ? Clock::now() : Clock::time_point{};
    for (std::size_t i = 0; i < n; ++i) {
      work(i);
    }
    if (profiling_) {
      const double c = threadCpuSeconds() - c0;
      slots_[0].busy_cpu += c;
      totals_.critical_cpu_s += c;
      totals_.phase_wall_s += seconds(Clock::now() - w0);
      ++totals_.phases;
    }
    return;
  }
  const auto began = profiling_ ? Clock::now() : Clock::time_point{};
  {
    const std::lock_guard lock(mutex_);
    work_ = &work;
    count_ = n;
    prefix_.store(0, std::memory_order_relaxed);
    done_.assign(n, 0);
    parallel_ = true;
    busy_ = static_cast<int>(workers_.size());
    ++generation_;
  }
  start_.notify_all();
  this->work(0);
  {
    std::unique_lock lock(mutex_);
    end_.wait(lock, [&] { return busy_ == 0; });
    parallel_ = false;
    work_ = nullptr;
  }
  if (!profiling_) {
    for (auto& c : channels_) {
      c->replay();
    }
    return;
  }
  double critical = 0.0;
  auto ended = began;
  for (std::size_t t = 0; t < slots_.size(); ++t) {
    Slot& s = slots_[t];
    critical = std::max(critical, s.phase_cpu);
    s.busy_cpu += s.phase_cpu;
    ended = std::max(ended, s.ended);
    if (t > 0) {
      totals_.start_latency_s += seconds(s.began - began);
    }
  }
  totals_.critical_cpu_s += critical;
  totals_.phase_wall_s += seconds(ended - began);
  ++totals_.phases;
  const double r0 = threadCpuSeconds();
  for (auto& c : channels_) {
    totals_.reports += c->pending();
    c->replay();
  }
  totals_.replay_cpu_s += threadCpuSeconds() - r0;
}

ThreadTimes RobotStepper::times() const {
  ThreadTimes t = totals_;
  for (const Slot& s : slots_) {
    t.busy_cpu_s.push_back(s.busy_cpu);
    t.awaits += s.awaits;
    t.waits += s.waits;
    t.wait_s += s.wait_s;
  }
  return t;
}

void RobotStepper::workerLoop(const std::stop_token& stop, int thread) {
  std::uint64_t seen = 0;
  while (true) {
    {
      std::unique_lock lock(mutex_);
      start_.wait(lock, [&] { return stop.stop_requested() || generation_ != seen; });
      if (stop.stop_requested()) {
        return;
      }
      seen = generation_;
    }
    work(thread);
    {
      const std::lock_guard lock(mutex_);
      --busy_;
    }
    end_.notify_one();
  }
}

void RobotStepper::work(int thread) {
  // Robot i always on thread i mod threads: its state stays in that core's cache and its
  // allocations in that thread's malloc arena. Each thread takes its robots in increasing
  // order, so the lowest unfinished robot is always running and never waits (awaitTurn).
  const auto& work = *work_;
  const auto step = static_cast<std::size_t>(threads_);
  Slot* slot = profiling_ ? &slots_[static_cast<std::size_t>(thread)] : nullptr;
  t_slot = slot;
  double c0 = 0.0;
  if (slot != nullptr) {
    slot->began = Clock::now();
    c0 = threadCpuSeconds();
  }
  for (auto i = static_cast<std::size_t>(thread); i < count_; i += step) {
    work(i);
    finished(i);
  }
  if (slot != nullptr) {
    slot->phase_cpu = threadCpuSeconds() - c0;
    slot->ended = Clock::now();
  }
  t_slot = nullptr;
}

void RobotStepper::finished(std::size_t index) {
  bool wake = false;
  {
    const std::lock_guard lock(mutex_);
    done_[index] = 1;
    std::size_t p = prefix_.load(std::memory_order_relaxed);
    if (p != index) {
      return;  // an earlier robot is still running; it advances the prefix past this one
    }
    while (p < count_ && done_[p] != 0) {
      ++p;
    }
    prefix_.store(p, std::memory_order_release);
    wake = waiting_ > 0;
  }
  if (wake) {
    turn_.notify_all();
  }
}

void RobotStepper::awaitTurn(std::size_t index) const {
  Slot* slot = t_slot;
  if (slot != nullptr) {
    ++slot->awaits;
  }
  if (prefix_.load(std::memory_order_acquire) >= index) {
    return;
  }
  const auto w0 = slot != nullptr ? Clock::now() : Clock::time_point{};
  {
    std::unique_lock lock(mutex_);
    ++waiting_;
    turn_.wait(lock, [&] { return prefix_.load(std::memory_order_relaxed) >= index; });
    --waiting_;
  }
  if (slot != nullptr) {
    ++slot->waits;
    slot->wait_s += seconds(Clock::now() - w0);
  }
}

}  // namespace collbing::app::detail
