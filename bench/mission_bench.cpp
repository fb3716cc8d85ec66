// Scale benchmark of the full object construction mission (issue 8): the application on scaled
// scenarios (6, 60, 600 robots; 6000 with --stretch) for a fixed number of turns, with the
// per-phase split of a turn, peak RSS, and the same bodies and motions stepped by a bare
// physics::World in the same process (the overhead ratio: total / physics-only).
//
//   mission_bench                         the table: 6 and 60 robots with unlimited and 5 m range,
//                                         600 robots with 5 m range (see kUnlimitedUpTo)
//   mission_bench --robots 60 --range 5 --json   one size and range, one JSON line
//
// Scaling (robots = 6s, s = 1, 10, 100, 1000): 2s searchers, 2s A/C and 2s B constructors; 7s
// blocks (3s A, 2s B, 2s C) placed uniformly in the search area; arena area 400s m^2 (the default's
// density). There is ONE building (7s cells) and one B and one C tower (2s cells each), as the
// mission needs, in a row along the north wall in the default's order and spacing; when that row
// is longer than the square arena's side the arena becomes a wider rectangle of the same area.
// 6 robots is the default scenario itself (configs/), unchanged.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "child_process.h"
#include "collbing/app/generator.h"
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
};

// Without a range bound every robot knows every other, and DPTSS's rough schedule costs
// (free tasks x idle agents) per selection: at 600 robots and 700 tasks a run of 100 turns
// takes minutes. The default table runs larger teams with the 5 m range only; --robots N
// --range 0 still runs them unlimited.
constexpr int kUnlimitedUpTo = 60;

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "mission_bench: %s\nusage: mission_bench [--robots N]... [--range M]... "
               "[--turns T] [--runs R] [--seed S] [--stretch] [--json [--trace FILE]]\n",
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
    } else if (a == "--json") {
      o.json = true;
    } else if (a == "--stretch") {
      o.stretch = true;
    } else if (a == "--trace") {
      o.trace = value();
    } else {
      usage(("unknown option " + a).c_str());
    }
  }
  o.robots_given = !o.robots.empty();
  if (o.robots.empty()) {
    o.robots = {6, 60, 600};
    if (o.stretch) {
      o.robots.push_back(6000);
    }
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
/// (collbing/app/generator.h: row layout, robots in rows).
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

/// One size and range, in this process: `runs` fresh simulations, then the bare-World replay.
int runHere(const Options& o) {
  const int robots = o.robots.front();
  const double range = o.ranges.front();
  const int runs = o.runs > 0 ? o.runs : std::max(2, defaultRuns(robots));
  const auto t_setup = Clock::now();
  const Scenario sc = scaledScenario(robots, o.seed);
  const double scenario_s = std::chrono::duration<double>(Clock::now() - t_setup).count();

  collbing::app::RunOptions ro;
  ro.seed = o.seed;
  ro.range = range;
  ro.max_turns = o.turns;
  ro.profile = true;

  std::vector<double> wall, startup;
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
    if (r == 0) {
      commands.reserve(static_cast<std::size_t>(o.turns) * robots);
      sim.setAfterTurn([&](const collbing::app::Simulation& s) {
        const auto& w = s.world();
        for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(robots); ++i) {
          commands.push_back(w.commandedVelocity(collbing::physics::RobotId{i}));
        }
      });
    }
    const collbing::app::RunSummary sum = sim.run();
    const auto t2 = Clock::now();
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
  j["wall_s"] = wall_s;
  j["wall_s_all"] = wall;
  j["startup_s"] = median(startup);
  j["scenario_s"] = scenario_s;
  j["turns_per_s"] = static_cast<double>(first.turns) / wall_s;
  j["real_time_factor"] = sim_s / wall_s;
  j["us_per_robot_turn"] = 1e6 * wall_s / (static_cast<double>(first.turns) * robots);
  j["peak_rss_mib"] = static_cast<double>(ru.ru_maxrss) / 1024.0;
  j["phases_s"] = {{"failures", phase(&P::failures)}, {"radio", phase(&P::radio)},
                   {"decide", phase(&P::decide)},     {"act", phase(&P::act)},
                   {"physics", phase(&P::physics)},   {"record", phase(&P::record)}};
  j["bare_physics_s"] = bare_s;
  j["overhead_ratio"] = wall_s / bare_s;
  j["messages_sent"] = first.messages_sent;
  j["tasks_achieved"] = first.tasks_achieved;
  j["blocks_placed"] = first.blocks_placed;
  j["world_hash"] = hex(first.world_hash);
  j["trace_hash"] = hex(first.trace_hash);
  j["bare_world_hash"] = hex(bare_hash);
  j["deterministic"] = same;
  std::cout << j.dump() << std::endl;
  return same ? 0 : 1;
}

