// Reading a whole configuration file, reporting why it cannot be read.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "collbing/base/diagnostics.h"

namespace collbing::configio {

/// The bytes of the file at `path`, or nullopt after adding to `diags` (at `path`, no line) why
/// it cannot be read. `what` names the file in the message: "environment file" gives
/// "cannot open the environment file: no such file"; empty gives "no such file",
/// "not a regular file" or "cannot open the file".
std::optional<std::string> readTextFile(const std::filesystem::path& path, base::Diagnostics& diags,
                                        std::string_view what = {});

}  // namespace collbing::configio
