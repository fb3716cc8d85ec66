// The protocol checker: property-based tests (RapidCheck) of 2 to 12 DEMiR-CF instances on an
// in-memory bus, without physics. RapidCheck generates the team (capabilities, positions), the
// tasks (arrival turn, place, required capabilities, agents that find them unachievable), the
// failures and recoveries, and the fate of every message copy (delivered after 1 to 4 turns,
// or lost) until the generated fates run out; from then on every copy arrives after one turn.
//
// The disturbances end at the calm turn: the later of the turn the fates ran out and the last
// task arrival, failure or recovery. Properties (docs/demircf.md, "The protocol checker"):
//   P1  every task that a living agent knows and a living capable agent may do is achieved
//       by calm + 150 + 60 x tasks turns;
//   P2  from calm + kSettle turns on, no task is executed by two living agents in one turn;
//   P3  every turn, no living agent holds a task as OthersInexec(E) when E is dead or has not
//       held the task (Awarded or SelfInexec) for more than commsTimeout + 1 turns;
//   P4  once the achievable tasks are achieved and achievedTaskCycle + 5 more turns have
//       passed, every living agent's model shows every achieved task as Achieved, every living
//       agent as alive and every dead one as Failed.
// A failing case shrinks (fewer agents, tasks, failures and lost or delayed copies) and its
// message schedule (every lost or delayed copy) is printed.
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "collbing/core/demircf.h"
#include "test_support.h"

using namespace collbing::core;
using namespace collbing::core::testing;

namespace {

/// P2's settle window after the calm turn: an auction that was open at calm time closes
/// (bidTimeout + confirmTimeout), a claim made before calm ends (commsTimeout), and the two
/// executors of one task hear each other (execMsgCycle + the longest delay, 4).
const Turn kSettle = TimingConfig{}.bid_timeout + TimingConfig{}.confirm_timeout +
                     TimingConfig{}.comms_timeout + TimingConfig{}.exec_msg_cycle + 4;

struct AgentSpec {
  bool a = true, b = false;  ///< capabilities "A" and "B"
  int x = 0, y = 0;
};

struct TaskSpec {
  int arrival = 0;
  int x = 0, y = 0;
  bool needs_b = false;     ///< requires "A" always, "B" too when set
  int introducer = 0;       ///< index of the agent that finds it (modulo living agents)
  std::vector<int> refuse;  ///< agents (modulo team size) that find it unachievable
};

struct FailureSpec {
  int agent = 0;
  int at = 1;
  int recover_after = 0;  ///< 0: never recovers
};

/// 0: delivered next turn; 1..3: that many turns later; 4: lost.
using Fate = int;

struct Scenario {
  std::vector<AgentSpec> agents;
  std::vector<TaskSpec> tasks;
  std::vector<FailureSpec> failures;
  std::vector<Fate> fates;
};

void showValue(const Scenario& s, std::ostream& os) {
  os << s.agents.size() << " agents:";
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    const auto& a = s.agents[i];
    os << " r" << i << (a.a ? "A" : "") << (a.b ? "B" : "") << "@(" << a.x << "," << a.y << ")";
  }
  os << "\n" << s.tasks.size() << " tasks:";
  for (std::size_t i = 0; i < s.tasks.size(); ++i) {
    const auto& t = s.tasks[i];
    os << " t" << i << "[" << (t.needs_b ? "AB" : "A") << " @(" << t.x << "," << t.y << ") turn "
       << t.arrival << " by r" << t.introducer << " refused by {";
    for (int r : t.refuse) {
      os << " r" << r;
    }
    os << " }]";
  }
  os << "\nfailures:";
  for (const auto& f : s.failures) {
    os << " r" << f.agent << "@" << f.at;
    if (f.recover_after > 0) {
      os << "-" << f.at + f.recover_after;
    }
  }
  os << "\n"
     << s.fates.size() << " message fates (" << std::count(s.fates.begin(), s.fates.end(), 4)
     << " lost), not 0 at {";
  for (std::size_t i = 0; i < s.fates.size(); ++i) {
    if (s.fates[i] != 0) {
      os << "{" << i << "," << s.fates[i] << "},";
    }
  }
  os << "}\n";
}

