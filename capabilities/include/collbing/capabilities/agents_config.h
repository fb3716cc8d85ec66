// The agents file: agent types (named capability lists), the team (names, types, start poses,
// capabilities with scores), the six DEMiR-CF timing parameters, and radio and sensor settings.
// Format: docs/configs.md.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "collbing/core/config.h"
#include "collbing/core/diagnostics.h"
#include "collbing/core/types.h"
#include "collbing/physics/environment.h"

namespace collbing::caps {

class CapabilityRegistry;

struct CapabilityScore {
  std::string name;
  double score = 1.0;  ///< In [0, 1].
  bool operator==(const CapabilityScore&) const = default;
};

/// <agentType name="NAME" capabilities="A B ..."/>: a named list of capabilities, each with
/// score 1 (an agent's <capability> children change scores and add capabilities).
struct AgentType {
  std::string name;
  std::vector<CapabilityScore> capabilities;  ///< In the order the file lists them.
  int line = 0;  ///< Line of the <agentType> element (0: not from a file).
  bool operator==(const AgentType&) const = default;
};

struct AgentDef {
  std::string name;
  std::string type;      ///< The name of its AgentType.
  core::Vec2 position;   ///< Start position, m.
  double heading = 0.0;  ///< Start heading, rad.
  /// The type's capabilities first (in the type's order), then added ones in file order; a
  /// <capability> naming one of the type's overrides its score in place.
  std::vector<CapabilityScore> capabilities;
  int line = 0;  ///< Line of the <agent> element (for later diagnostics).

  bool has(std::string_view capability) const;
  std::optional<double> score(std::string_view capability) const;
};

/// Largest radio range, m, in an agents file or on the command line (docs/configs.md).
inline constexpr double kMaxRadioRange = 1e6;

struct RadioSettings {
  double range = 0.0;  ///< m; 0 = unlimited.
  double loss = 0.0;   ///< Per-receiver loss probability in [0, 1].
};

struct SensorSettings {
  int sonar_rays = 16;
  double sonar_range = 3.0;     ///< m
  double blob_range = 3.0;      ///< m
  double blob_tolerance = 0.3;  ///< m, between the asked position and a block centre
  double prod_reach = 0.35;     ///< m, robot edge to block edge
  double location_noise = 0.0;  ///< Standard deviation per axis, m
  double heading_noise = 0.0;   ///< Standard deviation, rad
};

/// <allocator name="NAME" SETTING="VALUE" .../>: settings of one allocation method, as text.
/// The application checks names and values against its allocator registry.
struct AllocatorSettings {
  std::string name;
  std::map<std::string, std::string> values;
  int line = 0;  ///< Line of the element (for later diagnostics).
};

struct AgentsConfig {
  core::TimingConfig timing;
  RadioSettings radio;
  SensorSettings sensors;
  /// In file order, at most one per name.
  std::vector<AllocatorSettings> allocators;
  /// The agent types the file declares, in file order.
  std::vector<AgentType> types;
  /// In file order; robot i of the run is agents[i].
  std::vector<AgentDef> agents;
};

struct AgentsLoad {
  /// Set only when `diagnostics` is empty.
  std::optional<AgentsConfig> agents;
  core::Diagnostics diagnostics;
};

/// Parses an agents file; `filename` is used in diagnostics only. Never throws on bad input.
/// Every capability named must be in `capabilities` (else `unknown capability 'X' (known:
/// ...)` at its line). An agent's type is one the file declares or, failing that, one of
/// `default_types` (an application's: the types its built-in agents file declares).
AgentsLoad parseAgents(std::string_view xml, std::string_view filename,
                       const CapabilityRegistry& capabilities,
                       std::span<const AgentType> default_types = {});
/// Reads and parses the file at `path`; a missing file is a diagnostic.
AgentsLoad loadAgents(const std::string& path, const CapabilityRegistry& capabilities,
                      std::span<const AgentType> default_types = {});

/// Checks the start poses against an environment: each robot's disc must lie inside the arena
/// and overlap no block and no other robot. Diagnostics carry `filename` and the agent's line.
core::Diagnostics checkAgainstEnvironment(const AgentsConfig& agents,
                                          const physics::EnvironmentDef& environment,
                                          std::string_view filename);

}  // namespace collbing::caps
