// Capabilities implemented on the Box2D World, bound to one robot. Only the owner of the run
// (the simulator app) needs this header; plans use the interfaces alone.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "collbing/capabilities/agent_status.h"
#include "collbing/capabilities/agents_config.h"
#include "collbing/capabilities/blob_finder.h"
#include "collbing/capabilities/clock.h"
#include "collbing/capabilities/interfaces_by_type.h"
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
/// A prod that may hold only the `allowed` kinds.
std::unique_ptr<Prod> makeProd(physics::World& world, RobotId robot,
                               std::vector<ObjectKind> allowed, double reach = 0.35);
/// The status of `zone`, reporting itself as `name`. REQUIRES: `zone` exists in `world`.
std::unique_ptr<StructureStatus> makeStructureStatus(const physics::World& world, ZoneId zone,
                                                     std::string name);
std::unique_ptr<Clock> makeClock(const physics::World& world);
std::unique_ptr<AgentStatus> makeAgentStatus(const physics::World& world, RobotId robot);

/// One robot's capabilities, as the factories of a CapabilityRegistry fill them
/// (makeRobotCapabilities, collbing/capabilities/registry.h). A member is null when the agent
/// lacks that capability.
struct RobotCapabilities {
  std::unique_ptr<Movement> movement;
  std::unique_ptr<Location> location;
  std::unique_ptr<Sonar> sonar;
  std::unique_ptr<BlobFinder> blob_finder;
  std::unique_ptr<Prod> prod;
  /// The kinds `prod` allows: each prod capability of the agent adds its own.
  std::vector<ObjectKind> prod_kinds;
  /// One per zone status of the registry, in its order (CapabilityRegistry::addZoneStatus).
  std::vector<std::unique_ptr<StructureStatus>> zones;
  std::unique_ptr<Clock> clock;
  std::unique_ptr<AgentStatus> status;
  /// Capabilities of interfaces beyond these, by interface type: an application's own
  /// (collbing/capabilities/interfaces_by_type.h). A factory adds one with by_type.put<I>(...).
  OwnedInterfaces by_type;
};

}  // namespace collbing::caps
