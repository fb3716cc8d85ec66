// A small kinematic stand-in for the Box2D world, and fake capabilities bound to it, so that
// plans can be driven turn by turn without physics. Robots are discs, blocks axis-aligned squares
// (robots never turn: the real bodies have fixed rotation). Each turn, every robot moves by its
// commanded velocity times the turn length; a held block moves rigidly with its robot; robots
// stay inside the arena and out of each other; a robot disc or a carried block that runs into a
// free block shoves it out of the way (and the shove is recorded, so tests can tell when a placed
// block was bumped).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "collbing/app/construction/vocabulary.h"
#include "collbing/capabilities/blob_finder.h"
#include "collbing/capabilities/clock.h"
#include "collbing/capabilities/location.h"
#include "collbing/capabilities/movement.h"
#include "collbing/capabilities/prod.h"
#include "collbing/capabilities/sonar.h"
#include "collbing/capabilities/structure_status.h"
#include "collbing/core/random.h"
#include "collbing/core/task.h"
#include "collbing/physics/geometry.h"
#include "collbing/physics/structure.h"
#include "collbing/plans/plan.h"
#include "construction/plans.h"

namespace collbing::plans::testing {

using construction::BlockType;

/// The construction plan for `goal` (construction::planRegistry()), or null.
inline std::unique_ptr<Plan> makePlan(std::string_view goal, const PlanEnv& env) {
  return construction::planRegistry().make(goal, env);
}
using core::Vec2;
using physics::HitKind;
using physics::Rect;
using physics::StructureDef;
/// The construction zones the fake world keeps (its own names; the real world indexes zones).
enum class StructureKind : std::uint8_t { Building, BTower, CTower };
using physics::operator+;
using physics::operator-;
using physics::operator*;
using physics::dist;
using physics::length;

class FakeWorld {
 public:
  struct Robot {
    Vec2 pos;
    Vec2 vel;
    double heading = 0.0;
    std::optional<std::uint32_t> held;
    Vec2 held_offset;  ///< Block centre minus robot centre, fixed at the grab.
  };
  struct Block {
    BlockType type = BlockType::A;
    Vec2 pos;
    bool identified = false;
    std::optional<std::uint32_t> holder;
    double shoved = 0.0;  ///< Total distance this block was shoved by robots or carried blocks.
  };

  explicit FakeWorld(Rect arena, double turn_seconds = 0.1) : arena_(arena), dt_(turn_seconds) {}

  double robot_radius = 0.25;
  double block_size = 0.4;
  double max_speed = 1.0;

  std::uint32_t addRobot(Vec2 p) {
    robots_.push_back({p, {}, 0.0, std::nullopt, {}});
    return static_cast<std::uint32_t>(robots_.size() - 1);
  }
  std::uint32_t addBlock(BlockType type, Vec2 p) {
    blocks_.push_back({type, p, false, std::nullopt, 0.0});
    return static_cast<std::uint32_t>(blocks_.size() - 1);
  }
  /// A static box (an obstacle of the generated scenarios): the sonar sees it as a wall (id 4 on),
  /// robots cannot enter it.
  void addObstacle(Rect box) { obstacles_.push_back(box); }
  void setStructure(StructureKind kind, const StructureDef& def) { structures_[index(kind)] = def; }
  const StructureDef& structure(StructureKind kind) const { return structures_[index(kind)]; }

  Robot& robot(std::uint32_t id) { return robots_.at(id); }
  const Robot& robot(std::uint32_t id) const { return robots_.at(id); }
  Block& block(std::uint32_t id) { return blocks_.at(id); }
  const Block& block(std::uint32_t id) const { return blocks_.at(id); }
  std::size_t blockCount() const { return blocks_.size(); }
  std::size_t robotCount() const { return robots_.size(); }
  const Rect& arena() const { return arena_; }
  double turnSeconds() const { return dt_; }
  core::Turn turn() const { return turn_; }

  /// Moves a robot out of the way of everything (tests use it to take a robot off the floor).
  void removeRobot(std::uint32_t id) {
    robots_.at(id).pos = {-1000.0 - id, -1000.0};
    robots_.at(id).vel = {};
  }

