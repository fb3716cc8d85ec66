// The task-allocation methods a run can use, by name (`--allocator`, the experiment file's
// <allocators>, `collbing validate --list`). Each allocator lives in one source file of
// apps/src/allocators/ and is listed once in apps/src/allocators/registry.cpp.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "collbing/capabilities/agents_config.h"
#include "collbing/core/diagnostics.h"

namespace collbing::app {

namespace detail {
class TeamAllocator;
struct AllocatorSetup;
}  // namespace detail

class AllocatorRegistry {
 public:
  /// A setting the agents file may give in <allocator name="NAME" SETTING="VALUE"/>.
  struct Setting {
    std::string name;
    std::string description;
    double default_value = 0.0;
    double min = 0.0;  ///< Values below are rejected by the scenario loader.
    double max = 0.0;  ///< Values above are rejected.
    bool integer = false;
  };
  using Factory = std::unique_ptr<detail::TeamAllocator> (*)(const detail::AllocatorSetup&);
  struct Entry {
    std::string name;
    std::string description;
    Factory make = nullptr;
    std::vector<Setting> settings;
    /// The reference the batch summaries divide by (time / baseline, distance / baseline).
    bool baseline = false;
  };
  /// The built-in allocators, in registration order (the first is the default).
  static const AllocatorRegistry& builtin();
  void add(Entry e) { entries_.push_back(std::move(e)); }
  const Entry* find(std::string_view name) const;
  const std::vector<Entry>& entries() const { return entries_; }
  /// The names, in order.
  std::vector<std::string> names() const;
  /// The name of the baseline entry; empty when there is none.
  std::string baseline() const;
  /// The agents file's value of `setting` for `entry`, or the setting's default. REQUIRES: the
  /// settings passed check() (values are numbers) and `setting` is one of the entry's.
  static double value(const Entry& entry, const caps::AgentsConfig& agents,
                      std::string_view setting);
  /// Every problem of the agents file's <allocator> elements, as `filename:line: what`: an
  /// unknown allocator, an unknown setting, a value that is no number, out of range, or not
  /// whole where it must be.
  core::Diagnostics check(const caps::AgentsConfig& agents, std::string_view filename) const;
  /// "a, b or c", for messages.
  std::string namesText(std::string_view last = " or ") const;

 private:
  std::vector<Entry> entries_;
};

}  // namespace collbing::app
