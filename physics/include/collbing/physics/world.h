// The Box2D simulation of one scenario. Box2D stays behind a pimpl: nothing in this header
// needs it, and no Box2D pointer ever leaves the World. Everything is addressed by id.
//
// Units are MKS (m, s, rad, kg). One call to step() advances one turn
// (EnvironmentDef::physics.turn_seconds, 0.1 s by default). See docs/physics.md.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "collbing/base/turn.h"
#include "collbing/base/vec2.h"
#include "collbing/physics/environment.h"
#include "collbing/physics/geometry.h"
#include "collbing/physics/ids.h"

namespace collbing::physics {

/// The first thing a ray hit.
struct RayHit {
  HitKind kind = HitKind::None;
  /// Robot or block id (RobotId/BlockId value) when kind is Robot or Block; the wall index
  /// (0 bottom, 1 top, 2 left, 3 right) for Wall; 0 for None.
  std::uint32_t id = 0;
  /// Distance from the ray's start to the hit point, m; the ray's length when nothing was hit.
  double distance = 0.0;
  /// Hit point, m; the ray's end when nothing was hit.
  Vec2 point;
};

class World {
 public:
  /// Builds the arena walls and every block of `env` (BlockId i = env.blocks[i]).
  /// REQUIRES: `env` passed the loader's checks (or is otherwise valid).
  explicit World(const EnvironmentDef& env);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const EnvironmentDef& environment() const;

  /// Adds a robot (a disc of environment().robots.radius) at `position` (m) facing `heading`
  /// (rad). Ids are handed out 0, 1, 2, ... REQUIRES: not called from inside step().
  RobotId addRobot(Vec2 position, double heading = 0.0);

  /// Advances one turn: physics.steps_per_turn Box2D steps. Before each step every robot's
  /// linear velocity is set to its commanded velocity (zero when failed).
  void step();
  /// Turns completed by step() so far.
  base::Turn turn() const;
  /// Changes whenever something ray casts could see may have changed (a step, a robot added,
  /// a grab or release, a failure): equal versions, equal castRay/castRays results.
  std::uint64_t version() const;

  // --- robots ---
  std::size_t robotCount() const;
  /// Every robot id, in increasing order.
  std::vector<RobotId> robots() const;
  /// Sets the velocity (m/s) the robot drives at from the next step on; clamped to
  /// robots.max_speed (non-finite components count as 0). Ignored while the robot is failed.
  void commandVelocity(RobotId robot, Vec2 velocity);
  Vec2 commandedVelocity(RobotId robot) const;
  Vec2 robotPosition(RobotId robot) const;
  Vec2 robotVelocity(RobotId robot) const;
  /// Direction of travel (rad): updated whenever the commanded speed is non-zero, kept
  /// otherwise. Bodies have fixed rotation; this value is for sensing and drawing.
  double robotHeading(RobotId robot) const;
  /// A failed robot stops (its command is cleared) and releases what it holds. It stays in the
  /// world as an obstacle. setFailed(robot, false) lets it move again.
  void setFailed(RobotId robot, bool failed);
  bool failed(RobotId robot) const;

  // --- blocks ---
  std::size_t blockCount() const;
  std::vector<BlockId> blocks() const;
  ObjectKind objectKind(BlockId block) const;
  Vec2 blockPosition(BlockId block) const;
  double blockAngle(BlockId block) const;
  /// The robot holding `block`, if any.
  std::optional<RobotId> holder(BlockId block) const;
  /// Whether some robot's blob finder has identified the block (shared ground truth).
  bool identified(BlockId block) const;
  void markIdentified(BlockId block);
  /// The block whose centre is closest to `p` among those within `tolerance` m, or nullopt.
  std::optional<BlockId> blockAt(Vec2 p, double tolerance) const;
  /// Gap (m) between the robot's edge and the nearest point of the block's square; 0 or less
  /// when they touch.
  double gap(RobotId robot, BlockId block) const;

  // --- grabbing (used by Prod) ---
  /// Welds `block` rigidly to `robot` where both are now. The block's floor friction is
  /// switched off while it is carried. Returns false (and changes nothing) when the robot is
  /// failed, already holds a block, the block is held, or gap(robot, block) > reach.
  bool grab(RobotId robot, BlockId block, double reach);
  /// Releases the held block (if any) and stops it where it is. Returns the released block.
  std::optional<BlockId> release(RobotId robot);
  std::optional<BlockId> held(RobotId robot) const;

  // --- sensing ---
  /// Casts a ray from `from` toward `direction` (need not be unit; REQUIRES non-zero) over
  /// `range` m (> 0) and reports the first body hit. `ignore`'s body and the block it holds
  /// are skipped.
  RayHit castRay(Vec2 from, Vec2 direction, double range,
                 std::optional<RobotId> ignore = std::nullopt) const;
  /// A ring (or any fan) of rays around `robot`, for sensors that cast many short rays: ray i
  /// starts at the robot's centre + directions[i] * start and runs `range` m (> 0) along
  /// directions[i] (need not be unit; REQUIRES non-zero). out[i] is what castRay(centre +
  /// directions[i] * start, directions[i], range, robot) reports, bit for bit, except that when
  /// two bodies are hit at exactly the same distance either may be named. One broad-phase
  /// query over the rays' bounding box finds the candidate bodies; with none, no ray is cast.
  /// Returns how many rays hit something. REQUIRES: out.size() >= directions.size().
  std::size_t castRays(RobotId robot, std::span<const Vec2> directions, double start, double range,
                       std::span<RayHit> out) const;

  // --- zones ---
  /// REQUIRES: `zone` < environment().zones.size().
  const StructureDef& zone(ZoneId zone) const;
  /// The block (not held by a robot) whose centre lies in cell `cell` of `zone`; the lowest id
  /// if several do. nullopt for an empty cell or a cell index out of range.
  std::optional<BlockId> cellOccupant(ZoneId zone, int cell) const;
  /// cellOccupant for every cell, index = cell.
  std::vector<std::optional<BlockId>> occupancy(ZoneId zone) const;

  /// FNV-1a over the raw float bits of position, angle, linear and angular velocity of every
  /// body in creation order (walls, blocks, robots), then each robot's held block and failed
  /// flag, each block's identified flag, and the turn count.
  std::uint64_t stateHash() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace collbing::physics