  /// The cell of `kind` whose square holds point `p` (lower index on a boundary), or nullopt.
  std::optional<int> cellOf(StructureKind kind, Vec2 p) const {
    const StructureDef& s = structure(kind);
    const Vec2 d = p - s.origin;
    const double along = physics::dot(d, s.direction) / s.cell_size;
    const double across = physics::dot(d, physics::perpendicular(s.direction));
    if (std::abs(across) > 0.5 * s.cell_size) {
      return std::nullopt;
    }
    const double i = std::ceil(along - 0.5);
    if (i < 0.0 || i >= static_cast<double>(s.cell_count)) {
      return std::nullopt;
    }
    return static_cast<int>(i);
  }
  /// The cell of `kind` the free (unheld) block `id` sits in, or nullopt.
  std::optional<int> cellOfBlock(StructureKind kind, std::uint32_t id) const {
    const Block& b = block(id);
    if (b.holder) {
      return std::nullopt;
    }
    return cellOf(kind, b.pos);
  }
  /// For every cell of `kind`, the lowest-id free block whose centre lies in it.
  std::vector<std::optional<std::uint32_t>> occupancy(StructureKind kind) const {
    std::vector<std::optional<std::uint32_t>> out(
        static_cast<std::size_t>(structure(kind).cell_count));
    for (std::uint32_t i = 0; i < blocks_.size(); ++i) {
      if (const auto c = cellOfBlock(kind, i); c && !out[static_cast<std::size_t>(*c)]) {
        out[static_cast<std::size_t>(*c)] = i;
      }
    }
    return out;
  }

  /// The block whose centre is nearest `p` and within `tolerance`.
  std::optional<std::uint32_t> blockAt(Vec2 p, double tolerance) const {
    std::optional<std::uint32_t> best;
    double best_d = tolerance;
    for (std::uint32_t i = 0; i < blocks_.size(); ++i) {
      const double d = dist(p, blocks_[i].pos);
      if (d <= best_d) {
        best = i;
        best_d = d;
      }
    }
    return best;
  }
  /// Gap between a robot's edge and a block's edge (negative when they overlap).
  double gap(std::uint32_t robot_id, std::uint32_t block_id) const {
    const Vec2 c = closestOnBlock(block(block_id).pos, robot(robot_id).pos);
    return dist(c, robot(robot_id).pos) - robot_radius;
  }

  bool grab(std::uint32_t robot_id, std::uint32_t block_id, double reach) {
    Robot& r = robot(robot_id);
    Block& b = block(block_id);
    if (r.held || b.holder || gap(robot_id, block_id) > reach) {
      return false;
    }
    r.held = block_id;
    r.held_offset = b.pos - r.pos;
    b.holder = robot_id;
    return true;
  }
  std::optional<std::uint32_t> release(std::uint32_t robot_id) {
    Robot& r = robot(robot_id);
    const auto id = r.held;
    if (id) {
      block(*id).holder.reset();
      r.held.reset();
    }
    return id;
  }

  /// One sonar ray from `robot_id`'s centre: walls, other robots, and every block except the one
  /// the robot holds.
  caps::SonarReading castRay(std::uint32_t robot_id, double angle, double range) const {
    const Vec2 o = robot(robot_id).pos;
    const Vec2 d{std::cos(angle), std::sin(angle)};
    double best = range;
    HitKind kind = HitKind::None;
    std::uint32_t id = 0;
    const auto consider = [&](std::optional<double> t, HitKind k, std::uint32_t i) {
      if (t && *t < best) {
        best = *t;
        kind = k;
        id = i;
      }
    };
    // Walls: the inner faces of the arena (0 = min x, 1 = max x, 2 = min y, 3 = max y).
    if (d.x < -1e-12) {
      consider((arena_.min.x - o.x) / d.x, HitKind::Wall, 0);
    }
    if (d.x > 1e-12) {
      consider((arena_.max.x - o.x) / d.x, HitKind::Wall, 1);
    }
    if (d.y < -1e-12) {
      consider((arena_.min.y - o.y) / d.y, HitKind::Wall, 2);
    }
    if (d.y > 1e-12) {
      consider((arena_.max.y - o.y) / d.y, HitKind::Wall, 3);
    }
    for (std::uint32_t i = 0; i < obstacles_.size(); ++i) {
      consider(rayRect(o, d, obstacles_[i]), HitKind::Wall, 4 + i);
    }
    for (std::uint32_t i = 0; i < robots_.size(); ++i) {
      if (i != robot_id) {
        consider(rayCircle(o, d, robots_[i].pos, robot_radius), HitKind::Robot, i);
      }
    }
    for (std::uint32_t i = 0; i < blocks_.size(); ++i) {
      if (blocks_[i].holder != robot_id) {
        consider(rayBox(o, d, blocks_[i].pos, block_size * 0.5), HitKind::Block, i);
      }
    }
    return {angle, best, kind, kind == HitKind::None ? 0u : id, o + d * best};
  }

