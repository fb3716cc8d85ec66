// Scale benchmark of the full object construction mission (issues 8 and 18): the application on
// scaled scenarios (6, 60, 600 and 6000 robots) for a fixed number of turns, with the per-phase
// split of a turn, peak RSS, and the same bodies and motions stepped by a bare physics::World in
// the same process (the overhead ratio: total / physics-only).
//
//   mission_bench        the table and issue 18's targets: every size at 5 m range; 6 and 60
//                        robots unlimited, and 600 unlimited once within 130 CPU s. Each size runs
//                        in a child under a 4 GiB address-space limit (--mem-limit-gib), so a
//                        size that does not fit is reported with how far it got.
//   mission_bench --robots 60 --range 5 --json   one size and range, one JSON line
//   --threads N                  the robots' decide and act phases on N threads (same hashes)
//   --threads 1 --threads 2      compare thread counts in this process: each size and range
//                        (default 600 robots, 5 m) runs on every count in turn, --runs times
//                        (default 1); prints the times, the phases' critical path in thread CPU
//                        time, the estimated speed-up and whether the hashes match (exit 1 if
//                        not)
//   --schedule-tasks K --schedule-agents M   DEMiR-CF's DPTSS bounds (the agents file's
//                        <allocator name="demircf" scheduleTasks scheduleAgents>; 0: none)
//   --achieved-relay each|batched   the bucket brigade (the agents file's <timing
//                        achievedRelay>; each: the seed's, the default)
//
// Scaling (robots = 6s, s = 1, 10, 100, 1000): 2s searchers, 2s A/C and 2s B constructors; 7s
// blocks (3s A, 2s B, 2s C) placed uniformly in the search area; arena area 400s m^2 (the default's
// density). There is ONE building (7s cells) and one B and one C tower (2s cells each), as the
// mission needs, in a row along the north wall in the default's order and spacing; when that row
// is longer than the square arena's side the arena becomes a wider rectangle of the same area.
// 6 robots is the default scenario itself (configs/), unchanged.
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>

#include <csignal>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "child_process.h"
#include "collbing/app/construction/generator.h"
#include "collbing/app/scenario.h"
#include "collbing/app/simulation.h"
#include "collbing/capabilities/agents_config.h"
#include "collbing/physics/world.h"

