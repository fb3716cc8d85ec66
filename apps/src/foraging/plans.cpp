#include "plans.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "collbing/configio/numbers.h"

namespace collbing::app::foraging {

namespace {

using core::Vec2;
using plans::Plan;
using plans::PlanArgs;
using plans::PlanEnv;
using plans::PlanStatus;

Vec2 add(Vec2 a, Vec2 b) {
  return {a.x + b.x, a.y + b.y};
}
Vec2 sub(Vec2 a, Vec2 b) {
  return {a.x - b.x, a.y - b.y};
}
Vec2 scale(Vec2 a, double k) {
  return {a.x * k, a.y * k};
}
double norm(Vec2 a) {
  return std::hypot(a.x, a.y);
}

/// Drives toward a goal point with a repulsion from what the sonar sees closer than
/// settings.avoid_radius (robots, walls, items other than `ignore`), and a short random detour
/// when the robot has not moved for settings.stall_turns.
class Driver {
 public:
  explicit Driver(const PlanEnv& env) : env_(env) {}
  void reset() {
    stuck_turns_ = 0;
    detour_ = 0;
  }
  /// One turn of driving so that `point` (the robot, or the item it holds) goes toward `goal`.
  /// Returns the distance left.
  double drive(Vec2 point, Vec2 goal, double speed, std::optional<std::uint32_t> ignore = {}) {
    const Vec2 me = env_.caps.location->position();
    const double d = norm(sub(goal, point));
    const Vec2 to = sub(aroundNest(point, goal), point);
    const double n_to = norm(to);
    Vec2 v =
        n_to > 1e-9 ? scale(to, std::min(speed, d / env_.settings.turn_seconds) / n_to) : Vec2{};
    if (env_.caps.sonar != nullptr) {
      const double reach = env_.settings.robot_radius + env_.settings.avoid_radius;
      for (const auto& r : env_.caps.sonar->scan()) {
        if (r.kind == physics::HitKind::None || r.distance > reach) {
          continue;
        }
        if (r.kind == physics::HitKind::Block && ignore && r.id == *ignore) {
          continue;
        }
        // Take away the part of the velocity toward the obstacle (all of it at contact), so
        // that the robot slides past it instead of pushing it, and add a small push away.
        const Vec2 toward = sub(r.point, me);
        const double n = norm(toward);
        if (n > 1e-9) {
          const Vec2 u = scale(toward, 1.0 / n);
          const double w =
              std::clamp((reach - r.distance) / (reach - env_.settings.robot_radius), 0.0, 1.0);
          const double along = v.x * u.x + v.y * u.y;
          if (along > 0.0) {
            v = sub(v, scale(u, along * w));
          }
          v = sub(v, scale(u, 0.2 * speed * w));
        }
      }
    }
    if (norm(sub(me, last_)) < 0.02 && d > 0.1) {
      ++stuck_turns_;
    } else {
      stuck_turns_ = 0;
    }
    last_ = me;
    if (stuck_turns_ >= env_.settings.stall_turns) {
      stuck_turns_ = 0;
      detour_ = env_.settings.detour_turns;
      const double a = env_.rng->uniform(0.0, 2.0 * 3.141592653589793);
      detour_dir_ = {std::cos(a), std::sin(a)};
    }
    if (detour_ > 0) {
      --detour_;
      v = scale(detour_dir_, speed);
    }
    env_.caps.movement->setVelocity(v);
    return d;
  }

