#include "collbing/configio/files.h"

#include <fstream>
#include <sstream>
#include <system_error>

namespace collbing::configio {

std::optional<std::string> readTextFile(const std::filesystem::path& path, base::Diagnostics& diags,
                                        std::string_view what) {
  const std::string prefix =
      what.empty() ? std::string() : "cannot open the " + std::string(what) + ": ";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    diags.add(path.string(), 0,
              prefix + (std::filesystem::exists(path, ec) ? "not a regular file" : "no such file"));
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diags.add(path.string(), 0,
              "cannot open the " + (what.empty() ? std::string("file") : std::string(what)));
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace collbing::configio