  /// One turn: integrate velocities, keep robots in the arena and apart, shove free blocks.
  void advance() {
    for (std::uint32_t i = 0; i < robots_.size(); ++i) {
      Robot& r = robots_[i];
      if (r.pos.x < -500.0) {
        continue;  // removed
      }
      const Vec2 step = r.vel * dt_;
      if (length(step) > 1e-12) {
        r.heading = std::atan2(step.y, step.x);
      }
      r.pos = r.pos + step;
      // Inside the arena, robot disc and carried block alike.
      Vec2 fix{0, 0};
      const auto keepIn = [&](Vec2 p, double half) {
        fix.x = std::max(fix.x, arena_.min.x + half - p.x);
        fix.x = std::min(fix.x, arena_.max.x - half - p.x);
        fix.y = std::max(fix.y, arena_.min.y + half - p.y);
        fix.y = std::min(fix.y, arena_.max.y - half - p.y);
      };
      keepIn(r.pos, robot_radius);
      if (r.held) {
        keepIn(r.pos + r.held_offset, block_size * 0.5);
      }
      r.pos = r.pos + fix;
      // Out of the obstacles, along the normal of the nearest face (so a robot slides along one
      // it meets at a slant, and stops at one it meets square on).
      for (const Rect& ob : obstacles_) {
        const Vec2 c{std::clamp(r.pos.x, ob.min.x, ob.max.x),
                     std::clamp(r.pos.y, ob.min.y, ob.max.y)};
        const Vec2 out = r.pos - c;
        const double d = length(out);
        if (d < robot_radius && d > 1e-9) {
          r.pos = r.pos + out * ((robot_radius - d) / d);
        }
      }
      // Out of other robots (they do not budge).
      for (std::uint32_t j = 0; j < robots_.size(); ++j) {
        if (j == i) {
          continue;
        }
        const Vec2 away = r.pos - robots_[j].pos;
        const double d = length(away);
        if (d < 2.0 * robot_radius && d > 1e-9) {
          r.pos = r.pos + away * ((2.0 * robot_radius - d) / d);
        }
      }
      if (r.held) {
        block(*r.held).pos = r.pos + r.held_offset;
      }
      // Shove free blocks out of the robot's disc and out of its carried block.
      for (std::uint32_t k = 0; k < blocks_.size(); ++k) {
        Block& b = blocks_[k];
        if (b.holder) {
          continue;
        }
        const Vec2 c = closestOnBlock(b.pos, r.pos);
        const Vec2 rc = c - r.pos;
        const double d = length(rc);
        if (d < robot_radius) {
          Vec2 shove;
          if (d > 1e-9) {
            shove = rc * ((robot_radius - d) / d);
          } else {
            shove = boxShove(b.pos - r.pos, robot_radius + block_size * 0.5);
          }
          b.pos = b.pos + shove;
          b.shoved += length(shove);
        }
        if (r.held) {
          const Vec2 delta = b.pos - block(*r.held).pos;
          if (std::abs(delta.x) < block_size - 1e-9 && std::abs(delta.y) < block_size - 1e-9) {
            const Vec2 shove = boxShove(delta, block_size);
            b.pos = b.pos + shove;
            b.shoved += length(shove);
          }
        }
      }
    }
    ++turn_;
  }

 private:
  static std::size_t index(StructureKind k) { return static_cast<std::size_t>(k); }

