// The construction application's capabilities and agent types, as the capability tests need
// them without the application (apps/src/construction/construction.cpp registers the same).
#pragma once

#include <vector>

#include "collbing/app/construction/vocabulary.h"
#include "collbing/capabilities/agents_config.h"
#include "collbing/capabilities/default_configs.h"
#include "collbing/capabilities/registry.h"

namespace collbing::caps::testing {

/// The base capabilities, ACProd, BProd and the three status capabilities.
inline const CapabilityRegistry& seedRegistry() {
  static const CapabilityRegistry r = [] {
    using construction::BlockType;
    CapabilityRegistry reg = CapabilityRegistry::base();
    reg.addProd("ACProd", "holds A and C", {BlockType::A, BlockType::C});
    reg.addProd("BProd", "holds B", {BlockType::B});
    reg.addZoneStatus("BuildingStatus", "the building site", construction::kBuilding);
    reg.addZoneStatus("ObjectBTowerStatus", "the B tower", construction::kBTower);
    reg.addZoneStatus("ObjectCTowerStatus", "the C tower", construction::kCTower);
    return reg;
  }();
  return r;
}

/// The seed's SearcherAgent, ACAgent and BAgent, as the shipped agents file declares them.
inline const std::vector<AgentType>& seedTypes() {
  static const std::vector<AgentType> types =
      parseAgents(defaultAgentsXml(), "default", seedRegistry()).agents.value().types;
  return types;
}

/// parseAgents with the seed's capabilities and types.
inline AgentsLoad parseSeedAgents(std::string_view xml, std::string_view filename) {
  return parseAgents(xml, filename, seedRegistry(), seedTypes());
}

}  // namespace collbing::caps::testing
