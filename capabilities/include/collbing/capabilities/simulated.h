// Capabilities implemented on the Box2D World, bound to one robot. Only the owner of the run
// (the simulator app) needs this header; plans use the interfaces alone.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "collbing/capabilities/agent_status.h"
#include "collbing/capabilities/agents_config.h"
#include "collbing/capabilities/blob_finder.h"
#include "collbing/capabilities/clock.h"
#include "collbing/capabilities/location.h"
#include "collbing/capabilities/movement.h"
#include "collbing/capabilities/prod.h"
#include "collbing/capabilities/sonar.h"
#include "collbing/capabilities/structure_status.h"
#include "collbing/physics/world.h"

namespace collbing::caps {

// Every factory REQUIRES: `world` outlives the returned object; `robot` exists in `world`.

std::unique_ptr<Movement> makeMovement(physics::World& world, RobotId robot);
/// Noise: independent Gaussian per call, standard deviations in m and rad, from `seed`.
std::unique_ptr<Location> makeLocation(const physics::World& world, RobotId robot,
                                       double position_noise = 0.0, double heading_noise = 0.0,
                                       std::uint64_t seed = 0);
/// REQUIRES: rays >= 1, range > 0.
std::unique_ptr<Sonar> makeSonar(const physics::World& world, RobotId robot, int rays = 16,
                                 double range = 3.0);
std::unique_ptr<BlobFinder> makeBlobFinder(physics::World& world, RobotId robot, double range = 3.0,
                                           double tolerance = 0.3);
/// A prod that may hold only the `allowed` types.
std::unique_ptr<Prod> makeProd(physics::World& world, RobotId robot, std::vector<BlockType> allowed,
                               double reach = 0.35);
/// Allows A and C.
std::unique_ptr<Prod> makeACProd(physics::World& world, RobotId robot, double reach = 0.35);
/// Allows B only.
std::unique_ptr<Prod> makeBProd(physics::World& world, RobotId robot, double reach = 0.35);
std::unique_ptr<StructureStatus> makeStructureStatus(const physics::World& world,
                                                     physics::StructureKind kind);
std::unique_ptr<Clock> makeClock(const physics::World& world);
std::unique_ptr<AgentStatus> makeAgentStatus(const physics::World& world, RobotId robot);

/// One robot's capabilities. A member is null when the agent lacks that capability (only the
/// prod differs between the default agent types).
struct RobotCapabilities {
  std::unique_ptr<Movement> movement;
  std::unique_ptr<Location> location;
  std::unique_ptr<Sonar> sonar;
  std::unique_ptr<BlobFinder> blob_finder;
  std::unique_ptr<Prod> prod;
  std::unique_ptr<StructureStatus> building;
  std::unique_ptr<StructureStatus> b_tower;
  std::unique_ptr<StructureStatus> c_tower;
  std::unique_ptr<Clock> clock;
  std::unique_ptr<AgentStatus> status;
};

/// Builds what `agent` lists (CBMovement, CBLocation, Sonar, BlobFinder, ACProd/BProd,
/// BuildingStatus, ObjectBTowerStatus, ObjectCTowerStatus, Clock, AgentStatus) with
/// `sensors`' settings. An agent with both ACProd and BProd gets one prod allowing A, B and C.
/// CBCommunication is the shared Radio, not built here. Location noise uses
/// Rng::deriveSeed(seed, "location", robot).
RobotCapabilities makeRobotCapabilities(physics::World& world, RobotId robot, const AgentDef& agent,
                                        const SensorSettings& sensors, std::uint64_t seed);

}  // namespace collbing::caps