 private:
  /// Where to head for so as to go round the nest instead of through it: when the straight way
  /// from `from` to `goal` crosses the nest's cells (widened by the robot's radius and a
  /// margin, so that a robot passing by does not shove a delivered item out) and neither end
  /// lies among them, a point beside the nearer end of the row; `goal` otherwise.
  Vec2 aroundNest(Vec2 from, Vec2 goal) const {
    if (env_.caps.zones.empty() || env_.caps.zones[0] == nullptr) {
      return goal;
    }
    const physics::StructureDef& g = env_.caps.zones[0]->geometry();
    const double margin = env_.settings.robot_radius + 0.1;
    const double u0 = -0.5 * g.cell_size - margin;
    const double u1 = (g.cell_count - 0.5) * g.cell_size + margin;
    const double hw = 0.5 * g.cell_size + margin;
    auto local = [&](Vec2 p) {
      const Vec2 r = sub(p, g.origin);
      return Vec2{r.x * g.direction.x + r.y * g.direction.y,
                  r.x * g.approach_normal.x + r.y * g.approach_normal.y};
    };
    auto inside = [&](Vec2 q) { return q.x > u0 && q.x < u1 && q.y > -hw && q.y < hw; };
    const Vec2 a = local(from), b = local(goal);
    if (inside(a) || inside(b) || !crosses(a, b, u0, u1, hw)) {
      return goal;
    }
    const double out = 0.15;  // waypoints this far outside the widened row clear its corners
    Vec2 w;
    if (a.x >= u0 && a.x <= u1) {
      // Beside the row: to the end that makes the shorter way, on this side.
      const bool low =
          std::abs(a.x - u0) + std::abs(b.x - u0) <= std::abs(a.x - u1) + std::abs(b.x - u1);
      w = {low ? u0 - out : u1 + out, a.y < 0.0 ? -(hw + out) : hw + out};
    } else {
      // Past an end: round the corner to the goal's side.
      w = {a.x < u0 ? u0 - out : u1 + out, b.y < 0.0 ? -(hw + out) : hw + out};
    }
    return add(add(g.origin, scale(g.direction, w.x)), scale(g.approach_normal, w.y));
  }
  /// Whether the segment a-b (row coordinates) passes through the box u0..u1 x -hw..hw.
  static bool crosses(Vec2 a, Vec2 b, double u0, double u1, double hw) {
    double t0 = 0.0, t1 = 1.0;
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {a.x - u0, u1 - a.x, a.y + hw, hw - a.y};
    for (int i = 0; i < 4; ++i) {
      if (std::abs(p[i]) < 1e-12) {
        if (q[i] < 0.0) {
          return false;
        }
        continue;
      }
      const double t = q[i] / p[i];
      if (p[i] < 0.0) {
        t0 = std::max(t0, t);
      } else {
        t1 = std::min(t1, t);
      }
      if (t0 > t1) {
        return false;
      }
    }
    return true;
  }

  const PlanEnv& env_;
  Vec2 last_{-1e9, -1e9};
  int stuck_turns_ = 0;
  int detour_ = 0;
  Vec2 detour_dir_;
};

// -------------------------------------------------------------------------------------------
/// Survey (every robot executes it): raises loadFood(n) and loadOre(n) once per item of each
/// kind, creating one Find goal per item, then is achieved.
class SurveyPlan final : public Plan {
 public:
  explicit SurveyPlan(const PlanEnv& env) : env_(env) {}
  void start(const core::Task&, const PlanArgs&) override { done_ = false; }
  PlanStatus tick() override {
    if (!done_) {
      for (const physics::ObjectKind k : {kFood, kOre}) {
        for (int n = 1; n <= env_.knowledge->total(k); ++n) {
          env_.events->raise(std::string("load") + eventName(k), {{"n", std::to_string(n)}});
        }
      }
      done_ = true;
    }
    return PlanStatus::kAchieved;
  }
  void halt() override {}
  core::Turn estimateRemaining() const override { return 0; }
  std::string_view phase() const override { return "survey"; }