namespace {

using collbing::app::Scenario;
using Clock = std::chrono::steady_clock;

struct Options {
  std::vector<int> robots;
  std::vector<double> ranges;
  int turns = 600;
  int runs = 0;  // 0: by size
  std::uint64_t seed = 1;
  bool json = false;
  bool stretch = false;
  std::string trace;  // the first run's trace file (JSON lines), with --json
  bool robots_given = false;
  double mem_limit_gib = 4.0;      // each child's address-space limit (0: none)
  int threads = 1;                 // RunOptions::threads: the robots' decide and act phases
  std::vector<int> thread_counts;  // every --threads given; two or more: compare them
  int schedule_tasks = 0;          // DEMiR-CF's scheduleTasks setting (0: the seed's schedule)
  int schedule_agents = 0;         // DEMiR-CF's scheduleAgents setting (0: the seed's schedule)
  std::string achieved_relay = "each";  // <timing achievedRelay>: each (the seed's) or batched
};

// Without a range bound every robot knows every other, and DPTSS's rough schedule costs
// (free tasks x idle agents) per selection: at 600 robots and 700 tasks a run of 100 turns
// takes minutes. The default table runs larger teams with the 5 m range only; --robots N
// --range 0 still runs them unlimited.
constexpr int kUnlimitedUpTo = 60;

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "mission_bench: %s\nusage: mission_bench [--robots N]... [--range M]... "
               "[--turns T] [--runs R] [--seed S] [--threads N]... [--mem-limit-gib G] "
               "[--schedule-tasks K] [--schedule-agents M] [--achieved-relay each|batched] "
               "[--json [--trace FILE]]\n",
               why);
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        usage(("missing value after " + a).c_str());
      }
      return argv[++i];
    };
    if (a == "--robots") {
      o.robots.push_back(std::stoi(value()));
    } else if (a == "--range") {
      o.ranges.push_back(std::stod(value()));
    } else if (a == "--turns") {
      o.turns = std::stoi(value());
    } else if (a == "--runs") {
      o.runs = std::stoi(value());
    } else if (a == "--seed") {
      o.seed = std::stoull(value());
    } else if (a == "--threads") {
      o.threads = std::stoi(value());
      if (o.threads < 1) {
        usage("--threads takes a count of at least 1");
      }
      o.thread_counts.push_back(o.threads);
    } else if (a == "--schedule-tasks" || a == "--schedule-agents") {
      const int v = std::stoi(value());
      if (v < 0 || v > 1000000) {
        usage((a + " takes a count in [0, 1000000]").c_str());
      }
      (a == "--schedule-tasks" ? o.schedule_tasks : o.schedule_agents) = v;
    } else if (a == "--achieved-relay") {
      o.achieved_relay = value();
      if (o.achieved_relay != "each" && o.achieved_relay != "batched") {
        usage("--achieved-relay takes each or batched");
      }
    } else if (a == "--json") {
      o.json = true;
    } else if (a == "--stretch") {
      o.stretch = true;  // kept for old command lines: 6000 robots are in the table now
    } else if (a == "--mem-limit-gib") {
      o.mem_limit_gib = std::stod(value());
    } else if (a == "--trace") {
      o.trace = value();
    } else {
      usage(("unknown option " + a).c_str());
    }
  }
  o.robots_given = !o.robots.empty();
  if (o.thread_counts.size() > 1) {
    if (o.robots.empty()) {
      o.robots = {600};
    }
    if (o.ranges.empty()) {
      o.ranges = {5.0};
    }
  }
  if (o.robots.empty()) {
    o.robots = {6, 60, 600, 6000};
  }
  if (o.ranges.empty()) {
    o.ranges = {0.0, 5.0};
  }
  for (int n : o.robots) {
    if (n < 6 || n % 6 != 0) {
      usage("--robots must be a multiple of 6");
    }
  }
  return o;
}

