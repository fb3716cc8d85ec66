// One run of an application (the scenario's; default: object construction): the Box2D world,
// the robots (each with its capabilities, plans and allocator), the run's allocation method, the
// radio, the failure schedule, the application's oracle and the trace. The turn order is written
// once, in Simulation::step().
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "collbing/app/scenario.h"
#include "collbing/core/types.h"
#include "collbing/physics/world.h"

namespace collbing::app {

/// A robot failing at `turn`, and recovering at `recover` if given.
struct FailureSpec {
  std::string robot;
  core::Turn turn = 0;
  std::optional<core::Turn> recover;
};

/// Parses "NAME@TURN" or "NAME@TURN-RECOVERTURN". nullopt with `error` set when malformed.
std::optional<FailureSpec> parseFailure(std::string_view text, std::string* error);

/// The turn limit of the default scenario (7 blocks, 20 x 20 m, 4 constructors).
inline constexpr core::Turn kBaseMaxTurns = 20000;

/// The default turn limit of a scenario: its application's (apps/src/application.h). The
/// construction application's: kBaseMaxTurns x (blocks / 7) x (sqrt(arena area) / 20 m)
/// x (4 / constructors), rounded up to a whole thousand and never below kBaseMaxTurns.
/// Constructors are the agents with ACProd or BProd. The default scenario gets 20000.
core::Turn defaultMaxTurns(const Scenario& scenario);

/// The default no-progress window: max(3000, the plans' give-up time + 1000) turns, so that a
/// plan that stalls can give up and its task be auctioned again before the run is judged.
core::Turn defaultStallTurns();

struct RunOptions {
  std::optional<std::uint64_t> seed;  ///< Default: the environment's seed.
  std::optional<double> loss;         ///< Default: the agents file's radio loss.
  std::optional<double> range;        ///< Default: the agents file's radio range (0: unlimited).
  std::vector<FailureSpec> failures;
  /// Turn limit. Default: defaultMaxTurns(scenario).
  std::optional<core::Turn> max_turns;
  /// End the run when nothing progressed for this many turns (0: never). Default:
  /// defaultStallTurns(). What counts as progress: apps/src/run_limits.h.
  std::optional<core::Turn> stall_turns;
  std::string trace_path;  ///< JSON lines; empty: not written (still hashed).
  std::string log_dir;     ///< Per-agent allocator logs; empty: no logs.
  /// The allocation method: a name of AllocatorRegistry::builtin() (collbing/app/allocators.h);
  /// empty: the registry's first entry (RunSummary::allocator names the one used).
  std::string allocator;
  /// Measure where the wall time of each turn goes (RunSummary::time_*). Costs two clock reads
  /// per phase per turn.
  bool profile = false;
  /// Threads the robots' decide and act phases run on (apps/src/robot_stepper.h); the results
  /// are the same for every count. 1: the caller's thread only. Ignored (1) by an allocator
  /// whose members share state (central).
  int threads = 1;
  /// Turns between two "poses" records of the trace (docs/trace.md).
  core::Turn pose_period = 5;
  /// Sees every trace line as it is recorded (e.g. `collbing run --serve`); only reads it.
  std::function<void(std::string_view)> trace_listener;
};

/// Wall seconds spent in each phase of Simulation::step(), when RunOptions::profile is set.
struct PhaseTimes {
  double failures = 0.0;
  double radio = 0.0;    ///< Delivering last turn's messages (loss draws, range checks).
  double decide = 0.0;   ///< Sensing the location, the allocators and organization replicas.
  double act = 0.0;      ///< Plans, with the sensing they do (sonar, blob finder, status).
  double physics = 0.0;  ///< World::step (Box2D).
  double record = 0.0;   ///< Oracle, overlaps, trace, frame hook.
};

/// How the robots' decide and act phases used their threads (RunOptions::threads), when
/// RunOptions::profile is set. CPU times are per thread (CLOCK_THREAD_CPUTIME_ID): time another
/// process had the core is left out, so they are close to a quiet machine's wall times.
struct ThreadTimes {
  int phases = 0;  ///< Decide and act phases stepped (on one thread or several).
  /// Per thread: CPU seconds running robots, waits in awaitWorld left out.
  std::vector<double> busy_cpu_s;
  /// Sum over phases of the busiest thread's CPU seconds: the phases' length on a quiet machine
  /// with a core per thread, leaving out waits and hand-overs.
  double critical_cpu_s = 0.0;
  /// Sum over phases of the wall seconds from the phase's start to its last thread's end.
  double phase_wall_s = 0.0;
  /// Sum over phases and workers of the wall seconds from the phase's start until the worker ran.
  double start_latency_s = 0.0;
  /// The caller's CPU seconds waiting for the workers at the end of each phase (spinning).
  double end_wait_cpu_s = 0.0;
  /// Replaying the buffered reports after each phase (on the caller), CPU seconds.
  double replay_cpu_s = 0.0;
  std::uint64_t awaits = 0;        ///< awaitWorld calls while a phase ran on several threads.
  std::uint64_t waits = 0;         ///< ... of which waited for an earlier robot.
  double wait_s = 0.0;             ///< Wall seconds spent in those waits.
  double wait_cpu_s = 0.0;         ///< CPU seconds spent in them (spinning), not in busy_cpu_s.
  double caller_wait_cpu_s = 0.0;  ///< ... of which on the caller's thread.
  std::uint64_t reports = 0;       ///< Reports buffered and replayed.
};

struct RunSummary {
  bool completed = false;
  core::Turn turns = 0;
  double sim_seconds = 0.0;
  int tasks_achieved = 0;
  std::uint64_t messages_sent = 0;
  std::uint64_t messages_lost = 0;
  int robots_failed = 0;
  int overlaps = 0;       ///< Episodes of one task executed by two or more robots at once.
  int overlap_turns = 0;  ///< Robot-turns spent in such episodes beyond the first executor.
  /// Units of the mission's work done and in place at the end (the application's oracle:
  /// construction, blocks in the tower; foraging, items in a nest), of `items_total`, the
  /// world's objects. Results files written before these names call them blocks_placed and
  /// blocks_total (still read).
  int items_done = 0;
  int items_total = 0;
  double wall_seconds = 0.0;
  /// Metres travelled by all robots together.
  double distance_m = 0.0;
  std::string allocator;  ///< The allocator used (RunOptions::allocator, resolved)
  std::uint64_t seed = 0;
  std::uint64_t trace_hash = 0;
  std::uint64_t world_hash = 0;
  std::string reason;        ///< Why the run ended without completing.
  PhaseTimes phases;         ///< Filled when RunOptions::profile is set.
  ThreadTimes thread_times;  ///< Filled when RunOptions::profile is set.
};

/// What a frame needs to know about a robot (for renderers and tests).
struct RobotState {
  std::string name;
  std::string type;  ///< Its agent type's name.
  physics::RobotId id;
  bool failed = false;
  std::string task;   ///< Goal name of the executed task, or empty.
  std::string phase;  ///< The plan's phase label.
};

/// One message copy delivered (or lost) this turn.
struct DeliveryRecord {
  physics::RobotId from;
  physics::RobotId to;
  bool lost = false;
};

/// Lifetimes: the Scenario passed to the constructor must outlive the Simulation (it is held by
/// reference; RunOptions are copied). Inside, the team allocator outlives the robots, and each
/// robot outlives its allocator. Hooks are owned by the Simulation; whatever a hook captures must
/// outlive the Simulation or the hook's last call. A hook must not call step() or run().
class Simulation {
 public:
  /// REQUIRES: every failure names an agent of the scenario (check with findUnknownRobot).
  Simulation(const Scenario& scenario, const RunOptions& options);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// The name in `failures` that is not an agent of `scenario`, if any.
  static std::optional<std::string> findUnknownRobot(const Scenario& scenario,
                                                     const std::vector<FailureSpec>& failures);

