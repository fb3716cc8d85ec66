// Basic value types shared by every DEMiR-CF module: time, identifiers, locations and
// capabilities. Everything here is a plain value: cheap to copy, ordered, hashable.
#pragma once

#include <compare>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "collbing/base/turn.h"
#include "collbing/base/vec2.h"

namespace collbing::core {

// Time and points come from the vocabulary library (collbing/base), shared with physics and
// render.
using base::distance;
using base::Turn;
using base::Vec2;

/// A robot's name. Names are unique within a team and every message carries its sender's.
struct AgentId {
  std::string value;
  auto operator<=>(const AgentId&) const = default;
  bool empty() const { return value.empty(); }
};

/// A task's identity, agreed on by every robot: it is built from what all robots know about
/// the task (for goal-model tasks: the specification goal and the parameters that matter),
/// never from a robot-local counter.
struct TaskId {
  std::string value;
  auto operator<=>(const TaskId&) const = default;
  bool empty() const { return value.empty(); }
};

/// A named capability. Create one with DEMiRCF::createCapability (or makeCapability): the name
/// is hashed once, so agents and tasks compare capabilities by a 64-bit key. Two capabilities
/// with the same name are equal in every robot, with no shared registry.
class Capability {
 public:
  Capability() = default;
  const std::string& name() const { return name_; }
  std::uint64_t key() const { return key_; }
  bool operator==(const Capability& o) const { return key_ == o.key_; }
  auto operator<=>(const Capability& o) const { return key_ <=> o.key_; }

 private:
  friend Capability makeCapability(std::string_view name);
  std::uint64_t key_ = 0;
  std::string name_;
};

/// Creates the capability called `name` (FNV-1a of the name is its key).
Capability makeCapability(std::string_view name);

/// A set of capabilities, kept sorted by key and free of duplicates. Copies share one
/// immutable list (insert() gives the changed set a list of its own), so the many copies of a
/// task's or an agent's set (every task model, agent model and message of every robot) cost
/// a pointer, not a list of names: sharing is invisible, the set is still a plain value.
class CapabilitySet {
 public:
  CapabilitySet() = default;
  CapabilitySet(std::initializer_list<Capability> caps);
  void insert(const Capability& c);
  bool contains(const Capability& c) const;
  /// True when every capability of `required` is in this set.
  bool containsAll(const CapabilitySet& required) const;
  const std::vector<Capability>& items() const { return items_ ? *items_ : emptyItems(); }
  std::size_t size() const { return items_ ? items_->size() : 0; }
  bool empty() const { return size() == 0; }
  bool operator==(const CapabilitySet& o) const {
    return items_ == o.items_ || items() == o.items();
  }

 private:
  static const std::vector<Capability>& emptyItems();
  std::shared_ptr<const std::vector<Capability>> items_;  ///< Null: empty.
};

}  // namespace collbing::core
