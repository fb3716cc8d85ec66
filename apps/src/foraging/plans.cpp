#include "plans.h"

#include <algorithm>
#include <cmath>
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
    const Vec2 to = sub(goal, point);
    const double d = norm(to);
    Vec2 v = d > 1e-9 ? scale(to, std::min(speed, d / env_.settings.turn_seconds) / d) : Vec2{};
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
/// of kind X nobody has identified yet. Achieved once its strip is swept (every strip swept, every
/// item has been in sight), or earlier once the team has found every item of kind X.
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
    drive_.reset();
  }
  PlanStatus tick() override {
    if (env_.knowledge->found(kind()) >= env_.knowledge->total(kind())) {
      env_.caps.movement->stop();
      return PlanStatus::kAchieved;
    }
    look();
    const Vec2 me = env_.caps.location->position();
    if (norm(sub(waypoints_[next_], me)) < 0.3) {
      if (++next_ == waypoints_.size()) {
        env_.caps.movement->stop();
        return PlanStatus::kAchieved;  // the strip is swept: what lies in it has been seen
      }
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
    const double half = 0.5 * env_.settings.block_size;
    for (const auto& r : env_.caps.sonar->scan()) {
      if (r.kind != physics::HitKind::Block) {
        continue;
      }
      // The item's centre lies about half a side behind the point the ray hit.
      const Vec2 dir{std::cos(r.angle), std::sin(r.angle)};
      const Vec2 centre = add(r.point, scale(dir, half));
      const auto seen = env_.caps.blob_finder->identify(centre, kind());
      if (seen && seen->newly_identified) {
        env_.events->raise(std::string("found") + eventName(kind()),
                           {{"object", std::to_string(seen->block.value)},
                            {"x", configio::formatNumber(centre.x)},
                            {"y", configio::formatNumber(centre.y)}});
      }
    }
  }

  const PlanEnv& env_;
  Driver drive_;
  std::vector<Vec2> waypoints_;
  std::size_t next_ = 0;
};

// -------------------------------------------------------------------------------------------
/// Carry-X(object, x, y): drives to the item, grips it with the prod (a weld joint), carries it
/// into its cell of the nest (cell object mod cells) and lets go. Unachievable when the robot's
/// prod cannot hold kind X, or after settings.give_up_turns turns without getting it there.
template <std::uint8_t K>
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
    drive_.reset();
  }
  PlanStatus tick() override {
    caps::Prod* prod = env_.caps.prod;
    const caps::StructureStatus* nest = env_.caps.zone(kNest);
    if (!valid_ || prod == nullptr || nest == nullptr || !prod->allows(physics::ObjectKind{K})) {
      return PlanStatus::kUnachievable;
    }
    if (++turns_ > env_.settings.give_up_turns) {
      halt();
      return PlanStatus::kUnachievable;
    }
    const Vec2 me = env_.caps.location->position();
    const auto held = prod->held();
    if (held && held->value != object_) {
      prod->drop();  // not ours
      return PlanStatus::kRunning;
    }
    if (!held) {
      phase_ = "fetch";
      relocate();
      // Stand almost touching the item (where the sonar put it; its estimate of the centre may
      // be off by a few cm), and try to grip it from close by every turn.
      const double stand = env_.settings.robot_radius + 0.5 * env_.settings.block_size + 0.02;
      const Vec2 from_item = sub(me, item_);
      const double d = norm(from_item);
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
      return PlanStatus::kAchieved;
    }
    const double speed =
        norm(sub(target, at)) < 1.0 ? env_.settings.dock_speed : env_.settings.cruise_speed;
    drive_.drive(at, target, speed, object_);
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
  /// Follows the item if the sonar sees it somewhere else (pushed by someone).
  void relocate() {
    if (env_.caps.sonar == nullptr) {
      return;
    }
    const double half = 0.5 * env_.settings.block_size;
    for (const auto& r : env_.caps.sonar->scan()) {
      if (r.kind == physics::HitKind::Block && r.id == object_) {
        const Vec2 dir{std::cos(r.angle), std::sin(r.angle)};
        item_ = add(r.point, scale(dir, half));
        return;
      }
    }
  }

  const PlanEnv& env_;
  Driver drive_;
  bool valid_ = false;
  std::uint32_t object_ = 0;
  Vec2 item_;
  int turns_ = 0;
  std::string_view phase_ = "fetch";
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
             &make<CarryPlan<0>>});
    reg.add({"Carry-ore", "grips the ore item (HeavyGripper) and carries it into the nest",
             itemAt(), &make<CarryPlan<1>>});
    return reg;
  }();
  return r;
}

}  // namespace collbing::app::foraging
