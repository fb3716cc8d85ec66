#include "collbing/plans/navigator.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace collbing::plans::detail {

namespace {
/// Travelling robots keep this far (m) from the rows of cells, beyond their own reach.
constexpr double kStructureClearance = 0.25;
}  // namespace

using physics::length;
using physics::normalized;
using physics::perpendicular;

Structures structures(const PlanCapabilities& caps) {
  Structures out;
  for (caps::StructureStatus* st : caps.zones) {
    if (st != nullptr && st->cellCount() > 0) {
      out.push_back(st);
    }
  }
  return out;
}

Vec2 closestOnRow(const caps::StructureStatus& row, Vec2 p) {
  const Vec2 a = row.cellCentre(0);
  const Vec2 ab = row.cellCentre(row.cellCount() - 1) - a;
  const double len2 = physics::dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(physics::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return a + ab * t;
}

Vec2 clampInto(Vec2 p, const physics::Rect& r, double margin) {
  return Vec2{std::clamp(p.x, r.min.x + margin, std::max(r.min.x + margin, r.max.x - margin)),
              std::clamp(p.y, r.min.y + margin, std::max(r.min.y + margin, r.max.y - margin))};
}

void Navigator::reset() {
  best_ = 1e18;
  since_best_ = 0;
  detour_left_ = 0;
  stalled_ = false;
}

namespace {

/// Whether the segment p->q meets the box |x| <= hx, |y| <= hy (Liang-Barsky clipping).
bool segmentMeetsBox(Vec2 p, Vec2 q, double hx, double hy) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = q - p;
  const double lims[4][2] = {{-d.x, p.x + hx}, {d.x, hx - p.x}, {-d.y, p.y + hy}, {d.y, hy - p.y}};
  for (const auto& l : lims) {
    const double pk = l[0], qk = l[1];
    if (pk == 0.0) {
      if (qk < 0.0) {
        return false;
      }
      continue;
    }
    const double t = qk / pk;
    if (pk < 0.0) {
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

bool insideBox(Vec2 p, double hx, double hy) {
  return std::abs(p.x) <= hx && std::abs(p.y) <= hy;
}

}  // namespace

Vec2 Navigator::route(Vec2 pos, Vec2 target) const {
  const auto& s = env_.settings;
  const bool carrying = env_.caps.prod != nullptr && env_.caps.prod->held().has_value();
  const double margin = s.robot_radius + (carrying ? s.block_size + 0.05 : 0.0) + 0.15;
  for (caps::StructureStatus* st : structures(env_.caps)) {
    const Vec2 a = st->cellCentre(0);
    const Vec2 b = st->cellCentre(st->cellCount() - 1);
    const Vec2 u = st->geometry().direction;
    const Vec2 n = perpendicular(u);
    const Vec2 c = (a + b) * 0.5;
    const double hx = length(b - a) * 0.5 + st->cellSize() * 0.5 + margin;
    const double hy = st->cellSize() * 0.5 + margin;
    const auto local = [&](Vec2 w) { return Vec2{physics::dot(w - c, u), physics::dot(w - c, n)}; };
    const Vec2 p = local(pos);
    const Vec2 q = local(target);
    if (insideBox(p, hx, hy) || insideBox(q, hx, hy) || !segmentMeetsBox(p, q, hx, hy)) {
      continue;
    }
    // Around a corner the robot can reach without crossing the row, and that it is not already
    // standing on; corners from which the target is in plain view win, then the shortest way.
    std::optional<Vec2> best;
    double best_len = 1e18;
    bool best_clear = false;
    for (double sx : {-1.0, 1.0}) {
      for (double sy : {-1.0, 1.0}) {
        const Vec2 k{sx * (hx + 0.1), sy * (hy + 0.1)};
        if (length(k - p) < 0.15 || segmentMeetsBox(p, k, hx, hy)) {
          continue;
        }
        const bool clear = !segmentMeetsBox(k, q, hx, hy);
        const double len = length(k - p) + length(q - k);
        if ((clear && !best_clear) || (clear == best_clear && len < best_len)) {
          best_len = len;
          best_clear = clear;
          best = k;
        }
      }
    }
    if (best) {
      return c + u * best->x + n * best->y;
    }
  }
  return target;
}

double Navigator::structureClearance(Vec2 p) const {
  double best = 1e18;
  for (caps::StructureStatus* st : structures(env_.caps)) {
    best = std::min(best, length(p - closestOnRow(*st, p)) - st->cellSize() * 0.5);
  }
  return best;
}

void Navigator::stop() {
  if (env_.caps.movement != nullptr) {
    env_.caps.movement->stop();
  }
}

double Navigator::drive(Vec2 target, double speed, bool avoid,
                        std::optional<std::uint32_t> ignore_block) {
  const auto& s = env_.settings;
  const Vec2 pos = env_.caps.location->position();
  const double d = length(target - pos);
  // While travelling, go around the rows of cells rather than through them.
  const Vec2 aim = avoid ? route(pos, target) : target;
  const Vec2 to = aim - pos;
  const double d_aim = length(to);

  // Progress: the best distance so far must shrink by 2 cm within stall_turns.
  if (d < best_ - 0.02) {
    best_ = d;
    since_best_ = 0;
    stalled_ = false;
  } else if (++since_best_ >= s.stall_turns) {
    stalled_ = true;
    since_best_ = 0;
    best_ = d;
  }
  // Detours only while travelling: a docking robot must never swerve into the rows.
  if (stalled_ && avoid && since_best_ == 0 && detour_left_ == 0) {
    detour_left_ = s.detour_turns;
    // Sideways, alternating by the robot's random stream so that two robots stuck on each other
    // part ways.
    const double side = env_.rng != nullptr && env_.rng->chance(0.5) ? 1.0 : -1.0;
    const Vec2 away = target - pos;
    detour_dir_ = normalized(perpendicular(length(away) > 1e-9 ? away : Vec2{1, 0})) * side;
  }
  Vec2 structure_push{0, 0};
  // Structures: stay clear of every row of cells (placed blocks must not be bumped), carrying
  // or not. The row is a segment of half-width cell_size / 2.
  const bool carrying = env_.caps.prod != nullptr && env_.caps.prod->held().has_value();
  std::vector<Vec2> walls_near;  // unit vectors pointing away from rows that are too close
  for (caps::StructureStatus* st : structures(env_.caps)) {
    const Vec2 closest = closestOnRow(*st, pos);
    const double reach_out = s.robot_radius + (carrying ? s.block_size + 0.05 : 0.0);
    const double gap = length(pos - closest) - st->cellSize() * 0.5 - reach_out;
    if (gap < kStructureClearance) {
      const double w = (kStructureClearance - std::max(gap, 0.0)) / kStructureClearance;
      structure_push = structure_push + normalized(pos - closest) * (2.0 * w);
      walls_near.push_back(normalized(pos - closest));
    }
  }
  // Never move toward a row that is already too close, whatever else pushes.
  const auto keepClear = [&](Vec2 v) {
    for (const Vec2& away : walls_near) {
      const double toward = physics::dot(v, away);
      if (toward < 0) {
        v = v - away * toward;
      }
    }
    return v;
  };
  if (detour_left_ > 0) {
    --detour_left_;
    env_.caps.movement->setVelocity(keepClear(detour_dir_) * s.cruise_speed);
    return d;
  }

  if (!avoid || env_.caps.sonar == nullptr || d_aim < 1e-9) {
    env_.caps.movement->moveToward(aim, speed);
    return d;
  }
  Vec2 heading = to * (1.0 / d_aim);
  Vec2 push{0, 0};
  // A carried block sticks out in front of the robot: on that side the robot reaches further.
  Vec2 held_dir{0, 0};
  double held_reach = 0.0;
  if (env_.caps.prod != nullptr) {
    if (const auto hb = env_.caps.prod->heldBlockPosition()) {
      const Vec2 off = *hb - pos;
      held_dir = normalized(off);
      held_reach = std::max(0.0, length(off) + s.block_size * 0.5 - s.robot_radius);
    }
  }
  for (const auto& r : env_.caps.sonar->scan()) {
    if (r.kind == physics::HitKind::None) {
      continue;
    }
    if (ignore_block && r.kind == physics::HitKind::Block && r.id == *ignore_block) {
      continue;
    }
    const Vec2 ray{std::cos(r.angle), std::sin(r.angle)};
    const double extra = held_reach * std::max(0.0, physics::dot(ray, held_dir));
    const double gap = r.distance - s.robot_radius - extra;
    // An obstacle beyond the target does not matter: the robot stops before it (a stand-off
    // point beside a wall is reachable).
    if (gap >= s.avoid_radius || r.distance > d_aim + s.robot_radius + extra) {
      continue;
    }
    const Vec2 away = normalized(pos - r.point);
    // Only obstacles ahead matter; the closer, the stronger.
    if (physics::dot(away, heading) > 0.3) {
      continue;
    }
    const double w = (s.avoid_radius - std::max(gap, 0.0)) / s.avoid_radius;
    push = push + away * w;
  }
  push = push + structure_push;
  Vec2 v = heading;
  if (length(push) > 1e-9) {
    // Slide along the obstacle: add the repulsion and a tangential part on the target's side.
    Vec2 tangent = perpendicular(push);
    if (physics::dot(tangent, heading) < 0) {
      tangent = tangent * -1.0;
    }
    v = normalized(heading + push * 1.5 + normalized(tangent) * std::min(1.0, length(push)));
  }
  v = keepClear(v);
  const double step = speed * s.turn_seconds;
  const double sp = d_aim < step ? d_aim / s.turn_seconds : speed;
  env_.caps.movement->setVelocity(v * sp);
  return d;
}

}  // namespace collbing::plans::detail
