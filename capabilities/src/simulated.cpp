#include "collbing/capabilities/simulated.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>
#include <utility>

#include "collbing/core/random.h"

namespace collbing::caps {
namespace {

using physics::World;

class WorldMovement final : public Movement {
 public:
  WorldMovement(World& world, RobotId robot) : world_(world), robot_(robot) {}
  void setVelocity(Vec2 velocity) override { world_.commandVelocity(robot_, velocity); }
  double moveToward(Vec2 target, double speed) override {
    const Vec2 to = physics::operator-(target, world_.robotPosition(robot_));
    const double d = physics::length(to);
    if (d < 1e-9 || !(speed > 0.0)) {
      stop();
      return d;
    }
    const double turn_seconds = world_.environment().physics.turn_seconds;
    const double v = std::min({speed, maxSpeed(), d / turn_seconds});
    world_.commandVelocity(robot_, physics::operator*(to, v / d));
    return d;
  }
  void stop() override { world_.commandVelocity(robot_, {}); }
  double maxSpeed() const override { return world_.environment().robots.max_speed; }

 private:
  World& world_;
  RobotId robot_;
};

/// Standard normal deviates by the Box-Muller transform on core::Rng (platform independent).
class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : rng_(seed) {}
  double next() {
    if (spare_) {
      const double v = *spare_;
      spare_.reset();
      return v;
    }
    const double u1 = 1.0 - rng_.uniform();  // (0, 1]
    const double u2 = rng_.uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 2.0 * std::numbers::pi * u2;
    spare_ = r * std::sin(a);
    return r * std::cos(a);
  }

 private:
  core::Rng rng_;
  std::optional<double> spare_;
};

class WorldLocation final : public Location {
 public:
  WorldLocation(const World& world, RobotId robot, double position_noise, double heading_noise,
                std::uint64_t seed)
      : world_(world),
        robot_(robot),
        position_noise_(position_noise),
        heading_noise_(heading_noise),
        noise_(seed) {}
  Vec2 position() override {
    Vec2 p = world_.robotPosition(robot_);
    if (position_noise_ > 0.0) {
      p.x += position_noise_ * noise_.next();
      p.y += position_noise_ * noise_.next();
    }
    return p;
  }
  double heading() override {
    double h = world_.robotHeading(robot_);
    if (heading_noise_ > 0.0) {
      h += heading_noise_ * noise_.next();
    }
    return h;
  }

 private:
  const World& world_;
  RobotId robot_;
  double position_noise_;
  double heading_noise_;
  Gaussian noise_;
};

class WorldSonar final : public Sonar {
 public:
  WorldSonar(const World& world, RobotId robot, int rays, double range)
      : world_(world),
        robot_(robot),
        rays_(std::max(rays, 1)),
        range_(range),
        hits_(static_cast<std::size_t>(rays_)) {
    for (int i = 0; i < rays_; ++i) {
      angles_.push_back(2.0 * std::numbers::pi * i / rays_);
      directions_.push_back(physics::unitAt(angles_.back()));
    }
  }
  const std::vector<SonarReading>& scan() const override {
    // A plan and its navigator both scan in one turn: the world has not changed in between.
    if (scanned_ && world_.version() == scanned_at_) {
      return last_;
    }
    // One broad-phase query for the whole ring; the same readings as a castRay per ray.
    world_.castRays(robot_, directions_, 0.0, range_, hits_);
    last_.clear();
    last_.reserve(static_cast<std::size_t>(rays_));
    for (std::size_t i = 0; i < hits_.size(); ++i) {
      const physics::RayHit& hit = hits_[i];
      last_.push_back({angles_[i], hit.distance, hit.kind, hit.id, hit.point});
    }
    scanned_ = true;
    scanned_at_ = world_.version();
    return last_;
  }
  int rayCount() const override { return rays_; }
  double range() const override { return range_; }

 private:
  const World& world_;
  RobotId robot_;
  int rays_;
  double range_;
  std::vector<double> angles_;
  std::vector<Vec2> directions_;
  mutable std::vector<physics::RayHit> hits_;  // scratch of scan(): no allocation per scan
  mutable std::vector<SonarReading> last_;     // the last scan, valid at world version
  mutable std::uint64_t scanned_at_ = 0;
  mutable bool scanned_ = false;
};

class WorldBlobFinder final : public BlobFinder {
 public:
  WorldBlobFinder(World& world, RobotId robot, double range, double tolerance)
      : world_(world), robot_(robot), range_(range), tolerance_(tolerance) {}
  std::optional<Identification> identify(Vec2 position, ObjectKind desired) override {
    if (physics::dist(world_.robotPosition(robot_), position) > range_) {
      return std::nullopt;
    }
    const std::optional<BlockId> block = world_.blockAt(position, tolerance_);
    if (!block) {
      return std::nullopt;
    }
    Identification id{*block, world_.objectKind(*block), false};
    if (id.type == desired && !world_.identified(*block)) {
      world_.markIdentified(*block);
      id.newly_identified = true;
    }
    return id;
  }
  double range() const override { return range_; }
  double tolerance() const override { return tolerance_; }