rc::Gen<Scenario> genScenario() {
  using namespace rc;
  return gen::mapcat(gen::inRange(2, 13), [](int n) {
    auto agent = gen::build<AgentSpec>(
        gen::set(&AgentSpec::a, gen::weightedElement<bool>({{4, true}, {1, false}})),
        gen::set(&AgentSpec::b, gen::arbitrary<bool>()),
        gen::set(&AgentSpec::x, gen::inRange(0, 21)), gen::set(&AgentSpec::y, gen::inRange(0, 21)));
    auto task = gen::build<TaskSpec>(
        gen::set(&TaskSpec::arrival, gen::inRange(0, 120)),
        gen::set(&TaskSpec::x, gen::inRange(0, 21)), gen::set(&TaskSpec::y, gen::inRange(0, 21)),
        gen::set(&TaskSpec::needs_b, gen::weightedElement<bool>({{3, false}, {1, true}})),
        gen::set(&TaskSpec::introducer, gen::inRange(0, n)),
        gen::set(&TaskSpec::refuse,
                 gen::resize(2, gen::container<std::vector<int>>(gen::inRange(0, n)))));
    auto failure =
        gen::build<FailureSpec>(gen::set(&FailureSpec::agent, gen::inRange(0, n)),
                                gen::set(&FailureSpec::at, gen::inRange(1, 150)),
                                gen::set(&FailureSpec::recover_after, gen::inRange(0, 80)));
    // Loss 0 to 0.9: each fate is "lost" with that probability, else a delay of 1 to 4 turns.
    auto fates = gen::mapcat(gen::inRange(0, 10), [](int tenths) {
      const int lost = tenths;
      const int kept = 10 - tenths;
      return gen::resize(3000, gen::container<std::vector<Fate>>(gen::weightedElement<Fate>(
                                   {{static_cast<std::size_t>(kept) * 6, 0},
                                    {static_cast<std::size_t>(kept), 1},
                                    {static_cast<std::size_t>(kept), 2},
                                    {static_cast<std::size_t>(kept), 3},
                                    {static_cast<std::size_t>(lost) * 9 + 1, 4}})));
    });
    return gen::build<Scenario>(
        gen::set(&Scenario::agents,
                 gen::container<std::vector<AgentSpec>>(static_cast<std::size_t>(n), agent)),
        gen::set(&Scenario::tasks,
                 gen::resize(12, gen::nonEmpty(gen::container<std::vector<TaskSpec>>(task)))),
        gen::set(&Scenario::failures,
                 gen::resize(4, gen::container<std::vector<FailureSpec>>(failure))),
        gen::set(&Scenario::fates, fates));
  });
}

/// A robot without physics: it "travels" to a task at 1 m per turn, then achieves it, unless
/// it is one of the task's refusers, which report it unachievable one turn after starting.
struct Robot : Agent, MessageOutput {
  int index = 0;
  AgentId id;
  Vec2 at;
  const ManualClock* clock = nullptr;
  std::vector<Message>* outbox = nullptr;
  std::unique_ptr<DEMiRCF> framework;
  const std::map<std::string, std::set<int>>* refusers = nullptr;
  std::optional<Task> doing;
  Turn done_at = 0;
  bool refuse = false;
  bool failed = false;
  std::map<std::string, int>* completions = nullptr;

  void broadcast(Message m) override { outbox->push_back(std::move(m)); }
  static Vec2 place(const Task& t) {
    return Vec2{std::atof(t.params.at("x").c_str()), std::atof(t.params.at("y").c_str())};
  }
  void changeTask(const Task& t) override {
    doing = t;
    refuse = refusers->at(t.id.value).count(index) != 0;
    done_at =
        clock->now() + (refuse ? 1 : static_cast<Turn>(std::ceil(distance(at, place(t)))) + 1);
    framework->taskReadyForExec(t.id);
  }
  void cancelTaskExecution(const Task& t) override {
    if (doing && doing->id == t.id) {
      doing.reset();
    }
  }
  Turn estimateAchievementTime(const Task& t) override {
    return doing && doing->id == t.id ? done_at : clock->now() + 100;
  }
  void act() {
    if (failed || !doing || clock->now() < done_at) {
      return;
    }
    const TaskId tid = doing->id;
    if (refuse) {
      doing.reset();
      framework->taskUnachievable(tid);
      return;
    }
    at = place(*doing);
    doing.reset();
    ++(*completions)[tid.value];
    framework->taskAchieved(tid);
  }
};

