// The shipped default configuration, compiled in: configs/CollBingEnvironment.xml and
// configs/CollBing-Agents.xml, read at CMake configure time (one source of truth).
#pragma once

#include <string_view>

namespace collbing::caps {

/// Text of configs/CollBingEnvironment.xml.
std::string_view defaultEnvironmentXml();
/// Text of configs/CollBing-Agents.xml.
std::string_view defaultAgentsXml();

}  // namespace collbing::caps