  Vec2 closestOnBlock(Vec2 centre, Vec2 p) const {
    const double h = block_size * 0.5;
    return {std::clamp(p.x, centre.x - h, centre.x + h),
            std::clamp(p.y, centre.y - h, centre.y + h)};
  }
  /// The smallest axis-aligned move taking a box at offset `delta` to separation `sep`.
  static Vec2 boxShove(Vec2 delta, double sep) {
    const double ox = sep - std::abs(delta.x);
    const double oy = sep - std::abs(delta.y);
    if (ox < oy) {
      return {delta.x >= 0 ? ox : -ox, 0.0};
    }
    return {0.0, delta.y >= 0 ? oy : -oy};
  }
  /// Entry distance of a ray into an axis-aligned box; nullopt when missed or from inside.
  static std::optional<double> rayBox(Vec2 o, Vec2 d, Vec2 c, double h) {
    double t0 = -std::numeric_limits<double>::infinity();
    double t1 = std::numeric_limits<double>::infinity();
    const double os[2] = {o.x - c.x, o.y - c.y};
    const double ds[2] = {d.x, d.y};
    for (int a = 0; a < 2; ++a) {
      if (std::abs(ds[a]) < 1e-12) {
        if (std::abs(os[a]) > h) {
          return std::nullopt;
        }
        continue;
      }
      double ta = (-h - os[a]) / ds[a];
      double tb = (h - os[a]) / ds[a];
      if (ta > tb) {
        std::swap(ta, tb);
      }
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (t0 > t1 || t0 <= 0.0) {
      return std::nullopt;
    }
    return t0;
  }
  /// Distance along the unit ray o + t d to the first face of `r` it meets (slab test).
  static std::optional<double> rayRect(Vec2 o, Vec2 d, const Rect& r) {
    double t0 = 0.0;
    double t1 = 1e18;
    const double os[2] = {o.x, o.y};
    const double ds[2] = {d.x, d.y};
    const double lo[2] = {r.min.x, r.min.y};
    const double hi[2] = {r.max.x, r.max.y};
    for (int k = 0; k < 2; ++k) {
      if (std::abs(ds[k]) < 1e-12) {
        if (os[k] < lo[k] || os[k] > hi[k]) {
          return std::nullopt;
        }
        continue;
      }
      double a = (lo[k] - os[k]) / ds[k];
      double b = (hi[k] - os[k]) / ds[k];
      if (a > b) {
        std::swap(a, b);
      }
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
    }
    if (t0 > t1) {
      return std::nullopt;
    }
    return t0;
  }
  static std::optional<double> rayCircle(Vec2 o, Vec2 d, Vec2 c, double r) {
    const Vec2 oc = o - c;
    const double b = physics::dot(oc, d);
    const double cc = physics::dot(oc, oc) - r * r;
    if (cc <= 0.0) {
      return std::nullopt;  // inside
    }
    const double disc = b * b - cc;
    if (disc < 0.0) {
      return std::nullopt;
    }
    const double t = -b - std::sqrt(disc);
    return t > 0.0 ? std::optional(t) : std::nullopt;
  }

  Rect arena_;
  double dt_;
  core::Turn turn_ = 0;
  std::vector<Robot> robots_;
  std::vector<Block> blocks_;
  std::vector<Rect> obstacles_;
  std::array<StructureDef, 3> structures_{};
};

// --- fake capabilities, each bound to one robot of a FakeWorld --------------------------------

class FakeMovement final : public caps::Movement {
 public:
  FakeMovement(FakeWorld& w, std::uint32_t r) : w_(w), r_(r) {}
  void setVelocity(Vec2 v) override {
    const double s = length(v);
    w_.robot(r_).vel = s > maxSpeed() ? v * (maxSpeed() / s) : v;
  }
  double moveToward(Vec2 target, double speed) override {
    const Vec2 to = target - w_.robot(r_).pos;
    const double d = length(to);
    if (d < 1e-9 || !(speed > 0.0)) {
      stop();
      return d;
    }
    const double v = std::min({speed, maxSpeed(), d / w_.turnSeconds()});
    w_.robot(r_).vel = to * (v / d);
    return d;
  }
  void stop() override { w_.robot(r_).vel = {}; }
  double maxSpeed() const override { return w_.max_speed; }

 private:
  FakeWorld& w_;
  std::uint32_t r_;
};

class FakeLocation final : public caps::Location {
 public:
  FakeLocation(FakeWorld& w, std::uint32_t r) : w_(w), r_(r) {}
  Vec2 position() override { return w_.robot(r_).pos; }
  double heading() override { return w_.robot(r_).heading; }

 private:
  FakeWorld& w_;
  std::uint32_t r_;
};

class FakeSonar final : public caps::Sonar {
 public:
  FakeSonar(FakeWorld& w, std::uint32_t r, int rays = 16, double range = 3.0)
      : w_(w), r_(r), rays_(rays), range_(range) {}
  const std::vector<caps::SonarReading>& scan() const override {
    last_.clear();
    for (int i = 0; i < rays_; ++i) {
      last_.push_back(w_.castRay(r_, 2.0 * std::numbers::pi * i / rays_, range_));
    }
    return last_;
  }
  int rayCount() const override { return rays_; }
  double range() const override { return range_; }

