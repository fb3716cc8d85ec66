// The built-in applications. Each is a folder of apps/src/ whose registration file defines
// `ApplicationRegistry::Entry NAMEApplication()`; adding one is that folder (its files listed
// in apps/CMakeLists.txt) and its line in COLLBING_APPLICATIONS. The first is the default.
#include "collbing/app/applications.h"

#include <cassert>

#include "application.h"

#define COLLBING_APPLICATIONS(X) X(construction)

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

const ApplicationRegistry::Entry* ApplicationRegistry::find(std::string_view name) const {
  if (name.empty()) {
    return entries_.empty() ? nullptr : &entries_.front();
  }
  for (const Entry& e : entries_) {
    if (e.name == name) {
      return &e;
    }
  }
  return nullptr;
}

std::vector<std::string> ApplicationRegistry::names() const {
  std::vector<std::string> out;
  for (const Entry& e : entries_) {
    out.push_back(e.name);
  }
  return out;
}

std::string ApplicationRegistry::namesText(std::string_view last) const {
  std::string out;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (i > 0) {
      out += i + 1 == entries_.size() ? std::string(last) : std::string(", ");
    }
    out += entries_[i].name;
  }
  return out;
}

}  // namespace collbing::app