/// The scaled scenario: see the file comment. Sizes above 6 come from the shared generator
/// (collbing/app/construction/generator.h: row layout, robots in rows).
Scenario scaledScenario(int robots, std::uint64_t seed) {
  const auto load = collbing::app::loadScenario({}, seed);
  if (!load.scenario) {
    std::fprintf(stderr, "mission_bench: the default scenario does not load\n");
    std::exit(1);
  }
  Scenario sc = *load.scenario;
  if (robots == 6) {
    return sc;
  }
  collbing::app::GeneratorOptions g;
  g.robots = robots;
  g.seed = seed;
  auto generated = collbing::app::generateScenario(g);
  if (!generated.scenario) {
    std::fprintf(stderr, "mission_bench: %s\n", generated.error.c_str());
    std::exit(1);
  }
  sc.environment = std::move(generated.scenario->environment);
  sc.agents = std::move(generated.scenario->agents);
  return sc;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string hex(std::uint64_t h) {
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

int defaultRuns(int robots) {
  return robots <= 60 ? 5 : (robots <= 600 ? 3 : 1);
}

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// How far the first run got, for the report when memory runs out (written without allocating).
Clock::time_point g_started;
long g_turn = 0;

[[noreturn]] void outOfMemory() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const double s = std::chrono::duration<double>(Clock::now() - g_started).count();
  std::printf("{\"error\":\"out of memory\",\"turn\":%ld,\"after_s\":%.1f,\"peak_rss_mib\":%.0f}\n",
              g_turn, s, static_cast<double>(ru.ru_maxrss) / 1024.0);
  std::fflush(stdout);
  std::_Exit(3);
}

/// One size and range, in this process: `runs` fresh simulations, then the bare-World replay.
int runHere(const Options& o) {
  g_started = Clock::now();
  // stdout's buffer now, so that outOfMemory() can print without allocating.
  static char out_buffer[1 << 16];
  std::setvbuf(stdout, out_buffer, _IOFBF, sizeof out_buffer);
  std::set_new_handler(&outOfMemory);
  const int robots = o.robots.front();
  const double range = o.ranges.front();
  const int runs = o.runs > 0 ? o.runs : std::max(2, defaultRuns(robots));
  const auto t_setup = Clock::now();
  Scenario sc = scaledScenario(robots, o.seed);
  // The agents file's <allocator name="demircf" scheduleTasks=".." scheduleAgents=".."/>.
  if (o.schedule_tasks != 0 || o.schedule_agents != 0) {
    std::erase_if(sc.agents.allocators, [](const auto& a) { return a.name == "demircf"; });
    sc.agents.allocators.push_back({"demircf",
                                    {{"scheduleTasks", std::to_string(o.schedule_tasks)},
                                     {"scheduleAgents", std::to_string(o.schedule_agents)}},
                                    0});
  }
  if (o.achieved_relay == "batched") {
    sc.agents.timing.achieved_relay = collbing::core::AchievedRelay::kBatched;
  }
  const double scenario_s = std::chrono::duration<double>(Clock::now() - t_setup).count();

  collbing::app::RunOptions ro;
  ro.seed = o.seed;
  ro.range = range;
  ro.max_turns = o.turns;
  ro.profile = true;
  ro.threads = o.threads;

  std::vector<double> wall, startup, cpu;
  std::vector<collbing::app::PhaseTimes> phases;
  collbing::app::RunSummary first;
  bool same = true;
  // Commanded velocities per turn and robot, from the first run (for the bare replay).
  std::vector<collbing::physics::Vec2> commands;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = Clock::now();
    ro.trace_path = r == 0 ? o.trace : std::string();
    collbing::app::Simulation sim(sc, ro);
    const auto t1 = Clock::now();
    const double c1 = cpuSeconds();
    if (r == 0) {
      commands.reserve(static_cast<std::size_t>(o.turns) * robots);
      sim.setAfterTurn([&](const collbing::app::Simulation& s) {
        const auto& w = s.world();
        g_turn = static_cast<long>(w.turn());
        for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(robots); ++i) {
          commands.push_back(w.commandedVelocity(collbing::physics::RobotId{i}));
        }
      });
    }
    const collbing::app::RunSummary sum = sim.run();
    const auto t2 = Clock::now();
    cpu.push_back(cpuSeconds() - c1);
    startup.push_back(std::chrono::duration<double>(t1 - t0).count());
    wall.push_back(std::chrono::duration<double>(t2 - t1).count());
    phases.push_back(sum.phases);
    if (r == 0) {
      first = sum;
    } else if (sum.world_hash != first.world_hash || sum.trace_hash != first.trace_hash ||
               sum.turns != first.turns) {
      same = false;
    }
  }

  // Bare physics: the same environment and robots, the recorded commands, World::step timed.
  std::vector<double> bare;
  std::uint64_t bare_hash = 0;
  const int bare_runs = std::max(3, runs);
  const auto turns = static_cast<std::size_t>(first.turns);
  if (sc.agents.agents.size() != static_cast<std::size_t>(robots)) {
    std::fprintf(stderr, "mission_bench: the scenario has the wrong number of robots\n");
    return 1;
  }
  for (int r = 0; r < bare_runs; ++r) {
    collbing::physics::World w(sc.environment);
    for (const auto& a : sc.agents.agents) {
      w.addRobot(a.position, a.heading);
    }
    double t = 0.0;
    for (std::size_t k = 0; k < turns; ++k) {
      for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(robots); ++i) {
        w.commandVelocity(collbing::physics::RobotId{i}, commands[k * robots + i]);
      }
      const auto a = Clock::now();
      w.step();
      t += std::chrono::duration<double>(Clock::now() - a).count();
    }
    bare.push_back(t);
    bare_hash = w.stateHash();
  }

  const auto phase = [&](double collbing::app::PhaseTimes::*m) {
    std::vector<double> v;
    for (const auto& p : phases) {
      v.push_back(p.*m);
    }
    return median(v);
  };
  using P = collbing::app::PhaseTimes;
  const double wall_s = median(wall);
  const double sim_s = first.sim_seconds;
  const double bare_s = median(bare);
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  nlohmann::json j;
  j["robots"] = robots;
  j["blocks"] = sc.environment.blocks.size();
  j["arena_m"] = {sc.environment.arena_width, sc.environment.arena_height};
  j["range_m"] = range;
  j["turns"] = first.turns;
  j["runs"] = runs;
  j["seed"] = o.seed;
  j["threads"] = o.threads;
  j["schedule_tasks"] = o.schedule_tasks;
  j["schedule_agents"] = o.schedule_agents;
  j["achieved_relay"] = o.achieved_relay;
  j["wall_s"] = wall_s;
  j["wall_s_all"] = wall;
  // The process's CPU time over the run: on a loaded machine closer to a quiet machine's wall
  // time than the wall time is (it leaves out the time other processes had the core).
  j["cpu_s"] = median(cpu);
  j["real_time_factor_cpu"] = sim_s / median(cpu);
  j["us_per_robot_turn_cpu"] = 1e6 * median(cpu) / (static_cast<double>(first.turns) * robots);
  j["startup_s"] = median(startup);
  j["scenario_s"] = scenario_s;
  j["turns_per_s"] = static_cast<double>(first.turns) / wall_s;
  j["real_time_factor"] = sim_s / wall_s;
  j["us_per_robot_turn"] = 1e6 * wall_s / (static_cast<double>(first.turns) * robots);
  j["peak_rss_mib"] = static_cast<double>(ru.ru_maxrss) / 1024.0;
  j["phases_s"] = {{"failures", phase(&P::failures)}, {"radio", phase(&P::radio)},
                   {"decide", phase(&P::decide)},     {"act", phase(&P::act)},
                   {"physics", phase(&P::physics)},   {"record", phase(&P::record)}};
  {
    // How the decide and act phases used their threads (the first run): thread CPU times, so
    // ratios of them hold on a loaded machine.
    const collbing::app::ThreadTimes& t = first.thread_times;
    j["threads_s"] = {{"phases", t.phases},
                      {"busy_cpu", t.busy_cpu_s},
                      {"critical_cpu", t.critical_cpu_s},
                      {"phase_wall", t.phase_wall_s},
                      {"start_latency", t.start_latency_s},
                      {"replay_cpu", t.replay_cpu_s},
                      {"awaits", t.awaits},
                      {"waits", t.waits},
                      {"wait", t.wait_s},
                      {"wait_cpu", t.wait_cpu_s},
                      {"reports", t.reports}};
  }
  j["bare_physics_s"] = bare_s;
  j["overhead_ratio"] = wall_s / bare_s;
  j["messages_sent"] = first.messages_sent;
  j["tasks_achieved"] = first.tasks_achieved;
  j["items_done"] = first.items_done;
  j["world_hash"] = hex(first.world_hash);
  j["trace_hash"] = hex(first.trace_hash);
  j["bare_world_hash"] = hex(bare_hash);
  j["deterministic"] = same;
  std::cout << j.dump() << std::endl;
  return same ? 0 : 1;
}

