// Fuzzes the environment loader: any text gives diagnostics or a definition, never a crash.
// A definition that loads must also build a Box2D world (the limits of docs/configs.md keep
// every number within what Box2D's floats represent).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "collbing/physics/environment.h"
#include "collbing/physics/world.h"
#include "collbing/app/construction/vocabulary.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto load = collbing::physics::parseEnvironment(
      text, "fuzz.xml", collbing::construction::environmentVocabulary());
  if (load.environment.has_value() != load.diagnostics.ok()) {
    __builtin_trap();  // a definition only without diagnostics, and always then
  }
  if (load.environment) {
    collbing::physics::World world(*load.environment);
    world.step();
  }
  return 0;
}
