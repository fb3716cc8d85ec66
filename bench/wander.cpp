#include "wander.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <span>

#include <nlohmann/json.hpp>

#include "collbing/base/random.h"
#include "collbing/physics/world.h"

namespace collbing::bench {
namespace {

using physics::RayHit;
using physics::RobotId;
using physics::Vec2;
using Clock = std::chrono::steady_clock;

double secondsBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

double median(std::vector<double> v) {
  if (v.empty()) {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The foot-bot's proximity reading of an obstacle d metres from the sensor (the ray's start on
// the robot's edge), as ARGoS's `footbot_proximity` default sensor computes it
// (ilpincy/argos3 at 421bd763, the commit of anchors.md section 6:
// src/plugins/robots/foot-bot/simulator/footbot_proximity_default_sensor.cpp,
// CProximitySensorImpl::CalculateReading; issue 18 gives the same constants rounded): 1 up to
// about 1 cm, then 0.0100527 / (d + 0.000163144), which is 0.1 at the 0.1 m range. A miss reads 0.
// (The generic proximity sensor's exp(-d), used before, reads about 0.9 at every distance within
// range.)
constexpr double kFootBotSaturationDistance = 0.009889556;  ///< m; closer reads 1.
constexpr double kFootBotReadingScale = 0.0100527;          ///< m
constexpr double kFootBotReadingOffset = 0.000163144;       ///< m

double footBotProximityReading(double distance) {
  if (distance < kFootBotSaturationDistance) {
    return 1.0;
  }
  return kFootBotReadingScale / (distance + kFootBotReadingOffset);
}

double peakRssMib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

physics::EnvironmentDef wanderEnvironment(const WanderConfig& c) {
  physics::EnvironmentDef env;
  env.name = "wander";
  env.seed = c.seed;
  const double side = arenaSide(c);
  env.arena_width = side;
  env.arena_height = side;
  env.wall_thickness = 0.1;
  env.search_area = env.arena();
  env.physics.turn_seconds = c.tick_seconds;
  env.physics.steps_per_turn = c.steps_per_tick;
  env.physics.velocity_iterations = c.velocity_iterations;
  env.physics.position_iterations = c.position_iterations;
  env.robots.radius = c.radius;
  env.robots.max_speed = c.wheel_speed;
  env.robots.density = c.mass / (std::numbers::pi * c.radius * c.radius);
  return env;
}

struct Placement {
  Vec2 position;
  double heading = 0.0;
};

/// Uniform positions in the arena without overlaps (rejection sampling against a 0.5 m grid of
/// the robots placed so far) and uniform headings.
std::vector<Placement> placeRobots(const WanderConfig& c) {
  const double side = arenaSide(c);
  const double margin = c.radius + 0.005;
  const double min_gap = 2.0 * c.radius + 0.005;
  constexpr double kCell = 0.5;
  const int cells = std::max(1, static_cast<int>(std::ceil(side / kCell)));
  std::vector<int> head(static_cast<std::size_t>(cells) * static_cast<std::size_t>(cells), -1);
  std::vector<int> next;
  std::vector<Placement> out;
  out.reserve(static_cast<std::size_t>(c.robots));
  next.reserve(static_cast<std::size_t>(c.robots));
  base::Rng rng(base::Rng::deriveSeed(c.seed, "wander-placement"));
  auto cellOf = [&](double v) { return std::clamp(static_cast<int>(v / kCell), 0, cells - 1); };
  while (static_cast<int>(out.size()) < c.robots) {
    const Vec2 p{rng.uniform(margin, side - margin), rng.uniform(margin, side - margin)};
    const double heading = rng.uniform(-std::numbers::pi, std::numbers::pi);
    const int cx = cellOf(p.x);
    const int cy = cellOf(p.y);
    bool free = true;
    for (int y = std::max(cy - 1, 0); free && y <= std::min(cy + 1, cells - 1); ++y) {
      for (int x = std::max(cx - 1, 0); free && x <= std::min(cx + 1, cells - 1); ++x) {
        for (int i = head[static_cast<std::size_t>(y * cells + x)]; i >= 0;
             i = next[static_cast<std::size_t>(i)]) {
          if (physics::dist(out[static_cast<std::size_t>(i)].position, p) < min_gap) {
            free = false;
            break;
          }
        }
      }
    }
    if (!free) {
      continue;
    }
    const auto index = static_cast<int>(out.size());
    const auto cell = static_cast<std::size_t>(cy * cells + cx);
    next.push_back(head[cell]);
    head[cell] = index;
    out.push_back({p, heading});
  }
  return out;
}

}  // namespace

double arenaSide(const WanderConfig& config) {
  return std::sqrt(static_cast<double>(config.robots) / config.density);
}

WanderRun runWander(const WanderConfig& c) {
  WanderRun run;
  const Clock::time_point t_start = Clock::now();

  physics::World world(wanderEnvironment(c));
  const auto n = static_cast<std::size_t>(c.robots);
  std::vector<double> heading(n);
  {
    const std::vector<Placement> placed = placeRobots(c);
    for (std::size_t i = 0; i < n; ++i) {
      world.addRobot(placed[i].position, placed[i].heading);
      heading[i] = placed[i].heading;
    }
  }
  // The ring in the robot's frame: ray k at (k + 1/2) * 2 pi / rays, as the foot-bot's.
  const auto rays = static_cast<std::size_t>(c.rays);
  std::vector<Vec2> ring(rays);
  for (std::size_t k = 0; k < rays; ++k) {
    ring[k] = physics::unitAt((static_cast<double>(k) + 0.5) * 2.0 * std::numbers::pi /
                              static_cast<double>(rays));
  }
  std::vector<Vec2> directions(rays);
  std::vector<RayHit> hits(rays);
  // Wheel speeds chosen this tick: +1 turn left, -1 turn right, 0 straight.
  std::vector<signed char> turn(n, 0);
  std::vector<double> cos_heading(n);
  std::vector<double> sin_heading(n);
  const double alpha = c.alpha_degrees * std::numbers::pi / 180.0;
  const double v = c.wheel_speed;
  const double omega = v / c.wheel_base;  // one wheel at v, the other stopped
  const Clock::time_point t_loop = Clock::now();
  run.startup_seconds = secondsBetween(t_start, t_loop);

  for (int tick = 0; tick < c.ticks; ++tick) {
    const Clock::time_point t0 = Clock::now();
    // Sense and decide (footbot_diffusion's ControlStep).
    for (std::size_t i = 0; i < n; ++i) {
      const RobotId id{static_cast<std::uint32_t>(i)};
      const double ch = std::cos(heading[i]);
      const double sh = std::sin(heading[i]);
      cos_heading[i] = ch;
      sin_heading[i] = sh;
      for (std::size_t k = 0; k < rays; ++k) {
        directions[k] = {ring[k].x * ch - ring[k].y * sh, ring[k].y * ch + ring[k].x * sh};
      }
      std::size_t hit_count = 0;
      if (c.ray_mode == RayMode::kBatch) {
        hit_count = world.castRays(id, directions, c.radius, c.ray_range, hits);
      } else {
        const Vec2 centre = world.robotPosition(id);
        for (std::size_t k = 0; k < rays; ++k) {
          hits[k] =
              world.castRay(physics::operator+(centre, physics::operator*(directions[k], c.radius)),
                            directions[k], c.ray_range, id);
          hit_count += hits[k].kind != physics::HitKind::None ? 1 : 0;
        }
      }
      signed char decision = 0;
      if (hit_count > 0) {
        run.ray_hits += hit_count;
        // The foot-bot's readings (0 for no hit), summed as vectors in the robot's frame.
        Vec2 sum;
        for (std::size_t k = 0; k < rays; ++k) {
          if (hits[k].kind != physics::HitKind::None) {
            const double value = footBotProximityReading(hits[k].distance);
            sum.x += value * ring[k].x;
            sum.y += value * ring[k].y;
          }
        }
        sum = physics::operator*(sum, 1.0 / static_cast<double>(rays));
        const double angle = std::atan2(sum.y, sum.x);
        const bool straight = angle >= -alpha && angle <= alpha && physics::length(sum) < c.delta;
        if (!straight) {
          decision = angle > 0.0 ? -1 : +1;  // obstacle on the left: turn right, and vice versa
        }
      }
      turn[i] = decision;
    }
    const Clock::time_point t1 = Clock::now();
    // Act: differential drive, one wheel stopped while turning.
    for (std::size_t i = 0; i < n; ++i) {
      const RobotId id{static_cast<std::uint32_t>(i)};
      const double forward = turn[i] == 0 ? v : 0.5 * v;
      world.commandVelocity(id, {forward * cos_heading[i], forward * sin_heading[i]});
      if (turn[i] != 0) {
        ++run.turning;
        heading[i] += turn[i] * omega * c.tick_seconds;
        if (heading[i] > std::numbers::pi) {
          heading[i] -= 2.0 * std::numbers::pi;
        } else if (heading[i] < -std::numbers::pi) {
          heading[i] += 2.0 * std::numbers::pi;
        }
      }
    }
    const Clock::time_point t2 = Clock::now();
    world.step();
    const Clock::time_point t3 = Clock::now();
    run.sense_seconds += secondsBetween(t0, t1);
    run.control_seconds += secondsBetween(t1, t2);
    run.step_seconds += secondsBetween(t2, t3);
  }
  run.loop_seconds = secondsBetween(t_loop, Clock::now());
  run.hash = world.stateHash();
  return run;
}

WanderSummary measureWander(const WanderConfig& config, int runs) {
  WanderSummary s;
  s.config = config;
  std::vector<double> startup, loop, wall, sense, control, step;
  for (int r = 0; r < std::max(runs, 1); ++r) {
    const WanderRun run = runWander(config);
    s.runs.push_back(run);
    startup.push_back(run.startup_seconds);
    loop.push_back(run.loop_seconds);
    wall.push_back(run.wall_seconds());
    sense.push_back(run.sense_seconds);
    control.push_back(run.control_seconds);
    step.push_back(run.step_seconds);
  }
  s.startup_seconds = median(startup);
  s.loop_seconds = median(loop);
  s.wall_seconds = median(wall);
  s.sense_seconds = median(sense);
  s.control_seconds = median(control);
  s.step_seconds = median(step);
  const double simulated = config.ticks * config.tick_seconds;
  s.real_time_factor = simulated / s.wall_seconds;
  const double robot_ticks = static_cast<double>(config.robots) * config.ticks;
  s.us_per_robot_tick = 1e6 * s.wall_seconds / robot_ticks;
  s.loop_us_per_robot_tick = 1e6 * s.loop_seconds / robot_ticks;
  s.peak_rss_mib = peakRssMib();
  s.hash = s.runs.front().hash;
  for (const WanderRun& run : s.runs) {
    s.deterministic = s.deterministic && run.hash == s.hash;
  }
  return s;
}

std::string toJson(const WanderSummary& s) {
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(s.hash));
  nlohmann::json runs = nlohmann::json::array();
  for (const WanderRun& r : s.runs) {
    runs.push_back(r.wall_seconds());
  }
  const WanderRun& first = s.runs.front();
  nlohmann::json j = {
      {"benchmark", "wander"},
      {"robots", s.config.robots},
      {"ticks", s.config.ticks},
      {"seed", s.config.seed},
      {"arena_side_m", arenaSide(s.config)},
      {"rays", s.config.ray_mode == RayMode::kBatch ? "batch" : "per-ray"},
      {"runs", s.runs.size()},
      {"wall_s", s.wall_seconds},
      {"wall_s_runs", runs},
      {"startup_s", s.startup_seconds},
      {"loop_s", s.loop_seconds},
      {"sense_s", s.sense_seconds},
      {"control_s", s.control_seconds},
      {"step_s", s.step_seconds},
      {"real_time_factor", s.real_time_factor},
      {"us_per_robot_tick", s.us_per_robot_tick},
      {"loop_us_per_robot_tick", s.loop_us_per_robot_tick},
      {"peak_rss_mib", s.peak_rss_mib},
      {"hash", hash},
      {"deterministic", s.deterministic},
      {"ray_hits_per_robot_tick", static_cast<double>(first.ray_hits) /
                                      (static_cast<double>(s.config.robots) * s.config.ticks)},
      {"turning_fraction", static_cast<double>(first.turning) /
                               (static_cast<double>(s.config.robots) * s.config.ticks)},
  };
  return j.dump();
}

const ArgosFigure* argosFigure(int robots) {
  // anchors.md section 6, threads=0. 60 robots: the 600-tick figure (RTF 113; 92 over 6000
  // ticks); 6 robots: the 6000-tick rerun.
  static const ArgosFigure kFigures[] = {
      {6, 1034.0, 60.0 / 1034.0, 1e6 * (60.0 / 1034.0) / (6 * 600), 16.0},
      {60, 113.0, 60.0 / 113.0, 1e6 * (60.0 / 113.0) / (60 * 600), 17.0},
      {600, 8.8, 6.80, 1e6 * 6.80 / (600 * 600), 30.0},
      {6000, 0.51, 118.5, 1e6 * 118.5 / (6000.0 * 600), 167.0},
  };
  for (const ArgosFigure& f : kFigures) {
    if (f.robots == robots) {
      return &f;
    }
  }
  return nullptr;
}

}  // namespace collbing::bench