 private:
  const PlanEnv& env_;
  bool done_ = false;
};

// -------------------------------------------------------------------------------------------
/// Find-X(n): sweeps strip n of N of the search area (N the items of kind X) in lanes, looks at
/// every item its sonar sees with the blob finder, and raises foundX(object, x, y) for an item
/// of kind X nobody has identified yet. An item of kind X someone identified before but that no
/// Carry goal this robot knows of is about (MissionKnowledge::covered) was reported by a robot
/// that failed at once, or the report was lost: still uncovered kReportAgainTurns after this
/// plan first saw it, it is reported again, where it was last seen. Achieved once its strip is
/// swept (every strip swept, every item has been in sight) and no such report is pending, or
/// earlier once the team has found every item of kind X.
template <std::uint8_t K>
class FindPlan final : public Plan {
 public:
  explicit FindPlan(const PlanEnv& env) : env_(env), drive_(env) {}
  void start(const core::Task&, const PlanArgs& args) override {
    const int total = std::max(1, env_.knowledge->total(kind()));
    const int n = std::clamp(static_cast<int>(args.integer("n").value_or(1)), 1, total);
    const physics::Rect& a = env_.settings.search_area;
    const double w = a.width() / total;
    const double x0 = a.min.x + w * (n - 1), x1 = x0 + w;
    const double lane = 3.0;
    waypoints_.clear();
    bool up = true;
    for (double x = x0 + std::min(lane, w) / 2; x < x1 + 1e-9; x += lane, up = !up) {
      const double y_low = a.min.y + 0.75, y_high = a.max.y - 0.75;
      waypoints_.push_back({x, up ? y_low : y_high});
      waypoints_.push_back({x, up ? y_high : y_low});
    }
    next_ = 0;
    unreported_.clear();
    drive_.reset();
  }
  PlanStatus tick() override {
    if (env_.knowledge->found(kind()) >= env_.knowledge->total(kind())) {
      env_.caps.movement->stop();
      return PlanStatus::kAchieved;
    }
    look();
    const Vec2 me = env_.caps.location->position();
    if (next_ < waypoints_.size() && norm(sub(waypoints_[next_], me)) < 0.3) {
      ++next_;
    }
    if (next_ == waypoints_.size()) {
      // The strip is swept: what lies in it has been seen. An item waiting to be reported
      // again keeps the plan (standing still) until it is reported or heard of.
      env_.caps.movement->stop();
      return unreported_.empty() ? PlanStatus::kAchieved : PlanStatus::kRunning;
    }
    drive_.drive(me, waypoints_[next_], env_.settings.cruise_speed);
    return PlanStatus::kRunning;
  }
  void halt() override { env_.caps.movement->stop(); }
  core::Turn estimateRemaining() const override {
    return static_cast<core::Turn>(10 * (waypoints_.size() - next_) * 10);
  }
  std::string_view phase() const override { return "search"; }

 private:
  static constexpr physics::ObjectKind kind() { return physics::ObjectKind{K}; }
  void look() {
    if (env_.caps.sonar == nullptr || env_.caps.blob_finder == nullptr) {
      return;
    }
    const core::Turn now = env_.caps.clock != nullptr ? env_.caps.clock->turns() : 0;
    const double half = 0.5 * env_.settings.block_size;
    for (const auto& r : env_.caps.sonar->scan()) {
      if (r.kind != physics::HitKind::Block) {
        continue;
      }
      // The item's centre lies about half a side behind the point the ray hit.
      const Vec2 dir{std::cos(r.angle), std::sin(r.angle)};
      const Vec2 centre = add(r.point, scale(dir, half));
      const auto seen = env_.caps.blob_finder->identify(centre, kind());
      if (!seen || seen->type != kind()) {
        continue;
      }
      if (seen->newly_identified) {
        report(seen->block.value, centre);
      } else if (!env_.knowledge->covered(kind(), seen->block)) {
        // Identified before, and no Carry goal this robot knows of is about it: watched.
        const auto [it, fresh] = unreported_.try_emplace(seen->block.value, Sighting{centre, now});
        it->second.at = centre;
      }
    }
    for (auto it = unreported_.begin(); it != unreported_.end();) {
      if (env_.knowledge->covered(kind(), caps::BlockId{it->first})) {
        it = unreported_.erase(it);
      } else if (now - it->second.since >= kReportAgainTurns) {
        report(it->first, it->second.at);
        it = unreported_.erase(it);
      } else {
        ++it;
      }
    }
  }
  void report(std::uint32_t object, Vec2 at) {
    env_.events->raise(std::string("found") + eventName(kind()),
                       {{"object", std::to_string(object)},
                        {"x", configio::formatNumber(at.x)},
                        {"y", configio::formatNumber(at.y)}});
  }
  struct Sighting {
    Vec2 at;           ///< Where it was last seen.
    core::Turn since;  ///< When this plan first saw it uncovered.
  };
  /// Turns an item identified before stays uncovered, as far as this robot heard, before it
  /// reports it again: long enough for a Carry goal raised elsewhere to reach it through a lossy
  /// radio, short enough for a strip's sweep.
  static constexpr core::Turn kReportAgainTurns = 200;