int runTable(const Options& o, const std::string& self) {
  std::vector<nlohmann::json> rows;
  int status = 0;
  for (const double range : o.ranges) {
    for (const int n : o.robots) {
      if (range <= 0.0 && n > kUnlimitedUpTo && !o.robots_given) {
        continue;
      }
      std::string cmd = "'" + self + "' --json --robots " + std::to_string(n) + " --range " +
                        std::to_string(range) + " --turns " + std::to_string(o.turns) + " --seed " +
                        std::to_string(o.seed);
      if (o.runs > 0) {
        cmd += " --runs " + std::to_string(o.runs);
      }
      std::fprintf(stderr, "running %d robots, range %g...\n", n, range);
      const auto child = collbing::bench::runChild(cmd);
      if (!child) {
        return 1;
      }
      const std::string& text = child->text;
      if (!child->ok) {
        status = 1;
      }
      try {
        rows.push_back(nlohmann::json::parse(text));
        std::cout << rows.back().dump() << std::endl;
      } catch (const nlohmann::json::exception&) {
        std::fprintf(stderr, "mission_bench: no result for %d robots\n", n);
        status = 1;
      }
    }
  }
  std::printf(
      "\n| robots | range m | arena m | turns/s | RTF | µs/robot/turn | peak RSS MiB | radio | "
      "decide | act | physics | record | bare Box2D s | total s | overhead | world hash |\n"
      "|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  const auto range_text = [](double m) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", m);
    return m > 0 ? std::string(buf) : std::string("∞");
  };
  for (const auto& r : rows) {
    const double wall = r["wall_s"].get<double>();
    const auto& p = r["phases_s"];
    const auto pct = [&](const char* k) { return 100.0 * p[k].get<double>() / wall; };
    std::printf(
        "| %d | %s | %.0f × %.0f | %.0f | %.4g | %.2f | %.0f | %.0f%% | %.0f%% | %.0f%% | %.0f%% | "
        "%.0f%% | %.3f | %.3f | %.2fx | `%s` |\n",
        r["robots"].get<int>(), range_text(r["range_m"].get<double>()).c_str(),
        r["arena_m"][0].get<double>(), r["arena_m"][1].get<double>(),
        r["turns_per_s"].get<double>(), r["real_time_factor"].get<double>(),
        r["us_per_robot_turn"].get<double>(), r["peak_rss_mib"].get<double>(), pct("radio"),
        pct("decide"), pct("act"), pct("physics"), pct("record"), r["bare_physics_s"].get<double>(),
        wall, r["overhead_ratio"].get<double>(), r["world_hash"].get<std::string>().c_str());
    if (!r["deterministic"].get<bool>()) {
      std::printf("  (runs of %d robots ended in different hashes!)\n", r["robots"].get<int>());
    }
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  if (o.json) {
    if (o.robots.size() != 1 || o.ranges.size() != 1) {
      usage("--json takes one --robots count and one --range");
    }
    return runHere(o);
  }
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  return runTable(o, self);
}
