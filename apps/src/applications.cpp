// The built-in applications. Each is a folder of apps/src/ whose registration file defines
// `ApplicationRegistry::Entry NAMEApplication()`; adding one is that folder (its files listed
// in apps/CMakeLists.txt) and its line in COLLBING_APPLICATIONS. The first is the default.
#include "collbing/app/applications.h"

#include <cassert>

#include "application.h"

#define COLLBING_APPLICATIONS(X) X(construction) X(foraging)

namespace collbing::app {

namespace detail {
#define COLLBING_DECLARE(name) ApplicationRegistry::Entry name##Application();
COLLBING_APPLICATIONS(COLLBING_DECLARE)
#undef COLLBING_DECLARE

std::unique_ptr<Application> makeApplication(std::string_view name) {
  const ApplicationRegistry::Entry* e = ApplicationRegistry::builtin().find(name);
  assert(e != nullptr && "the scenario loader checks the application's name");
  return e->make();
}
}  // namespace detail

const ApplicationRegistry& ApplicationRegistry::builtin() {
  static const ApplicationRegistry r = [] {
    ApplicationRegistry reg;
#define COLLBING_ADD(name) reg.add(detail::name##Application());
    COLLBING_APPLICATIONS(COLLBING_ADD)
#undef COLLBING_ADD
    return reg;
  }();
  return r;
}

}  // namespace collbing::app