  const PlanEnv& env_;
  Driver drive_;
  std::vector<Vec2> waypoints_;
  std::size_t next_ = 0;
  std::map<std::uint32_t, Sighting> unreported_;  ///< Identified before, uncovered: watched.
};

// -------------------------------------------------------------------------------------------
/// Carry-X(object, x, y): drives to the item, grips it with the prod (a weld joint), carries it
/// into its cell of the nest (cell object mod cells) and lets go. Unachievable when the robot's
/// prod cannot hold kind X, or after settings.give_up_turns turns without getting it there.
/// kOrePhase: the plan runs once Collect-food is achieved (Carry-ore, Return-food), so a food
/// item found out of the nest is carried back by a Return-food goal (strayFood) instead of a
/// Carry-food one.
template <std::uint8_t K, bool kOrePhase>
class CarryPlan final : public Plan {
 public:
  explicit CarryPlan(const PlanEnv& env) : env_(env), drive_(env) {}
  void start(const core::Task&, const PlanArgs& args) override {
    const auto object = args.integer("object");
    const auto x = args.number("x");
    const auto y = args.number("y");
    valid_ = object && x && y;
    object_ = valid_ ? static_cast<std::uint32_t>(*object) : 0;
    item_ = valid_ ? Vec2{*x, *y} : Vec2{};
    turns_ = 0;
    phase_ = "fetch";
    released_ = false;
    patrol_turns_ = 0;
    lined_up_ = false;
    unseen_turns_ = 0;
    searching_ = false;
    search_turns_ = 0;
    waypoint_turns_ = 0;
    leave_turns_ = 0;
    patrol_.clear();
    reported_.clear();
    drive_.reset();
  }
  PlanStatus tick() override {
    caps::Prod* prod = env_.caps.prod;
    const caps::StructureStatus* nest = env_.caps.zone(kNest);
    if (!valid_ || prod == nullptr || nest == nullptr || !prod->allows(physics::ObjectKind{K})) {
      return PlanStatus::kUnachievable;
    }
    const Vec2 me = env_.caps.location->position();
    lookForMisplaced(*nest);
    if (released_) {
      // Delivered: backing out and checking the nest never make the goal unachievable.
      return afterRelease(*nest, me);
    }
    // The give-up clock stops while the plan looks for its item (that search is bounded by
    // kSearchTurns of its own).
    if (!searching_ && ++turns_ > env_.settings.give_up_turns) {
      halt();
      return PlanStatus::kUnachievable;
    }
    const auto held = prod->held();
    if (!held && inNest(*nest)) {
      // Already there (delivered by a robot whose goal was taken from it after it let go, or
      // by this robot before a cancellation): nothing left to do.
      env_.caps.movement->stop();
      return PlanStatus::kAchieved;
    }
    if (held && held->value != object_) {
      prod->drop();  // not ours
      return PlanStatus::kRunning;
    }
    if (!held) {
      phase_ = "fetch";
      const bool seen = relocate();
      // Stand almost touching the item (where the sonar put it; its estimate of the centre may
      // be off by a few cm), and try to grip it from close by every turn.
      const double stand = env_.settings.robot_radius + 0.5 * env_.settings.block_size + 0.02;
      const Vec2 from_item = sub(me, item_);
      const double d = norm(from_item);
      // Not where it was seen: shoved away by someone. Look for it by sonar (searchRoute: round
      // where it was last seen, along the nest's open side, then over the arena); once the sonar
      // sees it again, fetch it from there. A search that ends (or runs kSearchTurns in all)
      // without finding it makes the goal unachievable, so that it is auctioned again.
      unseen_turns_ = seen || d > stand + 0.6 ? 0 : unseen_turns_ + 1;
      if (searching_ && seen) {
        searching_ = false;
        patrol_.clear();
        drive_.reset();
      }
      if (!searching_ && unseen_turns_ > kUnseenTurns) {
        searching_ = true;
        patrol_ = searchRoute(*nest, me);
        waypoint_turns_ = 0;
        drive_.reset();
      }
      if (searching_) {
        phase_ = "look";
        while (!patrol_.empty() &&
               (norm(sub(patrol_.front(), me)) < 0.3 || waypoint_turns_ > kWaypointTurns)) {
          patrol_.erase(patrol_.begin());
          waypoint_turns_ = 0;
        }
        if (patrol_.empty() || ++search_turns_ > kSearchTurns) {
          halt();
          return PlanStatus::kUnachievable;
        }
        ++waypoint_turns_;
        drive_.drive(me, patrol_.front(), env_.settings.cruise_speed);
        return PlanStatus::kRunning;
      }
      if (d < stand + 0.4 && prod->grabAt(item_)) {
        drive_.reset();
        return PlanStatus::kRunning;
      }
      const Vec2 spot = d > 1e-9 ? add(item_, scale(from_item, stand / d)) : item_;
      const double speed = d < stand + 1.0 ? env_.settings.dock_speed : env_.settings.cruise_speed;
      drive_.drive(me, spot, speed, object_);
      return PlanStatus::kRunning;
    }
    phase_ = "carry";
    const Vec2 at = prod->heldBlockPosition().value_or(me);
    const int cell = static_cast<int>(object_ % static_cast<std::uint32_t>(nest->cellCount()));
    const Vec2 target = nest->cellCentre(cell);
    if (nest->geometry().cellOf(at) && norm(sub(target, at)) < 0.3) {
      env_.caps.movement->stop();
      prod->drop();
      released_ = true;
      phase_ = "leave";
      drive_.reset();
      return PlanStatus::kRunning;
    }
    // Into the cell straight along the approach normal, from a point in front of it: an item
    // carried in at a slant would sweep the neighbouring cells' items out of the nest.
    const physics::StructureDef& g = nest->geometry();
    const double u_cell = cell * g.cell_size;
    const Vec2 a = rowCoordinates(g, at);
    const double front = 0.5 * g.cell_size + env_.settings.block_size + 0.15;
    const double off_lane = std::abs(a.x - u_cell);
    lined_up_ = a.y > 0.0 && a.y < front + 0.5 && off_lane < (lined_up_ ? 0.45 : 0.2);
    const Vec2 goal = lined_up_ ? target : fromRow(g, u_cell, front);
    const double speed =
        norm(sub(target, at)) < 1.0 ? env_.settings.dock_speed : env_.settings.cruise_speed;
    drive_.drive(at, goal, speed, object_);
    return PlanStatus::kRunning;
  }
  void halt() override {
    env_.caps.movement->stop();
    if (env_.caps.prod != nullptr && env_.caps.prod->held()) {
      env_.caps.prod->drop();
    }
  }
  core::Turn estimateRemaining() const override { return 300; }
  std::string_view phase() const override { return phase_; }
  std::optional<Vec2> objectPosition(Vec2 robot) const override {
    if (env_.caps.prod != nullptr && env_.caps.prod->held()) {
      return robot;
    }
    return item_;
  }

