#include "collbing/capabilities/registry.h"

#include <cassert>
#include <utility>

#include "collbing/core/random.h"

namespace collbing::caps {

const CapabilityRegistry& CapabilityRegistry::base() {
  static const CapabilityRegistry r = [] {
    CapabilityRegistry reg;
    reg.add({"Sonar", "a ring of range rays (<sensors> sonarRays, sonarRange)",
             [](const CapabilitySite& s, RobotCapabilities& c) {
               c.sonar = makeSonar(s.world, s.robot, s.sensors.sonar_rays, s.sensors.sonar_range);
             }});
    reg.add({"BlobFinder",
             "the kind of the object at a position (blobFinderRange, blobFinderTolerance)",
             [](const CapabilitySite& s, RobotCapabilities& c) {
               c.blob_finder =
                   makeBlobFinder(s.world, s.robot, s.sensors.blob_range, s.sensors.blob_tolerance);
             }});
    reg.add({"CBMovement", "velocity commands and moveToward, up to the robots' top speed",
             [](const CapabilitySite& s, RobotCapabilities& c) {
               c.movement = makeMovement(s.world, s.robot);
             }});
    reg.add({"CBCommunication", "the team's radio (one shared Radio; nothing built per robot)",
             nullptr});
    reg.add({"AgentStatus", "whether the robot itself has failed",
             [](const CapabilitySite& s, RobotCapabilities& c) {
               c.status = makeAgentStatus(s.world, s.robot);
             }});
    reg.add({"CBLocation", "the robot's position and heading (locationNoise, headingNoise)",
             [](const CapabilitySite& s, RobotCapabilities& c) {
               c.location =
                   makeLocation(s.world, s.robot, s.sensors.location_noise, s.sensors.heading_noise,
                                core::Rng::deriveSeed(s.seed, "location", s.robot.value));
             }});
    reg.add({"Clock", "the turn count",
             [](const CapabilitySite& s, RobotCapabilities& c) { c.clock = makeClock(s.world); }});
    return reg;
  }();
  return r;
}

void CapabilityRegistry::add(Entry e) {
  assert(find(e.name) == nullptr && "a capability is registered once");
  NamedList::add(std::move(e));
}

void CapabilityRegistry::addProd(std::string name, std::string description,
                                 std::vector<ObjectKind> kinds) {
  add({std::move(name), std::move(description),
       [kinds = std::move(kinds)](const CapabilitySite& s, RobotCapabilities& c) {
         c.prod_kinds.insert(c.prod_kinds.end(), kinds.begin(), kinds.end());
         c.prod = makeProd(s.world, s.robot, c.prod_kinds, s.sensors.prod_reach);
       }});
}

void CapabilityRegistry::addZoneStatus(std::string name, std::string description, ZoneId zone) {
  const std::size_t slot = zone_statuses_++;
  add({name, std::move(description),
       [name, zone, slot](const CapabilitySite& s, RobotCapabilities& c) {
         c.zones[slot] = makeStructureStatus(s.world, zone, name);
       }});
}

RobotCapabilities makeRobotCapabilities(physics::World& world, RobotId robot, const AgentDef& agent,
                                        const SensorSettings& sensors, std::uint64_t seed,
                                        const CapabilityRegistry& registry) {
  RobotCapabilities c;
  c.zones.resize(registry.zoneStatusCount());
  const CapabilitySite site{world, robot, agent, sensors, seed};
  for (const CapabilityEntry& e : registry.entries()) {
    if (e.make && agent.has(e.name)) {
      e.make(site, c);
    }
  }
  return c;
}

}  // namespace collbing::caps
