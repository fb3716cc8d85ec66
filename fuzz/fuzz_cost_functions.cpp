// Fuzzes the cost-function file loader; a mapping that loads must build its cost function.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "collbing/app/cost_functions.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto& registry = collbing::app::CostFunctionRegistry::builtin();
  const auto load = collbing::app::parseCostMapping(text, "fuzz.xml", registry);
  if (load.mapping.has_value() != load.diagnostics.ok()) {
    __builtin_trap();
  }
  if (load.mapping) {
    collbing::app::TaskCostFunction costs(*load.mapping, registry, {});
    (void)costs;
  }
  return 0;
}