 private:
  /// Row coordinates of `p`: along the nest's row from cell 0's centre, and out of it along
  /// the approach normal.
  static Vec2 rowCoordinates(const physics::StructureDef& g, Vec2 p) {
    const Vec2 r = sub(p, g.origin);
    return {r.x * g.direction.x + r.y * g.direction.y,
            r.x * g.approach_normal.x + r.y * g.approach_normal.y};
  }
  static Vec2 fromRow(const physics::StructureDef& g, double u, double w) {
    return add(add(g.origin, scale(g.direction, u)), scale(g.approach_normal, w));
  }
  /// After letting go: back out of the nest along its approach normal (so that turning away
  /// does not sweep the item out), then, when the nest holds fewer of the items this robot
  /// believes delivered than it should, drive once along the nest's open side looking for
  /// them (lookForMisplaced), and only then report the goal achieved. The check runs before the
  /// goal is achieved because once the last Carry goal is, the robots' goal model is achieved
  /// and no new goal can be made.
  PlanStatus afterRelease(const caps::StructureStatus& nest, Vec2 me) {
    const physics::StructureDef& g = nest.geometry();
    const double front = 0.5 * g.cell_size + env_.settings.robot_radius + kFrontClearance;
    const Vec2 at = rowCoordinates(g, me);
    if (phase_ == "leave") {
      if (at.y < front - 0.05 && ++leave_turns_ < kLeaveTurns) {
        drive_.drive(me, fromRow(g, at.x, front), env_.settings.dock_speed);
        return PlanStatus::kRunning;
      }
      if (missingFromNest(nest).empty()) {
        env_.caps.movement->stop();
        return PlanStatus::kAchieved;
      }
      patrol_ = frontPass(nest, me);
      phase_ = "patrol";
      drive_.reset();
    }
    while (!patrol_.empty() && norm(sub(patrol_.front(), me)) < 0.3) {
      patrol_.erase(patrol_.begin());
    }
    if (patrol_.empty() || ++patrol_turns_ > kPatrolTurns) {
      env_.caps.movement->stop();
      return PlanStatus::kAchieved;
    }
    drive_.drive(me, patrol_.front(), env_.settings.cruise_speed);
    return PlanStatus::kRunning;
  }
  /// A pass along the nest's open side, kFrontClearance from its edge: first to the end nearer
  /// to `me`, then to the other.
  std::vector<Vec2> frontPass(const caps::StructureStatus& nest, Vec2 me) const {
    const physics::StructureDef& g = nest.geometry();
    const double front = 0.5 * g.cell_size + env_.settings.robot_radius + kFrontClearance;
    const double u_end = (g.cell_count - 1) * g.cell_size;
    const bool low_first = rowCoordinates(g, me).x < 0.5 * u_end;
    return {fromRow(g, low_first ? 0.0 : u_end, front), fromRow(g, low_first ? u_end : 0.0, front)};
  }
  /// Where to look for an item that is not where it was seen (item_; the robot stood there, so
  /// its sonar has seen 3 m round it), in order: a pass along the nest's open side (where the
  /// traffic shoves items, and where a carrier whose goal was taken from it on the way let go;
  /// first because DEMiR-CF under heavy loss often cancels a Carry within a hundred turns), a
  /// ring 4 m round the place (everything within 7 m of it), then lanes 5 m apart over the
  /// arena, from its side nearer to the robot by then. Points are kept kWallClearance
  /// inside the arena; points in or next to the nest are left out (driving there would shove the
  /// delivered items).
  std::vector<Vec2> searchRoute(const caps::StructureStatus& nest, Vec2 me) const {
    const physics::StructureDef& g = nest.geometry();
    const physics::Rect& a = env_.settings.arena;
    const double m = kWallClearance;
    const auto clampIn = [&](Vec2 p) {
      return Vec2{std::clamp(p.x, a.min.x + m, std::max(a.min.x + m, a.max.x - m)),
                  std::clamp(p.y, a.min.y + m, std::max(a.min.y + m, a.max.y - m))};
    };
    const double clear = 0.5 * g.cell_size + env_.settings.robot_radius + 0.1;
    const auto nearNest = [&](Vec2 p) {
      const Vec2 r = rowCoordinates(g, p);
      return r.x > -0.5 * g.cell_size - clear && r.x < (g.cell_count - 0.5) * g.cell_size + clear &&
             std::abs(r.y) < clear;
    };
    std::vector<Vec2> route;
    const auto add_point = [&](Vec2 p) {
      p = clampIn(p);
      if (!nearNest(p)) {
        route.push_back(p);
      }
    };
    for (const Vec2 p : frontPass(nest, me)) {
      add_point(p);
    }
    const Vec2 away = sub(route.empty() ? me : route.back(), item_);
    const double start = norm(away) > 1e-9 ? std::atan2(away.y, away.x) : 0.0;
    const auto ring = [&](double radius, int points) {
      for (int i = 0; i <= points; ++i) {
        const double t = start + 2.0 * 3.141592653589793 * i / points;
        add_point(add(item_, {radius * std::cos(t), radius * std::sin(t)}));
      }
    };
    ring(4.0, 10);
    const double x0 = a.min.x + m, x1 = std::max(x0, a.max.x - m);
    const double y0 = a.min.y + m, y1 = std::max(y0, a.max.y - m);
    const int lanes = 1 + static_cast<int>(std::ceil((x1 - x0) / kLaneSpacing));
    const Vec2 last = route.empty() ? me : route.back();
    const bool from_left = std::abs(last.x - x0) <= std::abs(last.x - x1);
    bool up = std::abs(last.y - y0) <= std::abs(last.y - y1);
    for (int i = 0; i < lanes; ++i, up = !up) {
      const double f = lanes > 1 ? static_cast<double>(i) / (lanes - 1) : 0.5;
      const double x = from_left ? x0 + f * (x1 - x0) : x1 - f * (x1 - x0);
      add_point({x, up ? y0 : y1});
      add_point({x, up ? y1 : y0});
    }
    return route;
  }
  /// The event that makes a goal to carry an item of `kind` back into the nest, or null when
  /// this plan's goal has none (food while food is carried: misplacedFood; once ore is:
  /// misplacedOre, or strayFood for food).
  static const char* carryBackEvent(physics::ObjectKind kind) {
    if (kind == kFood) {
      return kOrePhase ? "strayFood" : "misplacedFood";
    }
    return kOrePhase && kind == kOre ? "misplacedOre" : nullptr;
  }
  /// Whether the nest status shows the item in a cell.
  bool inNest(const caps::StructureStatus& nest) const {
    for (const auto& cell : nest.occupancy()) {
      if (cell && cell->block.value == object_) {
        return true;
      }
    }
    return false;
  }
  /// Items this robot believes delivered, of a kind it can have carried back, that the nest
  /// status shows in no cell.
  std::vector<ForagingKnowledge::Item> missingFromNest(const caps::StructureStatus& nest) const {
    const auto* knowledge = dynamic_cast<const ForagingKnowledge*>(env_.knowledge);
    if (knowledge == nullptr) {
      return {};
    }
    std::vector<std::uint32_t> in;
    for (const auto& cell : nest.occupancy()) {
      if (cell) {
        in.push_back(cell->block.value);
      }
    }
    std::vector<ForagingKnowledge::Item> out;
    for (const ForagingKnowledge::Item& item : knowledge->delivered()) {
      if (carryBackEvent(item.kind) != nullptr &&
          std::find(in.begin(), in.end(), item.object) == in.end()) {
        out.push_back(item);
      }
    }
    return out;
  }
  /// Raises carryBackEvent(kind)(object, x, y) (a new goal to carry it back) for every item the
  /// sonar shows outside the nest that this robot believes delivered, once per plan run and
  /// time out of the nest: shoved out of the nest by a robot passing by, it would otherwise
  /// never be carried back.
  void lookForMisplaced(const caps::StructureStatus& nest) {
    const auto* knowledge = dynamic_cast<const ForagingKnowledge*>(env_.knowledge);
    if (env_.caps.sonar == nullptr || knowledge == nullptr) {
      return;
    }
    // An item reported before that the nest status shows in a cell again was carried back:
    // shoved out once more, it is reported again.
    if (!reported_.empty()) {
      for (const auto& cell : nest.occupancy()) {
        if (cell) {
          std::erase(reported_, cell->block.value);
        }
      }
    }
    const double half = 0.5 * env_.settings.block_size;
    std::optional<std::vector<ForagingKnowledge::Item>> delivered;
    for (const auto& r : env_.caps.sonar->scan()) {
      if (r.kind != physics::HitKind::Block || r.id == object_ ||
          std::find(reported_.begin(), reported_.end(), r.id) != reported_.end()) {
        continue;
      }
      const Vec2 dir{std::cos(r.angle), std::sin(r.angle)};
      const Vec2 centre = add(r.point, scale(dir, half));
      if (nest.geometry().cellOf(centre)) {
        continue;
      }
      if (!delivered) {
        delivered = knowledge->delivered();
      }
      const auto it =
          std::find_if(delivered->begin(), delivered->end(),
                       [&](const ForagingKnowledge::Item& i) { return i.object == r.id; });
      const char* event = it == delivered->end() ? nullptr : carryBackEvent(it->kind);
      if (event == nullptr) {
        continue;
      }
      reported_.push_back(r.id);
      env_.events->raise(event, {{"object", std::to_string(r.id)},
                                 {"x", configio::formatNumber(centre.x)},
                                 {"y", configio::formatNumber(centre.y)}});
    }
  }

