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

namespace collbing::app {

namespace detail {
class Application;
}  // namespace detail

class ApplicationRegistry {
 public:
  using Factory = std::unique_ptr<detail::Application> (*)();
  struct Entry {
    std::string name;
    std::string description;
    Factory make = nullptr;
  };
  /// The built-in applications, in registration order (the first is the default).
  static const ApplicationRegistry& builtin();
  void add(Entry e) { entries_.push_back(std::move(e)); }
  /// The entry called `name`; the default (the first) for an empty name; null when unknown.
  const Entry* find(std::string_view name) const;
  const std::vector<Entry>& entries() const { return entries_; }
  /// The names, in order.
  std::vector<std::string> names() const;
  /// "a, b or c", for messages.
  std::string namesText(std::string_view last = " or ") const;

 private:
  std::vector<Entry> entries_;
};

}  // namespace collbing::app
