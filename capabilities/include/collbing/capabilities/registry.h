// Capabilities by name. A CapabilityRegistry lists the capabilities an agents file may name, each
// with a one-line description and the factory that builds it for one robot. The capabilities
// library registers the base ones (CapabilityRegistry::base()); an application copies them and
// adds its own (construction: its prods and zone statuses; foraging: its grippers and the nest
// status), one line each. The agents loader checks names against the registry it is given;
// makeRobotCapabilities builds what an agent lists. See docs/architecture.md, "Capabilities".
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "collbing/base/named_list.h"
#include "collbing/capabilities/agents_config.h"
#include "collbing/capabilities/simulated.h"

namespace collbing::caps {

/// What a capability of one robot is made from.
struct CapabilitySite {
  physics::World& world;
  RobotId robot;
  const AgentDef& agent;
  const SensorSettings& sensors;
  std::uint64_t seed;  ///< The run's seed; a noise stream derives its own from it.
};

/// One capability: the name the agents file uses, what it is, and how to build it. The factory
/// puts what it makes into its slot of RobotCapabilities, or, for an interface of the
/// application's own, into RobotCapabilities::by_type (by_type.put<Interface>(...)); an empty
/// factory builds nothing (the radio is shared by the team, not built per robot).
struct CapabilityEntry {
  std::string name;
  std::string description;
  std::function<void(const CapabilitySite&, RobotCapabilities&)> make;
};

class CapabilityRegistry : public base::NamedList<CapabilityEntry> {
 public:
  using Entry = CapabilityEntry;
  using Factory = decltype(Entry::make);

  /// The capabilities every application has: Sonar, BlobFinder, CBMovement, CBCommunication,
  /// AgentStatus, CBLocation, Clock.
  static const CapabilityRegistry& base();

  /// Appends `e`. REQUIRES: no entry of that name yet.
  void add(Entry e);
  /// A prod capability holding `kinds`. A robot with several prod capabilities gets one prod
  /// allowing all their kinds, in registration order.
  void addProd(std::string name, std::string description, std::vector<ObjectKind> kinds);
  /// A capability reporting the status of `zone`. RobotCapabilities::zones[i] is the i-th zone
  /// status registered (null for a robot without it).
  void addZoneStatus(std::string name, std::string description, ZoneId zone);
  /// How many zone statuses are registered (the size of RobotCapabilities::zones).
  std::size_t zoneStatusCount() const { return zone_statuses_; }

 private:
  std::size_t zone_statuses_ = 0;
};

/// Builds, in the registry's order, every capability of `registry` that `agent` lists.
/// Location noise uses Rng::deriveSeed(seed, "location", robot). REQUIRES: `world` outlives the
/// result; `robot` exists in `world`.
RobotCapabilities makeRobotCapabilities(physics::World& world, RobotId robot, const AgentDef& agent,
                                        const SensorSettings& sensors, std::uint64_t seed,
                                        const CapabilityRegistry& registry);

}  // namespace collbing::caps