  /// Follows the item if the sonar sees it somewhere else (pushed by someone).
  /// Returns whether it saw the item this turn.
  bool relocate() {
    if (env_.caps.sonar == nullptr) {
      return false;
    }
    const double half = 0.5 * env_.settings.block_size;
    for (const auto& r : env_.caps.sonar->scan()) {
      if (r.kind == physics::HitKind::Block && r.id == object_) {
        const Vec2 dir{std::cos(r.angle), std::sin(r.angle)};
        item_ = add(r.point, scale(dir, half));
        return true;
      }
    }
    return false;
  }

  const PlanEnv& env_;
  Driver drive_;
  bool valid_ = false;
  std::uint32_t object_ = 0;
  Vec2 item_;
  int turns_ = 0;
  std::string_view phase_ = "fetch";
  bool released_ = false;  ///< Let go in its cell: leaving, maybe patrolling.
  bool lined_up_ = false;  ///< The held item is in front of its cell: straight in.
  int leave_turns_ = 0;
  std::vector<Vec2> patrol_;
  /// Items this run raised misplacedX for since the nest status last showed them in a cell.
  std::vector<std::uint32_t> reported_;
  /// Distance kept from the nest's open edge by a robot leaving or patrolling it, m.
  static constexpr double kFrontClearance = 0.6;
  static constexpr int kLeaveTurns = 40;
  /// The pass along the nest after a delivery ends after this many turns (blocked by a crowd
  /// or a failed robot): the item is delivered either way.
  static constexpr int kPatrolTurns = 400;
  int patrol_turns_ = 0;
  /// Turns next to where the item should be without the sonar seeing it before looking for it.
  static constexpr int kUnseenTurns = 20;
  int unseen_turns_ = 0;
  bool searching_ = false;  ///< The item was not where it was seen: looking for it.
  /// A search for the item ends unsuccessfully after this many turns in all (one run of
  /// searchRoute in the default arena takes about 1,500).
  static constexpr int kSearchTurns = 2500;
  /// A search point not reached in this many turns (blocked) is passed over.
  static constexpr int kWaypointTurns = 250;
  static constexpr double kWallClearance = 1.0;  ///< Search points keep this far from walls, m.
  static constexpr double kLaneSpacing = 5.0;    ///< The sonar reaches 3 m to either side.
  int search_turns_ = 0;
  int waypoint_turns_ = 0;
};

template <class P>
std::unique_ptr<Plan> make(const PlanEnv& env) {
  return std::make_unique<P>(env);
}

std::vector<plans::ParamDecl> itemAt() {
  return {{"object", plans::ParamType::kInteger, true, "the item's id"},
          {"x", plans::ParamType::kNumber, true, "where the item was seen, m"},
          {"y", plans::ParamType::kNumber, true, "where the item was seen, m"}};
}
std::vector<plans::ParamDecl> strip() {
  return {{"n", plans::ParamType::kInteger, false, "which item of its kind, 1.., picks the strip"}};
}

}  // namespace

const char* eventName(physics::ObjectKind kind) {
  return kind == kOre ? "Ore" : "Food";
}

const plans::PlanRegistry& planRegistry() {
  static const plans::PlanRegistry r = [] {
    plans::PlanRegistry reg;
    reg.add(
        {"Survey", "raises loadFood/loadOre(n) once per item of each kind", {}, &make<SurveyPlan>});
    reg.add({"Find-food", "sweeps its strip of the search area, raises foundFood", strip(),
             &make<FindPlan<0>>});
    reg.add({"Find-ore", "sweeps its strip of the search area, raises foundOre", strip(),
             &make<FindPlan<1>>});
    reg.add({"Carry-food", "grips the food item and carries it into the nest", itemAt(),
             &make<CarryPlan<0, false>>});
    reg.add({"Carry-ore", "grips the ore item (HeavyGripper) and carries it into the nest",
             itemAt(), &make<CarryPlan<1, true>>});
    reg.add({"Return-food",
             "carries a food item found out of the nest after Collect-food back into it", itemAt(),
             &make<CarryPlan<0, true>>});
    return reg;
  }();
  return r;
}

}  // namespace collbing::app::foraging