/// Records, for P3, the last turn each agent held each task (Awarded or SelfInexec), also
/// within a turn: a commitment can begin and end between two end-of-turn samples.
struct HeldLog : Observer {
  std::size_t agent = 0;
  std::map<std::pair<std::size_t, std::string>, Turn>* last_held = nullptr;
  static bool held(TaskState s) { return s == TaskState::kAwarded || s == TaskState::kSelfInexec; }
  void taskStateChanged(const AgentId&, const Task& task, TaskState from, TaskState to,
                        Turn now) override {
    if (held(from) || held(to)) {
      (*last_held)[{agent, task.id.value}] = now;
    }
  }
};

struct InFlight {
  Turn due;
  std::size_t receiver;
  Message message;
};

class Harness {
 public:
  explicit Harness(const Scenario& s) : s_(s) {
    for (std::size_t i = 0; i < s.agents.size(); ++i) {
      auto r = std::make_unique<Robot>();
      r->index = static_cast<int>(i);
      r->id = AgentId{"r" + std::to_string(i)};
      r->at = Vec2{double(s.agents[i].x), double(s.agents[i].y)};
      r->clock = &clock_;
      r->outbox = &outbox_;
      r->refusers = &refusers_;
      r->completions = &completions_;
      CapabilitySet c;
      if (s.agents[i].a) {
        c.insert(makeCapability("A"));
      }
      if (s.agents[i].b) {
        c.insert(makeCapability("B"));
      }
      caps_.push_back(c);
      held_logs_.push_back(std::make_unique<HeldLog>());
      held_logs_.back()->agent = i;
      held_logs_.back()->last_held = &last_held_;
      r->framework = std::make_unique<DEMiRCF>(
          r->id, c, TimingConfig{},
          DEMiRCF::Dependencies{*r, *r, clock_, cost_, held_logs_.back().get()});
      robots_.push_back(std::move(r));
    }
    for (std::size_t k = 0; k < s.tasks.size(); ++k) {
      const TaskSpec& spec = s.tasks[k];
      Task t = makeTask("t" + std::to_string(k), spec.x, spec.y,
                        spec.needs_b ? std::initializer_list<const char*>{"A", "B"}
                                     : std::initializer_list<const char*>{"A"});
      tasks_.push_back(t);
      auto& refuse = refusers_[t.id.value];
      for (int r : spec.refuse) {
        refuse.insert(r % static_cast<int>(s.agents.size()));
      }
      calm_ = std::max<Turn>(calm_, spec.arrival);
    }
    for (const auto& f : s.failures) {
      calm_ = std::max<Turn>(calm_, f.at + f.recover_after);
    }
  }

  /// Runs the scenario, checking P1-P4; returns the first violation, or "".
  std::string run() {
    const Turn limit_slack = 150 + 60 * static_cast<Turn>(tasks_.size());
    std::optional<Turn> all_done;
    for (;;) {
      step();
      if (!violation_.empty()) {
        return violation_;
      }
      const Turn calm = calmTurn();
      if (clock_.t >= calm && allDueAchieved()) {
        if (!all_done) {
          all_done = clock_.t;
        }
        if (clock_.t >= *all_done + TimingConfig{}.achieved_task_cycle + 5) {
          return checkConverged();
        }
      } else {
        all_done.reset();
      }
      if (clock_.t > calm + limit_slack) {
        std::ostringstream os;
        os << "P1: at turn " << clock_.t << " (calm " << calm << ") not achieved:";
        for (const auto& t : tasks_) {
          if (due(t) && !completions_.count(t.id.value)) {
            os << " " << t.id.value;
          }
        }
        os << "\n" << describeModels();
        return os.str();
      }
    }
  }

