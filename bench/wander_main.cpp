// wander_bench: the ARGoS foot-bot diffusion experiment on collbing's World (issue 9).
//
//   wander_bench                       the table: 6, 60, 600 and 6000 robots, one process each
//   wander_bench --robots 60,600       the table for these sizes
//   wander_bench --robots 600 --json   one size in this process, one JSON line
//
// Options: --runs R (default 5; 3 from 6000 robots), --ticks T (600), --seed S (124),
// --rays batch|per-ray (batch), --expect-hash HEX (exit 1 unless the final hash matches).
// The exit status is 1 when two runs of one size end in different world hashes.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "child_process.h"
#include "wander.h"

namespace {

using collbing::bench::WanderConfig;

struct Options {
  std::vector<int> robots;
  std::optional<int> runs;
  int ticks = 600;
  std::uint64_t seed = 124;
  std::string rays = "batch";
  bool json = false;
  std::optional<std::string> expect_hash;
};

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "wander_bench: %s\n"
               "usage: wander_bench [--robots N[,N...]] [--runs R] [--ticks T] [--seed S]\n"
               "                    [--rays batch|per-ray] [--json] [--expect-hash HEX]\n",
               why);
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        usage(("missing value after " + arg).c_str());
      }
      return argv[++i];
    };
    if (arg == "--robots") {
      std::stringstream list(value());
      std::string item;
      while (std::getline(list, item, ',')) {
        const int n = std::atoi(item.c_str());
        if (n < 1) {
          usage("--robots takes positive counts");
        }
        o.robots.push_back(n);
      }
    } else if (arg == "--runs") {
      o.runs = std::max(1, std::atoi(value().c_str()));
    } else if (arg == "--ticks") {
      o.ticks = std::max(1, std::atoi(value().c_str()));
    } else if (arg == "--seed") {
      o.seed = std::strtoull(value().c_str(), nullptr, 10);
    } else if (arg == "--rays") {
      o.rays = value();
      if (o.rays != "batch" && o.rays != "per-ray") {
        usage("--rays is batch or per-ray");
      }
    } else if (arg == "--json") {
      o.json = true;
    } else if (arg == "--expect-hash") {
      o.expect_hash = value();
    } else if (arg == "--help" || arg == "-h") {
      usage("help");
    } else {
      usage(("unknown argument " + arg).c_str());
    }
  }
  if (o.robots.empty()) {
    o.robots = {6, 60, 600, 6000};
  }
  return o;
}

int defaultRuns(int robots) {
  return robots >= 6000 ? 3 : 5;
}

/// One size in this process.
int runHere(const Options& o) {
  WanderConfig c;
  c.robots = o.robots.front();
  c.ticks = o.ticks;
  c.seed = o.seed;
  c.ray_mode =
      o.rays == "batch" ? collbing::bench::RayMode::kBatch : collbing::bench::RayMode::kPerRay;
  const collbing::bench::WanderSummary s =
      collbing::bench::measureWander(c, o.runs.value_or(defaultRuns(c.robots)));
  const std::string json = collbing::bench::toJson(s);
  std::cout << json << std::endl;
  if (!s.deterministic) {
    std::fprintf(stderr, "wander_bench: runs of %d robots ended in different hashes\n", c.robots);
    return 1;
  }
  if (o.expect_hash && nlohmann::json::parse(json)["hash"] != *o.expect_hash) {
    std::fprintf(stderr, "wander_bench: hash differs from the expected %s\n",
                 o.expect_hash->c_str());
    return 1;
  }
  return 0;
}

/// Every size in a child process of its own (so that peak memory is per size), then the table.
int runTable(const Options& o, const char* self) {
  std::vector<nlohmann::json> rows;
  int status = 0;
  for (const int n : o.robots) {
    std::string cmd = std::string("'") + self + "' --json --robots " + std::to_string(n) +
                      " --ticks " + std::to_string(o.ticks) + " --seed " + std::to_string(o.seed) +
                      " --rays " + o.rays + " --runs " +
                      std::to_string(o.runs.value_or(defaultRuns(n)));
    std::fprintf(stderr, "running %d robots...\n", n);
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
    } catch (const nlohmann::json::exception&) {
      std::fprintf(stderr, "wander_bench: no result for %d robots\n", n);
      status = 1;
    }
  }
  for (const nlohmann::json& r : rows) {
    std::cout << r.dump() << "\n";
  }
  std::printf(
      "\n| robots | wall s (start-up) | RTF | us/robot/tick | peak RSS MiB | ARGoS RTF | ratio "
      "| ARGoS us/robot/tick | ARGoS RSS MiB | final hash |\n"
      "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  for (const nlohmann::json& r : rows) {
    const int n = r["robots"].get<int>();
    const collbing::bench::ArgosFigure* a = collbing::bench::argosFigure(n);
    const double rtf = r["real_time_factor"].get<double>();
    char argos[128] = "| - | - | - | -";
    if (a != nullptr && o.ticks == 600) {
      std::snprintf(argos, sizeof argos, "| %.3g | %.2fx | %.1f | %.0f", a->real_time_factor,
                    rtf / a->real_time_factor, a->us_per_robot_tick, a->peak_rss_mib);
    }
    std::printf("| %d | %.3f (%.3f) | %.4g | %.2f | %.0f %s | %s |\n", n, r["wall_s"].get<double>(),
                r["startup_s"].get<double>(), rtf, r["us_per_robot_tick"].get<double>(),
                r["peak_rss_mib"].get<double>(), argos, r["hash"].get<std::string>().c_str());
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  if (o.json || (o.robots.size() == 1 && o.expect_hash)) {
    if (o.robots.size() != 1) {
      usage("--json takes one --robots count");
    }
    return runHere(o);
  }
  // Not "/proc/self/exe" itself: popen's shell would resolve that to the shell.
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  return runTable(o, self.c_str());
}
