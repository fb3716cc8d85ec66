#include "robot_stepper.h"

#include <time.h>

#include <algorithm>
#include <cassert>
#include <optional>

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

void RobotChannel::reachesWithin(double reach) {
  stepper_.reachesWithin(reach);
}

void RobotChannel::awaitWorldNear(core::Vec2 at, double radius) {
  if (buffering()) {
    stepper_.awaitNear(index_, at, radius);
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

namespace {

/// A hint to the core that this thread spins.
inline void relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

// Pauses before a wait sleeps: about 20-60 microseconds, longer than most robots' wait for the
// robot before them and than the caller's replay between two phases, far shorter than a
// scheduler time slice.
constexpr int kSpins = 2000;

/// Returns once done(a) holds: spins, then sleeps on `a` (counted in `sleepers`, so that the
/// writer of `a` wakes it; see wake()). Returns whether it had to wait at all.
template <class Done>
bool awaitUntil(const std::atomic<std::uint32_t>& a, std::atomic<std::uint32_t>& sleepers,
                Done done) {
  if (done(a.load(std::memory_order_acquire))) {
    return false;
  }
  for (int k = 0; k < kSpins; ++k) {
    relax();
    if (done(a.load(std::memory_order_acquire))) {
      return true;
    }
  }
  // Registered before the value is read again: the writer stores, then reads `sleepers`; one of
  // the two sees the other (both sequentially consistent), so no wake-up is lost.
  sleepers.fetch_add(1, std::memory_order_seq_cst);
  while (true) {
    const std::uint32_t v = a.load(std::memory_order_seq_cst);
    if (done(v)) {
      break;
    }
    a.wait(v, std::memory_order_seq_cst);
  }
  sleepers.fetch_sub(1, std::memory_order_relaxed);
  return true;
}

/// After a write to `a`: wakes its sleepers, if any.
void wake(std::atomic<std::uint32_t>& a, const std::atomic<std::uint32_t>& sleepers) {
  if (sleepers.load(std::memory_order_seq_cst) != 0) {
    a.notify_all();
  }
}

}  // namespace

RobotStepper::RobotStepper(int threads)
    : threads_(threads),
      progress_(std::make_unique<Progress[]>(static_cast<std::size_t>(threads))) {
  assert(threads >= 1);
  slots_.resize(static_cast<std::size_t>(threads_));
  for (int t = 1; t < threads_; ++t) {
    workers_.emplace_back([this, t](const std::stop_token& stop) { workerLoop(stop, t); });
  }
}

RobotStepper::~RobotStepper() {
  stopping_.store(true, std::memory_order_seq_cst);
  generation_.fetch_add(1, std::memory_order_seq_cst);
  generation_.notify_all();
  workers_.clear();  // joins
}

RobotChannel& RobotStepper::join(ReportSink& sink) {
  channels_.push_back(std::make_unique<RobotChannel>(sink, *this, channels_.size()));
  return *channels_.back();
}

void RobotStepper::run(const std::function<void(std::size_t)>& work, bool parallel,
                       std::span<const core::Vec2> positions) {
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
  assert(positions.empty() || positions.size() == n);
  work_ = &work;
  count_ = static_cast<std::uint32_t>(n);
  positions_ = positions;
  for (int t = 0; t < threads_; ++t) {
    progress_[t].next.store(std::min(static_cast<std::uint32_t>(t), count_),
                            std::memory_order_relaxed);
  }
  parallel_ = true;
  busy_.store(static_cast<std::uint32_t>(workers_.size()), std::memory_order_relaxed);
  // Publishes all of the above to the workers (they load it with acquire or stronger).
  generation_.fetch_add(1, std::memory_order_seq_cst);
  wake(generation_, start_sleepers_);
  this->work(0);
  const double e0 = profiling_ ? threadCpuSeconds() : 0.0;
  awaitUntil(busy_, end_sleepers_, [](std::uint32_t b) { return b == 0; });
  if (profiling_) {
    totals_.end_wait_cpu_s += threadCpuSeconds() - e0;
  }
  parallel_ = false;
  work_ = nullptr;
  positions_ = {};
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
    t.wait_cpu_s += s.wait_cpu;
  }
  t.caller_wait_cpu_s = slots_[0].wait_cpu;
  return t;
}

void RobotStepper::workerLoop(const std::stop_token& stop, int thread) {
  std::uint32_t seen = 0;
  while (true) {
    awaitUntil(generation_, start_sleepers_, [&](std::uint32_t g) { return g != seen; });
    seen = generation_.load(std::memory_order_acquire);
    if (stop.stop_requested() || stopping_.load(std::memory_order_acquire)) {
      return;
    }
    work(thread);
    busy_.fetch_sub(1, std::memory_order_seq_cst);  // releases this thread's work to the caller
    wake(busy_, end_sleepers_);
  }
}

void RobotStepper::work(int thread) {
  // Robot i always on thread i mod threads: its state stays in that core's cache and its
  // allocations in that thread's malloc arena. Each thread takes its robots in increasing
  // order, so the lowest unfinished robot is always running and never waits (awaitTurn).
  const auto& work = *work_;
  const auto step = static_cast<std::uint32_t>(threads_);
  Progress& progress = progress_[thread];
  Slot* slot = profiling_ ? &slots_[static_cast<std::size_t>(thread)] : nullptr;
  t_slot = slot;
  double c0 = 0.0;
  const double wait_cpu0 = slot != nullptr ? slot->wait_cpu : 0.0;
  if (slot != nullptr) {
    slot->began = Clock::now();
    c0 = threadCpuSeconds();
  }
  for (auto i = static_cast<std::uint32_t>(thread); i < count_; i += step) {
    work(i);
    // Releases robot i's work (its world changes) to the robots that wait for it.
    progress.next.store(std::min(i + step, count_), std::memory_order_seq_cst);
    wake(progress.next, progress.sleepers);
  }
  if (slot != nullptr) {
    slot->phase_cpu = threadCpuSeconds() - c0 - (slot->wait_cpu - wait_cpu0);
    slot->ended = Clock::now();
  }
  t_slot = nullptr;
}

void RobotStepper::awaitTurn(std::size_t index) const {
  Slot* slot = t_slot;
  if (slot != nullptr) {
    ++slot->awaits;
  }
  // Every other thread's robots before `index` have finished once its next unfinished robot is
  // `index` or later; this thread's have (it takes its robots in increasing order).
  const auto own = static_cast<int>(index % static_cast<std::size_t>(threads_));
  const auto i = static_cast<std::uint32_t>(index);
  const auto w0 = slot != nullptr ? Clock::now() : Clock::time_point{};
  const double c0 = slot != nullptr ? threadCpuSeconds() : 0.0;
  bool waited = false;
  for (int t = 0; t < threads_; ++t) {
    if (t != own) {
      waited = awaitUntil(progress_[t].next, progress_[t].sleepers,
                          [i](std::uint32_t next) { return next >= i; }) ||
               waited;
    }
  }
  if (slot != nullptr && waited) {
    ++slot->waits;
    slot->wait_s += seconds(Clock::now() - w0);
    slot->wait_cpu += threadCpuSeconds() - c0;
  }
}

void RobotStepper::awaitNear(std::size_t index, core::Vec2 at, double radius) const {
  if (positions_.empty()) {
    awaitTurn(index);
    return;
  }
  Slot* slot = t_slot;
  if (slot != nullptr) {
    ++slot->awaits;
  }
  // A millimetre of slack: the bound is a triangle inequality over separately rounded
  // distances, so a robot exactly at its limits must not be skipped by one ulp.
  const double d = radius + reach_ + 1e-3;
  const double d2 = d * d;
  const auto near = [&](std::uint32_t i) {
    const double dx = positions_[i].x - at.x;
    const double dy = positions_[i].y - at.y;
    return dx * dx + dy * dy <= d2;
  };
  const auto step = static_cast<std::uint32_t>(threads_);
  const auto i = static_cast<std::uint32_t>(index);
  const std::uint32_t own = i % step;
  const auto w0 = slot != nullptr ? Clock::now() : Clock::time_point{};
  const double c0 = slot != nullptr ? threadCpuSeconds() : 0.0;
  bool waited = false;
  for (std::uint32_t t = 0; t < step; ++t) {
    if (t == own) {
      continue;
    }
    // Thread t's robots before its next unfinished one have finished. Of the others before
    // `index`, the highest near one is the one to wait for: when it has finished, so have all
    // of t's robots before it.
    const std::uint32_t next = progress_[t].next.load(std::memory_order_acquire);
    const std::uint32_t below = (i + step - t) % step;  // `index` - t's last robot before it
    if (next >= i || below > i || i - below < next) {
      continue;  // t has no unfinished robot before `index`
    }
    std::optional<std::uint32_t> last;
    for (std::uint32_t k = i - below;; k -= step) {
      if (near(k)) {
        last = k;
        break;
      }
      if (k < next + step) {
        break;  // t's robot before k has finished
      }
    }
    if (last) {
      waited = awaitUntil(progress_[t].next, progress_[t].sleepers,
                          [l = *last](std::uint32_t n) { return n > l; }) ||
               waited;
    }
  }
  if (slot != nullptr && waited) {
    ++slot->waits;
    slot->wait_s += seconds(Clock::now() - w0);
    slot->wait_cpu += threadCpuSeconds() - c0;
  }
}

}  // namespace collbing::app::detail
