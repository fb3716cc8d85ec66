// The wander benchmark: the ARGoS foot-bot diffusion experiment on our World, for a like-for-like
// speed comparison (issue 9). N disc robots wander in a square walled arena at 0.25 robots/m^2,
// each reading a ring of 24 short proximity rays and turning away from what it sees. See
// docs/performance.md for the controller and the figures.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace collbing::bench {

/// How the proximity ring is cast.
enum class RayMode {
  kBatch,   ///< World::castRays: one broad-phase query per robot, no rays when nothing is near.
  kPerRay,  ///< World::castRay for each ray: one broad-phase ray cast per ray.
};

struct WanderConfig {
  int robots = 60;
  std::uint64_t seed = 124;    ///< The seed of the ARGoS runs in anchors.md section 6.
  int ticks = 600;             ///< 10 ticks per second: 60 simulated seconds.
  double density = 0.25;       ///< Robots per square metre; the arena side is sqrt(robots/density).
  double radius = 0.085;       ///< Robot radius, m (the foot-bot's).
  double mass = 1.6;           ///< Robot mass, kg (the foot-bot's in ARGoS dynamics2d).
  double wheel_speed = 0.05;   ///< m/s (footbot_diffusion's velocity of 5 cm/s).
  double wheel_base = 0.14;    ///< Distance between the wheels, m (the foot-bot's).
  int rays = 24;               ///< Proximity rays, evenly spaced, the first at 180/rays degrees.
  double ray_range = 0.1;      ///< m, from the robot's edge.
  double alpha_degrees = 7.5;  ///< Go-straight half angle of the diffusion controller.
  double delta = 0.1;          ///< Proximity vector length above which the robot turns.
  double tick_seconds = 0.1;
  int steps_per_tick = 10;
  int velocity_iterations = 10;  ///< ARGoS's dynamics2d ran 10 solver iterations.
  int position_iterations = 3;   ///< Box2D's default.
  RayMode ray_mode = RayMode::kBatch;
};

struct WanderRun {
  double startup_seconds = 0.0;  ///< Building the world and placing the robots.
  double loop_seconds = 0.0;     ///< The ticks.
  double sense_seconds = 0.0;    ///< Part of loop_seconds: ray casting.
  double control_seconds = 0.0;  ///< Part of loop_seconds: controller and velocity commands.
  double step_seconds = 0.0;     ///< Part of loop_seconds: World::step (Box2D).
  std::uint64_t hash = 0;        ///< World::stateHash() after the last tick.
  std::uint64_t ray_hits = 0;    ///< Rays that hit something, over the run.
  std::uint64_t turning = 0;     ///< Robot-ticks spent turning, over the run.
  double wall_seconds() const { return startup_seconds + loop_seconds; }
};

/// Arena side (m) for `config`: sqrt(robots / density).
double arenaSide(const WanderConfig& config);

/// Builds a fresh world and runs config.ticks ticks. Deterministic: the same config gives the
/// same hash.
WanderRun runWander(const WanderConfig& config);

struct WanderSummary {
  WanderConfig config;
  std::vector<WanderRun> runs;
  // Medians over runs.
  double startup_seconds = 0.0;
  double loop_seconds = 0.0;
  double wall_seconds = 0.0;
  double sense_seconds = 0.0;
  double control_seconds = 0.0;
  double step_seconds = 0.0;
  double real_time_factor = 0.0;        ///< Simulated seconds / median wall seconds.
  double us_per_robot_tick = 0.0;       ///< Median wall seconds / (robots * ticks), in us.
  double loop_us_per_robot_tick = 0.0;  ///< The same without start-up.
  double peak_rss_mib = 0.0;            ///< getrusage maxrss of the process so far.
  std::uint64_t hash = 0;
  bool deterministic = true;  ///< Every run gave the same hash.
};

/// Runs `runs` fresh worlds (>= 1) and summarises them.
WanderSummary measureWander(const WanderConfig& config, int runs);

/// One line of JSON.
std::string toJson(const WanderSummary& summary);

/// ARGoS's one-thread figures for the same experiment (anchors.md section 6), if measured there.
struct ArgosFigure {
  int robots = 0;
  double real_time_factor = 0.0;
  double wall_seconds = 0.0;  ///< For 600 ticks.
  double us_per_robot_tick = 0.0;
  double peak_rss_mib = 0.0;
};
const ArgosFigure* argosFigure(int robots);

}  // namespace collbing::bench