std::string rangeText(double m);

/// --threads A --threads B ...: every size and range on every thread count, alternating, in
/// this process. The phases' figures are thread CPU times (RunOptions::profile, ThreadTimes),
/// which another process's load hardly changes: the estimate of a quiet machine's speed-up
/// replaces the decide and act phases' CPU time by their critical path (each phase as long as
/// its busiest thread), and leaves out waits and hand-overs (shown beside it).
int runThreadsCompare(const Options& o) {
  int status = 0;
  std::printf(
      "| robots | range m | threads | wall s | CPU s | decide+act wall s | busy CPU s (per thread) "
      "| "
      "critical CPU s | work vs first | waits / awaits | wait s (CPU s) | hand-over s | "
      "replay CPU s | "
      "est. speed-up | wall ratio | world hash | trace hash | same |\n"
      "|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---|---|\n");
  for (const double range : o.ranges) {
    for (const int robots : o.robots) {
      const Scenario sc = scaledScenario(robots, o.seed);
      const int runs = o.runs > 0 ? o.runs : 1;
      struct Measured {
        std::vector<double> wall, cpu, main_cpu;  // main_cpu: this thread's (the caller's)
        collbing::app::RunSummary sum;            // the last run's
      };
      std::vector<Measured> m(o.thread_counts.size());
      for (int r = 0; r < runs; ++r) {
        for (std::size_t k = 0; k < o.thread_counts.size(); ++k) {
          collbing::app::RunOptions ro;
          ro.seed = o.seed;
          ro.range = range;
          ro.max_turns = o.turns;
          ro.profile = true;
          ro.threads = o.thread_counts[k];
          std::fprintf(stderr, "running %d robots, range %s, %d threads...\n", robots,
                       range > 0 ? std::to_string(range).c_str() : "unlimited", ro.threads);
          collbing::app::Simulation sim(sc, ro);
          const double c0 = cpuSeconds();
          const double m0 = threadCpuSeconds();
          const auto t0 = Clock::now();
          m[k].sum = sim.run();
          m[k].wall.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
          m[k].cpu.push_back(cpuSeconds() - c0);
          m[k].main_cpu.push_back(threadCpuSeconds() - m0);
        }
      }
      const auto sumOf = [](const std::vector<double>& v) {
        double s = 0;
        for (double x : v) {
          s += x;
        }
        return s;
      };
      // Per run, from the last run of each count.
      const auto& base = m.front();
      const double base_cpu = median(base.main_cpu);
      const double base_busy = sumOf(base.sum.thread_times.busy_cpu_s);
      for (std::size_t k = 0; k < m.size(); ++k) {
        const auto& s = m[k].sum;
        const auto& t = s.thread_times;
        const double busy = sumOf(t.busy_cpu_s);
        const double cpu = median(m[k].cpu);
        // The run on a quiet machine: the caller's CPU time less its part of the phases (its
        // robots, its waits for earlier robots and for the workers), plus the phases' critical
        // path. Left out: the waits and hand-overs a quiet machine would still have.
        const double estimate = median(m[k].main_cpu) - t.busy_cpu_s[0] - t.caller_wait_cpu_s -
                                t.end_wait_cpu_s + t.critical_cpu_s;
        const bool same = s.world_hash == base.sum.world_hash &&
                          s.trace_hash == base.sum.trace_hash && s.turns == base.sum.turns;
        if (!same) {
          status = 1;
        }
        std::string per;
        for (double b : t.busy_cpu_s) {
          char buf[24];
          std::snprintf(buf, sizeof buf, "%s%.3f", per.empty() ? "" : " + ", b);
          per += buf;
        }
        std::printf(
            "| %d | %s | %d | %.3f | %.3f | %.3f | %s | %.3f | %.3f | %llu / %llu | %.3f (%.3f) | "
            "%.3f | "
            "%.3f | %.2fx | %.2fx | `%s` | `%s` | %s |\n",
            robots, rangeText(range).c_str(), o.thread_counts[k], median(m[k].wall), cpu,
            s.phases.decide + s.phases.act, per.c_str(), t.critical_cpu_s, busy / base_busy,
            static_cast<unsigned long long>(t.waits), static_cast<unsigned long long>(t.awaits),
            t.wait_s, t.wait_cpu_s, t.start_latency_s, t.replay_cpu_s, base_cpu / estimate,
            median(base.wall) / median(m[k].wall), hex(s.world_hash).c_str(),
            hex(s.trace_hash).c_str(), same ? "yes" : "**no**");
      }
    }
  }
  return status;
}