  /// Every lost or delayed copy, in order (the message schedule of a failing case).
  const std::vector<std::string>& schedule() const { return schedule_; }

 private:
  Turn calmTurn() const { return std::max(calm_, fates_out_.value_or(clock_.t + 1)); }

  bool alive(std::size_t i) const { return !robots_[i]->failed; }

  bool capable(std::size_t i, const Task& t) const {
    return caps_[i].containsAll(t.required) && refusers_.at(t.id.value).count(int(i)) == 0;
  }

  /// P1's premise: a living agent knows the task and a living agent may achieve it.
  bool due(const Task& t) const {
    bool known = false, doable = false;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      if (!alive(i)) {
        continue;
      }
      known = known || robots_[i]->framework->taskState(t.id).has_value();
      doable = doable || capable(i, t);
    }
    return known && doable;
  }

  bool allDueAchieved() const {
    return std::all_of(tasks_.begin(), tasks_.end(),
                       [&](const Task& t) { return !due(t) || completions_.count(t.id.value); });
  }

  Fate nextFate() {
    if (next_fate_ < s_.fates.size()) {
      return s_.fates[next_fate_++];
    }
    if (!fates_out_) {
      fates_out_ = clock_.t;
    }
    return 0;
  }

  void step() {
    ++clock_.t;
    const Turn now = clock_.t;
    // Disturbances of this turn.
    for (std::size_t k = 0; k < tasks_.size(); ++k) {
      if (s_.tasks[k].arrival == now - 1) {
        // The finder is the introducer, or the next living agent after it.
        const std::size_t n = robots_.size();
        for (std::size_t j = 0; j < n; ++j) {
          const std::size_t i = (std::size_t(s_.tasks[k].introducer) + j) % n;
          if (alive(i)) {
            robots_[i]->framework->newTask(tasks_[k]);
            break;
          }
        }
      }
    }
    for (const auto& f : s_.failures) {
      const std::size_t i = std::size_t(f.agent) % robots_.size();
      Robot& r = *robots_[i];
      if (f.at == now && !r.failed) {
        r.failed = true;
        r.framework->agentFailed();
        if (r.doing) {
          const TaskId tid = r.doing->id;
          r.doing.reset();
          r.framework->taskExecutionCanceled(tid);
        }
      } else if (f.recover_after > 0 && f.at + f.recover_after == now && r.failed) {
        r.failed = false;
        r.framework->agentRecovered();
      }
    }
    // Sense, deliver, decide, act.
    for (auto& r : robots_) {
      if (!r->failed) {
        r->framework->setLocation(r->at);
      }
    }
    std::vector<InFlight> due_now;
    for (auto it = in_flight_.begin(); it != in_flight_.end();) {
      if (it->due <= now) {
        due_now.push_back(std::move(*it));
        it = in_flight_.erase(it);
      } else {
        ++it;
      }
    }
    for (const auto& f : due_now) {
      if (alive(f.receiver)) {
        robots_[f.receiver]->framework->receive(f.message);
      }
    }
    for (auto& r : robots_) {
      if (!r->failed) {
        r->framework->tick();
      }
    }
    for (auto& r : robots_) {
      r->act();
    }
    // Radio: every copy of what was sent this turn gets its fate.
    std::vector<Message> sent;
    sent.swap(outbox_);
    for (const Message& m : sent) {
      for (std::size_t i = 0; i < robots_.size(); ++i) {
        if (robots_[i]->id == m.sender) {
          continue;
        }
        const Fate fate = nextFate();
        if (fate != 0) {
          std::ostringstream os;
          os << "turn " << now << ": " << nameOf(m.type) << " " << m.sender.value << "->r" << i
             << (m.task.id.empty() ? "" : " " + m.task.id.value)
             << (fate == 4 ? " lost" : " delayed " + std::to_string(fate + 1));
          schedule_.push_back(os.str());
        }
        if (fate != 4) {
          in_flight_.push_back({now + 1 + fate, i, m});
        }
      }
    }
    record();
    if (std::getenv("COLLBING_CHECK_TRACE") != nullptr) {
      std::fprintf(stderr, "turn %lld\n%s", static_cast<long long>(now), describeModels().c_str());
    }
    checkEveryTurn();
  }

  void record() {
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      if (!alive(i)) {
        continue;
      }
      for (const auto& t : tasks_) {
        const auto st = robots_[i]->framework->taskState(t.id);
        if (st == TaskState::kAwarded || st == TaskState::kSelfInexec) {
          last_held_[{i, t.id.value}] = clock_.t;
        }
      }
    }
  }

  void checkEveryTurn() {
    const Turn now = clock_.t;
    std::ostringstream os;
    // P2: one executor per task once settled.
    if (now >= calmTurn() + kSettle) {
      std::map<std::string, std::vector<std::size_t>> executing;
      for (std::size_t i = 0; i < robots_.size(); ++i) {
        if (alive(i) && robots_[i]->doing) {
          executing[robots_[i]->doing->id.value].push_back(i);
        }
      }
      for (const auto& [task, who] : executing) {
        if (who.size() > 1) {
          os << "P2: at turn " << now << " (calm " << calmTurn() << ") " << task
             << " is executed by";
          for (auto i : who) {
            os << " r" << i;
          }
          violation_ = os.str() + "\n" + describeModels();
          return;
        }
      }
    }
    // P3: no claim outlives its executor's commitment by more than commsTimeout + 1 turns.
    const Turn grace = TimingConfig{}.comms_timeout + 1;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      if (!alive(i)) {
        continue;
      }
      for (const auto& view : robots_[i]->framework->tasks()) {
        if (view.state != TaskState::kOthersInexec) {
          continue;
        }
        const std::size_t e = std::size_t(std::atoi(view.executor.value.c_str() + 1));
        auto held = last_held_.find({e, view.task.id.value});
        const Turn last = held == last_held_.end() ? -1000 : held->second;
        if (now - last > grace) {
          os << "P3: at turn " << now << " r" << i << " holds " << view.task.id.value
             << " as OthersInexec(" << view.executor.value << "), which "
             << (alive(e) ? "is alive" : "is dead") << " and last held it at turn " << last;
          violation_ = os.str() + "\n" + describeModels();
          return;
        }
      }
    }
  }

  std::string checkConverged() const {
    std::ostringstream os;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      if (!alive(i)) {
        continue;
      }
      const DEMiRCF& f = *robots_[i]->framework;
      for (const auto& t : tasks_) {
        if (completions_.count(t.id.value) && f.taskState(t.id) != TaskState::kAchieved) {
          os << "P4: at turn " << clock_.t << " r" << i << " does not know " << t.id.value
             << " is achieved\n";
        }
      }
      for (const auto& a : f.agents()) {
        const std::size_t j = std::size_t(std::atoi(a.id.value.c_str() + 1));
        if ((a.state == AgentState::kFailed) == alive(j)) {
          os << "P4: at turn " << clock_.t << " r" << i << " takes " << a.id.value << " as "
             << nameOf(a.state) << " but it is " << (alive(j) ? "alive" : "dead") << "\n";
        }
      }
    }
    const std::string out = os.str();
    return out.empty() ? out : out + describeModels();
  }

  std::string describeModels() const {
    std::ostringstream os;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      const DEMiRCF& f = *robots_[i]->framework;
      os << "  r" << i << " " << nameOf(f.selfState())
         << (robots_[i]->doing ? " doing " + robots_[i]->doing->id.value : "") << ":";
      for (const auto& v : f.tasks()) {
        os << " " << v.task.id.value << "=" << nameOf(v.state)
           << (v.executor.empty() ? "" : "(" + v.executor.value + ")");
      }
      os << "\n";
    }
    return os.str();
  }

  const Scenario& s_;
  ManualClock clock_;
  DistanceCost cost_;
  std::vector<std::unique_ptr<Robot>> robots_;
  std::vector<CapabilitySet> caps_;
  std::vector<Task> tasks_;
  std::map<std::string, std::set<int>> refusers_;
  std::map<std::string, int> completions_;
  std::vector<Message> outbox_;
  std::vector<InFlight> in_flight_;
  std::size_t next_fate_ = 0;
  std::optional<Turn> fates_out_;
  Turn calm_ = 0;
  std::map<std::pair<std::size_t, std::string>, Turn> last_held_;
  std::vector<std::unique_ptr<HeldLog>> held_logs_;
  std::vector<std::string> schedule_;
  std::string violation_;
};

