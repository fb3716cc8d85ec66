// The construction application's vocabulary for the physics and capability tests: its
// environment files load with it, and an EnvironmentDef built by hand gets its three zones.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "collbing/physics/environment.h"
#include "collbing/app/construction/vocabulary.h"

namespace collbing::physics {

/// parseEnvironment and loadEnvironment with the construction vocabulary.
inline EnvironmentLoad parseEnvironment(std::string_view xml, std::string_view filename,
                                        std::optional<std::uint64_t> seed = std::nullopt) {
  return parseEnvironment(xml, filename, construction::environmentVocabulary(), seed);
}
inline EnvironmentLoad loadEnvironment(const std::string& path,
                                       std::optional<std::uint64_t> seed = std::nullopt) {
  return loadEnvironment(path, construction::environmentVocabulary(), seed);
}

/// `env` with the construction kinds and its three zones (default geometry), as the loader
/// would make them.
inline EnvironmentDef withConstructionZones(EnvironmentDef env) {
  const EnvironmentVocabulary v = construction::environmentVocabulary();
  env.kinds = v.kinds;
  env.zones.clear();
  for (const auto& z : v.zones) {
    env.zones.push_back({z.element, StructureDef{}});
  }
  return env;
}

}  // namespace collbing::physics
