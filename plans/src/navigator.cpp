#include "navigator.h"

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

void Navigator::stop() {
  if (env_.caps.movement != nullptr) {
    env_.caps.movement->stop();
  }
}

double Navigator::drive(Vec2 target, double speed, bool avoid,
                        std::optional<std::uint32_t> ignore_block) {
  const auto& s = env_.settings;
  const Vec2 pos = env_.caps.location->position();
  const Vec2 to = target - pos;
  const double d = length(to);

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
    detour_dir_ = normalized(perpendicular(d > 1e-9 ? to : Vec2{1, 0})) * side;
  }
  Vec2 structure_push{0, 0};
  // Structures: stay clear of every row of cells (placed blocks must not be bumped), carrying
  // or not. The row is a segment of half-width cell_size / 2.
  const bool carrying = env_.caps.prod != nullptr && env_.caps.prod->held().has_value();
  std::vector<Vec2> walls_near;  // unit vectors pointing away from rows that are too close
  for (caps::StructureStatus* st : {env_.caps.building, env_.caps.b_tower, env_.caps.c_tower}) {
    if (st == nullptr || st->cellCount() == 0) {
      continue;
    }
    const Vec2 a = st->cellCentre(0);
    const Vec2 b = st->cellCentre(st->cellCount() - 1);
    const Vec2 ab = b - a;
    const double len2 = physics::dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(physics::dot(pos - a, ab) / len2, 0.0, 1.0) : 0.0;
    const Vec2 closest = a + ab * t;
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

  if (!avoid || env_.caps.sonar == nullptr || d < 1e-9) {
    env_.caps.movement->moveToward(target, speed);
    return d;
  }
  Vec2 heading = to * (1.0 / d);
  Vec2 push{0, 0};
  for (const auto& r : env_.caps.sonar->scan()) {
    if (r.kind == physics::HitKind::None) {
      continue;
    }
    if (ignore_block && r.kind == physics::HitKind::Block && r.id == *ignore_block) {
      continue;
    }
    const double gap = r.distance - s.robot_radius;
    if (gap >= s.avoid_radius) {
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
  const double sp = d < step ? d / s.turn_seconds : speed;
  env_.caps.movement->setVelocity(v * sp);
  return d;
}

}  // namespace collbing::plans::detail