// ARGoS's foot-bot wander on one thread, real-time factor by team size (anchors.md section 6,
// docs/performance.md "Wander"): the reference the mission's targets are set against.
double argosWanderRtf(int robots);
std::string argosText(int robots) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", argosWanderRtf(robots));
  return argosWanderRtf(robots) > 0 ? std::string(buf) : std::string();
}

double argosWanderRtf(int robots) {
  switch (robots) {
    case 6:
      return 1034;
    case 60:
      return 113;
    case 600:
      return 8.8;
    case 6000:
      return 0.51;
    default:
      return 0;
  }
}

/// One row of the table: a size and range run in a child, within limits.
struct Row {
  int robots;
  double range;
  int runs;               // 0: by size
  int time_limit_s;       // 0: none
  nlohmann::json result;  // the child's JSON line; empty when it did not finish
  std::string failure;    // why there is no result
};

std::string rangeText(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", m);
  return m > 0 ? std::string(buf) : std::string("∞");
}

/// The default rows: every size at 5 m; unlimited range for 6 and 60 robots, and 600 robots for
/// one run within the target's 2 minutes (plus start-up). 6000 robots run once.
std::vector<Row> defaultRows(const Options& o) {
  std::vector<Row> rows;
  for (const double range : o.ranges) {
    for (const int n : o.robots) {
      Row r{n, range, o.runs, 0, {}, {}};
      if (range <= 0.0 && n > kUnlimitedUpTo) {
        if (n > 600 || o.robots_given) {
          if (!o.robots_given) {
            continue;
          }
        } else {
          r.runs = 1;
          r.time_limit_s = 130;
        }
      }
      if (n >= 6000 && o.runs <= 0) {
        r.runs = 1;
        r.time_limit_s = 1800;
      }
      rows.push_back(r);
    }
  }
  return rows;
}

