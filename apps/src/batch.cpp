// Batch experiments: `collbing batch`, `collbing merge`, `collbing summarize`.
#include <CLI/CLI.hpp>

#include "commands.h"

namespace collbing::app {

std::vector<ExtraCommand> addBatchCommands(CLI::App&) { return {}; }

}  // namespace collbing::app