/// Runs `s`; on a violation, logs it with the message schedule and fails the property.
void checkScenario(const Scenario& s) {
  if (std::getenv("COLLBING_CHECK_PRINT") != nullptr) {
    showValue(s, std::cerr);
  }
  Harness h(s);
  const std::string violation = h.run();
  if (!violation.empty()) {
    RC_LOG() << violation << "message schedule (" << h.schedule().size()
             << " copies lost or delayed):\n";
    for (const auto& line : h.schedule()) {
      RC_LOG() << "  " << line << "\n";
    }
  }
  RC_ASSERT(violation.empty());
}

}  // namespace

namespace rc {
template <>
struct Arbitrary<Scenario> {
  static Gen<Scenario> arbitrary() { return genScenario(); }
};
}  // namespace rc

TEST_CASE("teams of 2 to 12 agents keep the protocol properties under loss, delay and failure") {
  // 2000 cases from a fixed seed, so that ctest is repeatable; RC_PARAMS explores others
  // (e.g. RC_PARAMS="max_success=5000 seed=42" build/tests/core/core_protocol_check).
  // Debug (sanitizer) builds run 300, to keep CI's ASan+UBSan pass short.
#ifdef NDEBUG
  setenv("RC_PARAMS", "max_success=2000 seed=2", /*overwrite=*/0);
#else
  setenv("RC_PARAMS", "max_success=300 seed=2", /*overwrite=*/0);
#endif
  CHECK(
      rc::check("DEMiR-CF protocol properties P1-P4", [](const Scenario& s) { checkScenario(s); }));
}