void runRow(Row& row, const Options& o, const std::string& self) {
  std::string cmd;
  if (o.mem_limit_gib > 0) {
    cmd += "ulimit -v " + std::to_string(static_cast<long>(o.mem_limit_gib * 1024 * 1024)) + "; ";
  }
  if (row.time_limit_s > 0) {
    // CPU seconds, not wall seconds: the same limit on a loaded machine as on a quiet one.
    cmd += "ulimit -t " + std::to_string(row.time_limit_s) + "; ";
  }
  cmd += "exec ";
  cmd += "'" + self + "' --json --robots " + std::to_string(row.robots) + " --range " +
         std::to_string(row.range) + " --turns " + std::to_string(o.turns) + " --seed " +
         std::to_string(o.seed) + " --threads " + std::to_string(o.threads) + " --schedule-tasks " +
         std::to_string(o.schedule_tasks) + " --schedule-agents " +
         std::to_string(o.schedule_agents) + " --achieved-relay " + o.achieved_relay;
  if (row.runs > 0) {
    cmd += " --runs " + std::to_string(row.runs);
  }
  std::fprintf(stderr, "running %d robots, range %s...\n", row.robots,
               rangeText(row.range).c_str());
  const auto child = collbing::bench::runChild(cmd);
  if (!child) {
    row.failure = "could not start";
    return;
  }
  // The result is the last line that is a JSON object.
  std::string last;
  std::size_t from = 0;
  while (from < child->text.size()) {
    const std::size_t nl = child->text.find('\n', from);
    const std::string line =
        child->text.substr(from, nl == std::string::npos ? std::string::npos : nl - from);
    if (!line.empty() && line.front() == '{') {
      last = line;
    }
    from = nl == std::string::npos ? child->text.size() : nl + 1;
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(last);
  } catch (const nlohmann::json::exception&) {
  }
  char buf[200];
  if (j.is_object() && j.contains("error")) {
    std::snprintf(buf, sizeof buf,
                  "out of memory (%g GiB limit) in turn %ld after %.0f s, %.0f MiB",
                  o.mem_limit_gib, j["turn"].get<long>() + 1, j["after_s"].get<double>(),
                  j["peak_rss_mib"].get<double>());
    row.failure = buf;
  } else if (j.is_object() && j.contains("wall_s")) {
    row.result = j;
    std::cout << j.dump() << std::endl;
    if (!child->ok) {
      row.failure = "runs ended in different hashes";
    }
  } else if (row.time_limit_s > 0 &&
             ((WIFSIGNALED(child->status) &&
               (WTERMSIG(child->status) == SIGXCPU || WTERMSIG(child->status) == SIGKILL)) ||
              (WIFEXITED(child->status) && WEXITSTATUS(child->status) == 128 + SIGXCPU))) {
    std::snprintf(buf, sizeof buf, "not done within %d s of CPU time (stopped)", row.time_limit_s);
    row.failure = buf;
  } else {
    std::snprintf(buf, sizeof buf, "no result (exit status %d)", child->status);
    row.failure = buf;
  }
}

