// The task-allocation methods a run can use, by name (`--allocator`, the experiment file's
// <allocators>, `collbing validate --list`). Each allocator lives in one source file of
// apps/src/allocators/ and is listed once in apps/src/allocators/registry.cpp.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "collbing/base/named_list.h"

#include "collbing/capabilities/agents_config.h"
#include "collbing/core/diagnostics.h"

namespace collbing::app {

namespace detail {
class TeamAllocator;
struct AllocatorSetup;
}  // namespace detail

/// A setting the agents file may give in <allocator name="NAME" SETTING="VALUE"/>.
struct AllocatorSetting {
  std::string name;
  std::string description;
  double default_value = 0.0;
  double min = 0.0;  ///< Values below are rejected by the scenario loader.
  double max = 0.0;  ///< Values above are rejected.
  bool integer = false;
};

/// One allocator: its name, what it is, how to make it, its settings.
struct AllocatorEntry {
  std::string name;
  std::string description;
  std::unique_ptr<detail::TeamAllocator> (*make)(const detail::AllocatorSetup&) = nullptr;
  std::vector<AllocatorSetting> settings;
  /// The reference the batch summaries divide by (time / baseline, distance / baseline).
  bool baseline = false;
};

class AllocatorRegistry : public base::NamedList<AllocatorEntry> {
 public:
  using Setting = AllocatorSetting;
  using Entry = AllocatorEntry;
  using Factory = decltype(Entry::make);
  /// The built-in allocators, in registration order (the first is the default).
  static const AllocatorRegistry& builtin();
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
};

}  // namespace collbing::app