 private:
  FakeWorld& w_;
  std::uint32_t r_;
  int rays_;
  double range_;
  mutable std::vector<caps::SonarReading> last_;
};

class FakeBlobFinder final : public caps::BlobFinder {
 public:
  FakeBlobFinder(FakeWorld& w, std::uint32_t r, double range = 3.0, double tolerance = 0.3)
      : w_(w), r_(r), range_(range), tolerance_(tolerance) {}
  std::optional<caps::Identification> identify(Vec2 position,
                                               physics::ObjectKind desired) override {
    ++calls;
    if (dist(w_.robot(r_).pos, position) > range_) {
      return std::nullopt;
    }
    const auto b = w_.blockAt(position, tolerance_);
    if (!b) {
      return std::nullopt;
    }
    FakeWorld::Block& block = w_.block(*b);
    caps::Identification id{physics::BlockId{*b}, block.type, false};
    if (block.type == desired && !block.identified) {
      block.identified = true;
      id.newly_identified = true;
    }
    return id;
  }
  double range() const override { return range_; }
  double tolerance() const override { return tolerance_; }
  int calls = 0;

 private:
  FakeWorld& w_;
  std::uint32_t r_;
  double range_;
  double tolerance_;
};

class FakeProd final : public caps::Prod {
 public:
  FakeProd(FakeWorld& w, std::uint32_t r, std::vector<BlockType> allowed, double reach = 0.35)
      : w_(w), r_(r), allowed_(std::move(allowed)), reach_(reach) {}
  bool allows(physics::ObjectKind t) const override {
    return std::find(allowed_.begin(), allowed_.end(), t) != allowed_.end();
  }
  std::optional<physics::BlockId> grab() override {
    std::optional<std::uint32_t> best;
    double best_gap = reach_;
    for (std::uint32_t i = 0; i < w_.blockCount(); ++i) {
      if (!candidate(i)) {
        continue;
      }
      const double g = w_.gap(r_, i);
      if (g <= best_gap) {
        best = i;
        best_gap = g;
      }
    }
    return best ? attach(*best) : std::nullopt;
  }
  std::optional<physics::BlockId> grabAt(Vec2 position) override {
    const auto b = w_.blockAt(position, 0.3);
    if (!b || !candidate(*b)) {
      return std::nullopt;
    }
    return attach(*b);
  }
  std::optional<physics::BlockId> drop() override {
    const auto b = w_.release(r_);
    if (!b) {
      return std::nullopt;
    }
    ++drops;
    return physics::BlockId{*b};
  }
  std::optional<physics::BlockId> held() const override {
    const auto b = w_.robot(r_).held;
    return b ? std::optional(physics::BlockId{*b}) : std::nullopt;
  }
  std::optional<Vec2> heldBlockPosition() const override {
    const auto b = w_.robot(r_).held;
    return b ? std::optional(w_.block(*b).pos) : std::nullopt;
  }
  double reach() const override { return reach_; }
  int drops = 0;

 private:
  bool candidate(std::uint32_t b) const { return allows(w_.block(b).type) && !w_.block(b).holder; }
  std::optional<physics::BlockId> attach(std::uint32_t b) {
    if (w_.grab(r_, b, reach_)) {
      return physics::BlockId{b};
    }
    return std::nullopt;
  }

  FakeWorld& w_;
  std::uint32_t r_;
  std::vector<BlockType> allowed_;
  double reach_;
};

class FakeStructureStatus final : public caps::StructureStatus {
 public:
  FakeStructureStatus(const FakeWorld& w, StructureKind kind) : w_(w), kind_(kind) {}
  std::string_view name() const override {
    switch (kind_) {
      case StructureKind::BTower:
        return "ObjectBTowerStatus";
      case StructureKind::CTower:
        return "ObjectCTowerStatus";
      case StructureKind::Building:
        break;
    }
    return "BuildingStatus";
  }
  const StructureDef& geometry() const override { return w_.structure(kind_); }
  std::vector<std::optional<caps::Occupant>> occupancy() const override {
    std::vector<std::optional<caps::Occupant>> out;
    for (const auto& b : w_.occupancy(kind_)) {
      if (b) {
        out.push_back(caps::Occupant{physics::BlockId{*b}, w_.block(*b).type});
      } else {
        out.emplace_back();
      }
    }
    return out;
  }