 private:
  World& world_;
  RobotId robot_;
  double range_;
  double tolerance_;
};

class WorldProd final : public Prod {
 public:
  /// Tolerance of grabAt between the asked position and a block centre, m.
  static constexpr double kGrabAtTolerance = 0.3;

  WorldProd(World& world, RobotId robot, std::vector<ObjectKind> allowed, double reach)
      : world_(world), robot_(robot), allowed_(std::move(allowed)), reach_(reach) {}
  bool allows(ObjectKind kind) const override {
    return std::find(allowed_.begin(), allowed_.end(), kind) != allowed_.end();
  }
  std::optional<BlockId> grab() override {
    std::optional<BlockId> best;
    double best_gap = reach_;
    for (const BlockId b : world_.blocks()) {
      if (!candidate(b)) {
        continue;
      }
      const double g = world_.gap(robot_, b);
      if (g <= best_gap) {
        if (!best || g < best_gap) {
          best = b;
          best_gap = g;
        }
      }
    }
    return best ? attach(*best) : std::nullopt;
  }
  std::optional<BlockId> grabAt(Vec2 position) override {
    const std::optional<BlockId> b = world_.blockAt(position, kGrabAtTolerance);
    if (!b || !candidate(*b)) {
      return std::nullopt;
    }
    return attach(*b);
  }
  std::optional<BlockId> drop() override { return world_.release(robot_); }
  std::optional<BlockId> held() const override { return world_.held(robot_); }
  std::optional<Vec2> heldBlockPosition() const override {
    const std::optional<BlockId> b = world_.held(robot_);
    if (!b) {
      return std::nullopt;
    }
    return world_.blockPosition(*b);
  }
  double reach() const override { return reach_; }

 private:
  bool candidate(BlockId b) const { return allows(world_.objectKind(b)) && !world_.holder(b); }
  std::optional<BlockId> attach(BlockId b) {
    if (world_.grab(robot_, b, reach_)) {
      return b;
    }
    return std::nullopt;
  }

  World& world_;
  RobotId robot_;
  std::vector<ObjectKind> allowed_;
  double reach_;
};

class WorldStructureStatus final : public StructureStatus {
 public:
  WorldStructureStatus(const World& world, ZoneId zone, std::string name)
      : world_(world), zone_(zone), name_(std::move(name)) {}
  std::string_view name() const override { return name_; }
  const physics::StructureDef& geometry() const override { return world_.zone(zone_); }
  std::vector<std::optional<Occupant>> occupancy() const override {
    std::vector<std::optional<Occupant>> out;
    for (const std::optional<BlockId>& b : world_.occupancy(zone_)) {
      if (b) {
        out.push_back(Occupant{*b, world_.objectKind(*b)});
      } else {
        out.emplace_back();
      }
    }
    return out;
  }

 private:
  const World& world_;
  ZoneId zone_;
  std::string name_;
};

class WorldClock final : public Clock {
 public:
  explicit WorldClock(const World& world) : world_(world) {}
  core::Turn turns() const override { return world_.turn(); }

 private:
  const World& world_;
};

class WorldAgentStatus final : public AgentStatus {
 public:
  WorldAgentStatus(const World& world, RobotId robot) : world_(world), robot_(robot) {}
  RobotId robot() const override { return robot_; }
  bool failed() const override { return world_.failed(robot_); }

 private:
  const World& world_;
  RobotId robot_;
};

}  // namespace

std::unique_ptr<Movement> makeMovement(World& world, RobotId robot) {
  return std::make_unique<WorldMovement>(world, robot);
}
std::unique_ptr<Location> makeLocation(const World& world, RobotId robot, double position_noise,
                                       double heading_noise, std::uint64_t seed) {
  return std::make_unique<WorldLocation>(world, robot, position_noise, heading_noise, seed);
}
std::unique_ptr<Sonar> makeSonar(const World& world, RobotId robot, int rays, double range) {
  return std::make_unique<WorldSonar>(world, robot, rays, range);
}
std::unique_ptr<BlobFinder> makeBlobFinder(World& world, RobotId robot, double range,
                                           double tolerance) {
  return std::make_unique<WorldBlobFinder>(world, robot, range, tolerance);
}
std::unique_ptr<Prod> makeProd(World& world, RobotId robot, std::vector<ObjectKind> allowed,
                               double reach) {
  return std::make_unique<WorldProd>(world, robot, std::move(allowed), reach);
}
std::unique_ptr<StructureStatus> makeStructureStatus(const World& world, ZoneId zone,
                                                     std::string name) {
  return std::make_unique<WorldStructureStatus>(world, zone, std::move(name));
}
std::unique_ptr<Clock> makeClock(const World& world) {
  return std::make_unique<WorldClock>(world);
}
std::unique_ptr<AgentStatus> makeAgentStatus(const World& world, RobotId robot) {
  return std::make_unique<WorldAgentStatus>(world, robot);
}

}  // namespace collbing::caps