  /// One turn, in this order:
  ///  1. failures and recoveries scheduled for this turn take effect;
  ///  2. the radio delivers the messages sent last turn (each copy may be lost);
  ///  3. the team's allocator acts for the team if it does (a team-wide planner assigns), then
  ///     every live robot, in id order, senses its location and its allocator decides with the
  ///     messages it heard (and updates its organization replica, if it keeps one);
  ///  4. every live robot acts: its plan ticks (commands motion, grabs, drops, raises goal
  ///     events, reports achievement);
  ///  5. the world steps (physics.steps_per_turn Box2D steps);
  ///  6. record: the application's oracle checks the mission, overlaps are counted, the turn
  ///     is traced.
  /// Pre-step hooks run before 1, post-step hooks after 6 (after the setAfterTurn hook).
  /// Returns false once the run is over (complete, impossible, or out of turns).
  bool step();
  /// Runs step() until the run is over and summarizes it.
  RunSummary run();

  bool finished() const;
  RunSummary summary() const;
  const physics::World& world() const;
  std::vector<RobotState> robots() const;
  /// This turn's message copies, delivered or lost; empty unless recordDeliveries(true) was
  /// called (the frames draw them; nothing else needs them, and at unlimited range they are
  /// robots x messages a turn).
  const std::vector<DeliveryRecord>& deliveries() const;
  void recordDeliveries(bool on);
  core::Turn turn() const;
  int tasksAchieved() const;
  /// RunSummary::items_done and items_total so far.
  int itemsDone() const;
  int itemsTotal() const;

  /// Called after every step(), e.g. to write frames. Must not change the simulation.
  void setAfterTurn(std::function<void(const Simulation&)> hook);

  /// An experiment's hook on the loop (as ARGoS's loop functions): observes the run and may
  /// perturb it through failRobot() and recoverRobot(). Hooks of one kind run in the order added.
  using Hook = std::function<void(Simulation&)>;
  /// Runs at the start of every step() that is not past the end, before the scheduled failures:
  /// a robot it fails is failed for the whole turn.
  void addPreStep(Hook hook);
  /// Runs at the end of every step(), after the record phase (the turn's outcome is known).
  void addPostStep(Hook hook);
  /// Fails the named robot now, as a scheduled failure would (its plan halts, its allocator
  /// is told, the trace records it). False when it is already failed or no robot has the name.
  /// The run's check for an impossible mission knows only scheduled recoveries: a hook that
  /// fails every robot able to do some task ends the run unless it recovers one first.
  bool failRobot(const std::string& name);
  /// Recovers the named robot now. False when it is not failed or no robot has the name.
  bool recoverRobot(const std::string& name);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace collbing::app