 private:
  const FakeWorld& w_;
  StructureKind kind_;
};

class FakeClock final : public caps::Clock {
 public:
  explicit FakeClock(const FakeWorld& w) : w_(w) {}
  core::Turn turns() const override { return w_.turn(); }

 private:
  const FakeWorld& w_;
};

class FakeKnowledge final : public construction::ConstructionKnowledge {
 public:
  int total(caps::ObjectKind t) const override { return totals[t.value]; }
  int found(caps::ObjectKind t) const override { return founds[t.value]; }
  bool covered(caps::ObjectKind, caps::BlockId block) const override {
    return covered_blocks.contains(block.value);
  }
  std::array<int, 3> totals{0, 0, 0};
  std::array<int, 3> founds{0, 0, 0};
  std::optional<BlockType> placed(caps::BlockId block) const override {
    const auto it = placed_blocks.find(block.value);
    return it == placed_blocks.end() ? std::nullopt : std::optional(it->second);
  }
  std::set<std::uint32_t> covered_blocks;  ///< Blocks a task the robot knows of is about.
  /// Blocks the robot believes placed on the building (their delivery goals achieved).
  std::map<std::uint32_t, BlockType> placed_blocks;
};

struct RaisedEvent {
  std::string name;
  core::TaskParams params;
  core::Turn turn = 0;
};

class EventLog final : public GoalEvents {
 public:
  explicit EventLog(const FakeWorld& w) : w_(w) {}
  void raise(std::string_view event, const core::TaskParams& params) override {
    events.push_back({std::string(event), params, w_.turn()});
  }
  int count(std::string_view name) const {
    return static_cast<int>(
        std::count_if(events.begin(), events.end(), [&](const auto& e) { return e.name == name; }));
  }
  std::vector<RaisedEvent> events;

