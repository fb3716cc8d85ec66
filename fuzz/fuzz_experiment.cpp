// Fuzzes the experiment file loader (collbing batch); a sweep that loads is expanded and
// checked as the batch command does. Scenario files are only named, never read.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "batch_sweep.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto load = collbing::app::parseExperiment(text, "fuzz.xml", "experiments");
  if (load.sweep.has_value() != load.diagnostics.ok()) {
    __builtin_trap();
  }
  if (load.sweep) {
    (void)collbing::app::checkSweep(*load.sweep, "fuzz.xml");
    std::size_t runs = 1;
    for (std::size_t n :
         {load.sweep->scenarios.size(), load.sweep->allocators.size(), load.sweep->failures.size(),
          load.sweep->losses.size(), load.sweep->seeds.size()}) {
      runs *= n;
    }
    if (runs <= 100000) {  // a sweep of a million seeds is valid, but too big to expand here
      (void)collbing::app::expandSweep(*load.sweep);
    }
  }
  return 0;
}
