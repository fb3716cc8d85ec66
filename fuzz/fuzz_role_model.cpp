// Fuzzes the role model loaders (<roleModel> and agentTool III <RoleDiagram>).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "collbing/organization/model_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  collbing::core::Diagnostics diags;
  const auto model = collbing::org::parseRoleModel(text, "fuzz.xml", diags);
  if (model.has_value() != diags.ok()) {
    __builtin_trap();
  }
  return 0;
}