 private:
  const FakeWorld& w_;
};

// --- a test rig: one robot with a full set of fake capabilities in a 12 m x 12 m arena ---------
//
// Layout (y up; the rows lie along the north side and are delivered to from the south):
//   C tower: cells at (1.5, 10.5), (2.0, 10.5)
//   building: cells at (4.0, 10.5) ... (5.5, 10.5)
//   B tower: cells at (8.5, 10.5), (9.0, 10.5)
//   search area: x 1..11, y 1..8.

inline StructureDef row(Vec2 origin, int cells) {
  StructureDef d;
  d.origin = origin;
  d.direction = {1.0, 0.0};
  d.cell_size = 0.5;
  d.cell_count = cells;
  d.approach_normal = {0.0, -1.0};
  return d;
}

inline core::Task task(std::string kind, core::TaskParams params = {}) {
  core::Task t;
  t.id = core::TaskId{kind};
  t.kind = std::move(kind);
  t.params = std::move(params);
  return t;
}

/// Decimal text with 3 decimals, as the plans write coordinates.
inline std::string fmt3(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

/// The task parameters (object, x, y) of a block, as Find-object-X's found event gives them.
inline core::TaskParams blockParams(std::uint32_t id, Vec2 p) {
  return {{"object", std::to_string(id)}, {"x", fmt3(p.x)}, {"y", fmt3(p.y)}};
}

class Rig {
 public:
  explicit Rig(Vec2 start = {6.0, 2.0}, std::uint64_t seed = 7)
      : Rig(start, seed, Rect{{0.0, 0.0}, {12.0, 12.0}}, Rect{{1.0, 1.0}, {11.0, 8.0}}) {}
  /// A rig in a larger `arena` (the rows stay where they are) searching `search_area`.
  Rig(Vec2 start, std::uint64_t seed, Rect arena, Rect search_area)
      : world(arena),
        ego(world.addRobot(start)),
        movement(world, ego),
        location(world, ego),
        sonar(world, ego),
        blob_finder(world, ego),
        prod(world, ego, {BlockType::A, BlockType::C}),
        building(world, StructureKind::Building),
        b_tower(world, StructureKind::BTower),
        c_tower(world, StructureKind::CTower),
        clock(world),
        events(world),
        rng(seed) {
    world.setStructure(StructureKind::Building, row({4.0, 10.5}, 4));
    world.setStructure(StructureKind::BTower, row({8.5, 10.5}, 2));
    world.setStructure(StructureKind::CTower, row({1.5, 10.5}, 2));
    env.caps = {
        &movement, &location, &sonar, &blob_finder, &prod, &clock, {&building, &b_tower, &c_tower}};
    env.knowledge = &knowledge;
    env.events = &events;
    env.rng = &rng;
    env.settings.turn_seconds = world.turnSeconds();
    env.settings.robot_radius = world.robot_radius;
    env.settings.block_size = world.block_size;
    env.settings.arena = world.arena();
    env.settings.search_area = search_area;
  }
  Rig(const Rig&) = delete;
  Rig& operator=(const Rig&) = delete;

  /// Replaces the robot's prod by one allowing `allowed`.
  void useProd(std::vector<BlockType> allowed) {
    prod_override = std::make_unique<FakeProd>(world, ego, std::move(allowed));
    env.caps.prod = prod_override.get();
  }

  std::unique_ptr<Plan> make(std::string_view goal) { return makePlan(goal, env); }

  FakeWorld::Robot& me() { return world.robot(ego); }
  Vec2 pos() const { return world.robot(ego).pos; }
  const StructureDef& geometry(StructureKind k) const { return world.structure(k); }

  /// Ticks `plan` and advances the world, turn by turn, until the plan stops running, `stop`
  /// (checked after each turn) holds, or `max_turns` pass. Returns the last status.
  PlanStatus run(Plan& plan, int max_turns, const std::function<bool()>& stop = {}) {
    for (int i = 0; i < max_turns; ++i) {
      const PlanStatus s = plan.tick();
      if (s != PlanStatus::kRunning) {
        return s;
      }
      world.advance();
      ++turns_run;
      if (stop && stop()) {
        return PlanStatus::kRunning;
      }
    }
    return PlanStatus::kRunning;
  }

  FakeWorld world;
  std::uint32_t ego;
  FakeMovement movement;
  FakeLocation location;
  FakeSonar sonar;
  FakeBlobFinder blob_finder;
  FakeProd prod;
  std::unique_ptr<FakeProd> prod_override;
  FakeStructureStatus building;
  FakeStructureStatus b_tower;
  FakeStructureStatus c_tower;
  FakeClock clock;
  FakeKnowledge knowledge;
  EventLog events;
  core::Rng rng;
  PlanEnv env;
  int turns_run = 0;
};

/// A second robot in a Rig's world with its own capabilities and plan environment (sharing the
/// rig's knowledge and event log, with its own random stream).
class Teammate {
 public:
  Teammate(Rig& rig, Vec2 start, std::vector<BlockType> allowed, std::uint64_t seed)
      : id(rig.world.addRobot(start)),
        movement(rig.world, id),
        location(rig.world, id),
        sonar(rig.world, id),
        blob_finder(rig.world, id),
        prod(rig.world, id, std::move(allowed)),
        building(rig.world, StructureKind::Building),
        b_tower(rig.world, StructureKind::BTower),
        c_tower(rig.world, StructureKind::CTower),
        clock(rig.world),
        rng(seed) {
    env = rig.env;
    env.caps = {
        &movement, &location, &sonar, &blob_finder, &prod, &clock, {&building, &b_tower, &c_tower}};
    env.rng = &rng;
  }
  Teammate(const Teammate&) = delete;
  Teammate& operator=(const Teammate&) = delete;

  std::uint32_t id;
  FakeMovement movement;
  FakeLocation location;
  FakeSonar sonar;
  FakeBlobFinder blob_finder;
  FakeProd prod;
  FakeStructureStatus building;
  FakeStructureStatus b_tower;
  FakeStructureStatus c_tower;
  FakeClock clock;
  core::Rng rng;
  PlanEnv env;
};

/// Turns a delivery test may take; a delivery across the test arena takes fewer than 1000.
inline constexpr int kLongEnough = 4000;

/// Starts `goal` (a delivery plan) for `block`, reported at `reported`.
inline std::unique_ptr<Plan> startDeliver(Rig& rig, const std::string& goal, std::uint32_t block,
                                          Vec2 reported) {
  auto plan = rig.make(goal);
  if (!plan) {
    throw std::logic_error("no plan for " + goal);
  }
  plan->start(task(goal, blockParams(block, reported)));
  return plan;
}

}  // namespace collbing::plans::testing
