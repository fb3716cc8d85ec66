// The plan a robot runs while it has no task (every application's robots: makeIdlePlan), and
// PlanStatus's names.
#include <cmath>
#include <vector>

#include "collbing/plans/navigator.h"
#include "collbing/plans/plan.h"

namespace collbing::plans {

std::string_view nameOf(PlanStatus s) {
  switch (s) {
    case PlanStatus::kRunning:
      return "running";
    case PlanStatus::kAchieved:
      return "achieved";
    case PlanStatus::kUnachievable:
      return "unachievable";
  }
  return "?";
}

namespace {

using detail::Navigator;
using physics::dist;
using physics::HitKind;
using physics::normalized;

/// What a robot does with no task: stay out of the way. Within kClearance of a structure's row
/// it moves away from it along the structure's approach normal, out of the delivery lanes and
/// the queues in front of them. It also gives way: while another robot's centre is closer than
/// kSpacing it steps away from it, so that idle robots do not stand shoulder to shoulder and
/// form a wall, and a robot coming through pushes them aside by its presence alone. Otherwise
/// it stands still.
class IdlePlan final : public Plan {
 public:
  explicit IdlePlan(const PlanEnv& env) : env_(env), nav_(env) {}
  void start(const core::Task&, const PlanArgs&) override { nav_.reset(); }
  PlanStatus tick() override {
    const Vec2 pos = env_.caps.location->position();
    for (caps::StructureStatus* st : detail::structures(env_.caps)) {
      const Vec2 closest = detail::closestOnRow(*st, pos);
      if (dist(pos, closest) < kClearance) {
        nav_.drive(freeSpotOutside(*st, closest), env_.settings.cruise_speed * 0.5, true);
        return PlanStatus::kRunning;
      }
    }
    Vec2 away{0, 0};
    if (env_.caps.sonar != nullptr) {
      for (const auto& r : env_.caps.sonar->scan()) {
        if (r.kind != HitKind::Robot) {
          continue;
        }
        const Vec2 dir{std::cos(r.angle), std::sin(r.angle)};
        const Vec2 other = r.point + dir * env_.settings.robot_radius;
        const double d = dist(pos, other);
        if (d < kSpacing && d > 1e-9) {
          away = away + (pos - other) * ((kSpacing - d) / d);
        }
      }
    }
    if (physics::length(away) > 0.05) {
      // Never back into a structure's clearance while giving way: when straight away leads
      // into it, slide along its edge instead (run r06 seed 4: an idle robot pressed against
      // the clearance by a constructor trying to pass stood still in its way for 3000 turns).
      const Vec2 dir = normalized(away);
      const Vec2 pos_dir =
          detail::clampInto(pos + dir * 0.5, env_.settings.arena, env_.settings.robot_radius + 0.3);
      std::vector<Vec2> tries{pos_dir};
      for (caps::StructureStatus* st : detail::structures(env_.caps)) {
        const Vec2 n = st->approachNormal();
        const Vec2 slide = dir - n * physics::dot(dir, n);
        if (physics::dot(dir, n) < 0.0 && physics::length(slide) > 0.2) {
          tries.push_back(detail::clampInto(pos + normalized(slide) * 0.5, env_.settings.arena,
                                            env_.settings.robot_radius + 0.3));
        }
      }
      for (const Vec2& to : tries) {
        if (nav_.structureClearance(to) >= kClearance - 0.3) {
          nav_.drive(to, env_.settings.cruise_speed * 0.5, true);
          return PlanStatus::kRunning;
        }
      }
    }
    nav_.stop();
    return PlanStatus::kRunning;
  }
  void halt() override { nav_.stop(); }
  core::Turn estimateRemaining() const override { return 0; }
  std::string_view phase() const override { return "idle"; }

 private:
  /// Where to wait out of `st`'s clearance: straight out from `closest`, or, when another robot
  /// stands there (a dead one, or one fetching a block there), kSpacing or twice that along the
  /// row, on this robot's side first. (Run r06 seed 4: an idle robot kept pressing towards the
  /// spot where a constructor stood to take a block beside a dead robot, and neither moved.)
  Vec2 freeSpotOutside(const caps::StructureStatus& st, Vec2 closest) const {
    const Vec2 out = closest + st.approachNormal() * (kClearance + 0.2);
    if (env_.caps.sonar == nullptr) {
      return out;
    }
    const Vec2 pos = env_.caps.location->position();
    const Vec2 along = st.geometry().direction;
    const double side = physics::dot(pos - closest, along) < 0.0 ? -1.0 : 1.0;
    const auto scan = env_.caps.sonar->scan();
    const auto taken = [&](Vec2 p) {
      for (const auto& r : scan) {
        if (r.kind == HitKind::Robot) {
          const Vec2 dir{std::cos(r.angle), std::sin(r.angle)};
          if (dist(r.point + dir * env_.settings.robot_radius, p) < kSpacing * 0.5) {
            return true;
          }
        }
      }
      return false;
    };
    for (const double k : {0.0, side, -side, 2.0 * side, -2.0 * side}) {
      const Vec2 p = detail::clampInto(out + along * (k * kSpacing), env_.settings.arena,
                                       env_.settings.robot_radius + 0.3);
      if (!taken(p)) {
        return p;
      }
    }
    return out;
  }

  /// Idle robots keep this far (m) from every row of cells: beyond the staging points (1.3 m),
  /// the queue in front of them (2.8 m) and the backing-off robots (2.4 m).
  static constexpr double kClearance = 4.0;
  /// Idle robots keep their centres this far (m) from other robots: a gap wide enough for a
  /// robot carrying a block to pass between two of them.
  static constexpr double kSpacing = 1.6;
  const PlanEnv& env_;
  Navigator nav_;
};

}  // namespace

std::unique_ptr<Plan> makeIdlePlan(const PlanEnv& env) {
  return std::make_unique<IdlePlan>(env);
}

}  // namespace collbing::plans
