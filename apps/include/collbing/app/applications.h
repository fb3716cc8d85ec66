// The applications the simulator hosts, by name (`--app`, `collbing validate --list`). An
// application is the mission: its built-in configs, its plans' knowledge of the mission, its
// oracle and impossibility rules, what its searches are. Each lives in a folder of its own under
// apps/src/ (the object construction application: apps/src/construction/) and is listed once in
// apps/src/applications.cpp. What an application answers: apps/src/application.h.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "collbing/base/named_list.h"

namespace collbing::app {

namespace detail {
class Application;
}  // namespace detail

/// One application: its name (`--app`), what it is, and how to make it.
struct ApplicationEntry {
  std::string name;
  std::string description;
  std::unique_ptr<detail::Application> (*make)() = nullptr;
};

class ApplicationRegistry : public base::NamedList<ApplicationEntry> {
 public:
  using Entry = ApplicationEntry;
  using Factory = decltype(Entry::make);
  /// The built-in applications, in registration order (the first is the default).
  static const ApplicationRegistry& builtin();
  /// The entry called `name`; the default (the first) for an empty name; null when unknown.
  const Entry* find(std::string_view name) const {
    if (name.empty()) {
      return entries().empty() ? nullptr : &entries().front();
    }
    return NamedList::find(name);
  }
};

}  // namespace collbing::app