const Row* findRow(const std::vector<Row>& rows, int robots, double range) {
  for (const Row& r : rows) {
    if (r.robots == robots && (r.range > 0) == (range > 0) && (range <= 0 || r.range == range)) {
      return &r;
    }
  }
  return nullptr;
}

int runTable(const Options& o, const std::string& self) {
  std::vector<Row> rows = defaultRows(o);
  int status = 0;
  for (Row& r : rows) {
    runRow(r, o, self);
    if (r.result.is_null() || !r.failure.empty()) {
      status = r.result.is_null() && r.failure.rfind("out of memory", 0) != 0 &&
                       r.failure.rfind("not done", 0) != 0
                   ? 1
                   : status;
      if (r.failure == "runs ended in different hashes") {
        status = 1;
      }
    }
  }
  std::printf(
      "\n| robots | range m | arena m | turns/s | RTF | RTF by CPU time | ARGoS wander RTF | "
      "µs/robot/turn | peak RSS MiB | radio | decide | act | physics | record | bare Box2D s | "
      "total s | overhead | world hash |\n"
      "|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"
      "\n");
  for (const Row& row : rows) {
    if (row.result.is_null()) {
      std::printf("| %d | %s | | %s | | | %s | | | | | | | | | | | |\n", row.robots,
                  rangeText(row.range).c_str(), row.failure.c_str(), argosText(row.robots).c_str());
      continue;
    }
    const auto& r = row.result;
    const double wall = r["wall_s"].get<double>();
    const auto& p = r["phases_s"];
    const auto pct = [&](const char* k) { return 100.0 * p[k].get<double>() / wall; };
    std::printf(
        "| %d | %s | %.0f × %.0f | %.0f | %.4g | %.4g | %s | %.2f | %.0f | %.0f%% | %.0f%% | "
        "%.0f%% | "
        "%.0f%% | %.0f%% | %.3f | %.3f | %.2fx | `%s` |\n",
        r["robots"].get<int>(), rangeText(r["range_m"].get<double>()).c_str(),
        r["arena_m"][0].get<double>(), r["arena_m"][1].get<double>(),
        r["turns_per_s"].get<double>(), r["real_time_factor"].get<double>(),
        r["real_time_factor_cpu"].get<double>(), argosText(row.robots).c_str(),
        r["us_per_robot_turn"].get<double>(), r["peak_rss_mib"].get<double>(), pct("radio"),
        pct("decide"), pct("act"), pct("physics"), pct("record"), r["bare_physics_s"].get<double>(),
        wall, r["overhead_ratio"].get<double>(), r["world_hash"].get<std::string>().c_str());
    if (!r["deterministic"].get<bool>()) {
      std::printf("  (runs of %d robots ended in different hashes!)\n", r["robots"].get<int>());
    }
  }

  // The targets of issue 18, each from the rows above. Times are CPU times (this machine is
  // shared; a quiet one gives about the same as wall time), ratios to bare Box2D are wall/wall
  // in the same process.
  std::printf("\n| target (issue 18) | measured | met |\n|---|---|---|\n");
  const auto line = [](const char* target, const std::string& measured, bool met) {
    std::printf("| %s | %s | %s |\n", target, measured.c_str(), met ? "yes" : "**no**");
  };
  const auto fmt = [](const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return std::string(buf);
  };
  const auto check = [&](const char* target, int robots, double range, const char* key,
                         const char* f, auto ok) {
    const Row* r = findRow(rows, robots, range);
    if (r == nullptr) {
      return;
    }
    if (r->result.is_null()) {
      line(target, r->failure, false);
      return;
    }
    const double v = r->result[key].get<double>();
    line(target, fmt(f, v), ok(v, r->result));
  };
  check("6 robots (the default scenario), first 600 turns, ≥ 2000x real time", 6, 0.0,
        "real_time_factor_cpu", "%.0fx", [](double v, const nlohmann::json&) { return v >= 2000; });
  check("60 robots, 5 m, within 3x of bare Box2D", 60, 5.0, "overhead_ratio", "%.1fx",
        [](double v, const nlohmann::json&) { return v <= 3; });
  check("60 robots, unlimited range, within 6x of bare Box2D", 60, 0.0, "overhead_ratio", "%.1fx",
        [](double v, const nlohmann::json&) { return v <= 6; });
  check("600 robots, 5 m, ≥ 20x real time", 600, 5.0, "real_time_factor_cpu", "%.1fx",
        [](double v, const nlohmann::json&) { return v >= 20; });
  check("600 robots, unlimited range, 600 turns in < 2 min", 600, 0.0, "cpu_s", "%.0f s",
        [](double v, const nlohmann::json&) { return v < 120; });
  check("6000 robots, 5 m, ≥ 1x real time in < 4 GiB", 6000, 5.0, "real_time_factor_cpu", "%.2fx",
        [](double v, const nlohmann::json& j) {
          return v >= 1 && j["peak_rss_mib"].get<double>() < 4096;
        });
  double lo = 0, hi = 0;
  int sizes = 0;
  std::string missing;
  for (const int n : {60, 600, 6000}) {
    const Row* r = findRow(rows, n, 5.0);
    if (r == nullptr) {
      continue;
    }
    if (r->result.is_null()) {
      missing += (missing.empty() ? "" : ", ") + std::to_string(n);
      continue;
    }
    const double v = r->result["us_per_robot_turn_cpu"].get<double>();
    lo = sizes == 0 ? v : std::min(lo, v);
    hi = sizes == 0 ? v : std::max(hi, v);
    ++sizes;
  }
  if (sizes > 0) {
    std::string m = fmt("%.1f", lo) + "–" + fmt("%.1f µs", hi) + " (" + fmt("%.1fx", hi / lo) + ")";
    if (!missing.empty()) {
      m += "; no figure for " + missing + " robots";
    }
    line("µs/robot-turn within 1.5x from 60 to 6000 robots, 5 m", m,
         missing.empty() && hi / lo <= 1.5);
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  if (o.thread_counts.size() > 1) {
    return runThreadsCompare(o);
  }
  if (o.json) {
    if (o.robots.size() != 1 || o.ranges.size() != 1) {
      usage("--json takes one --robots count and one --range");
    }
    return runHere(o);
  }
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  return runTable(o, self);
}