namespace {
Scenario withFates(std::size_t count, std::initializer_list<std::pair<std::size_t, Fate>> set) {
  Scenario s;
  s.fates.assign(count, 0);
  for (const auto& [i, fate] : set) {
    s.fates[i] = fate;
  }
  return s;
}
}  // namespace

// Shrunk counterexamples the checker found, kept as plain regression tests.

TEST_CASE("an award won in another agent's auction closes this agent's own auction for the task") {
  // r0 recovers, auctions t0 itself, then a delayed award from r1 makes it the executor: the
  // open own auction kept t0 SelfInexec after r0 found it unachievable, and nobody did it.
  Scenario s = withFates(61, {{0, 2},
                              {6, 1},
                              {9, 3},
                              {13, 4},
                              {18, 1},
                              {20, 3},
                              {24, 2},
                              {26, 2},
                              {28, 2},
                              {29, 2},
                              {30, 3},
                              {34, 1},
                              {38, 3},
                              {44, 3},
                              {50, 1},
                              {58, 2},
                              {59, 3},
                              {60, 3}});
  s.agents = {{true, false, 0, 0}, {true, false, 0, 0}, {true, false, 0, 0}, {false, false, 0, 0}};
  s.tasks = {{3, 0, 0, false, 0, {0}}};
  s.failures = {{0, 3, 2}};
  Harness h(s);
  CHECK(h.run() == "");
}

TEST_CASE("a task whose only announcer failed is announced by an agent that heard of it") {
  // r0 announces t0 and fails; the copy to r2, the only other capable agent, is lost. r1
  // cannot do t0 but adopts it when r0's auction times out, and its announcement reaches r2.
  Scenario s = withFates(4, {{3, 4}});
  s.agents = {{true, false, 0, 0}, {false, false, 0, 0}, {true, false, 0, 0}};
  s.tasks = {{0, 0, 0, false, 0, {}}};
  s.failures = {{0, 2, 0}};
  Harness h(s);
  CHECK(h.run() == "");
}
