// Capabilities by interface type: the seam for a capability interface the capabilities and
// plans libraries do not know. An application that defines a new interface (a thermometer, a
// gripper with a force reading, ...) registers a capability whose factory puts its object into
// RobotCapabilities::by_type (CapabilityRegistry::add); the robot hands the pointers on in
// PlanCapabilities::by_type, and its plans ask PlanCapabilities::get<Interface>(). Neither
// library is edited. The base interfaces (Movement, Location, Sonar, ...) keep their own
// members: a plan reaches them without a look-up. See docs/architecture.md, "Capabilities".
#pragma once

#include <cassert>
#include <memory>
#include <typeindex>
#include <typeinfo>
#include <utility>
#include <vector>

namespace collbing::caps {

/// Interface pointers by their type (not owned). A look-up compares types along a short list:
/// an agent has a few such capabilities at most.
class InterfaceTable {
 public:
  /// The object registered as `I`, or null.
  template <class I>
  I* find() const {
    for (const Slot& s : slots_) {
      if (s.type == std::type_index(typeid(I))) {
        return static_cast<I*>(s.object);
      }
    }
    return nullptr;
  }
  /// Registers `object` as the robot's `I`, replacing one registered before.
  template <class I>
  void set(I* object) {
    for (Slot& s : slots_) {
      if (s.type == std::type_index(typeid(I))) {
        s.object = object;
        return;
      }
    }
    slots_.push_back({std::type_index(typeid(I)), object});
  }
  std::size_t size() const { return slots_.size(); }
  bool empty() const { return slots_.empty(); }

 private:
  struct Slot {
    std::type_index type;
    void* object;
  };
  std::vector<Slot> slots_;
};

/// Capability objects by interface type, owned: what a robot's factories built beyond the base
/// interfaces (RobotCapabilities::by_type).
class OwnedInterfaces {
 public:
  /// Keeps `object` as the robot's `I`. REQUIRES (asserted): none registered as `I` yet, a
  /// non-null object.
  template <class I>
  void put(std::unique_ptr<I> object) {
    assert(object != nullptr && table_.find<I>() == nullptr && "one object per interface");
    table_.set<I>(object.get());
    owned_.emplace_back(object.release(), [](void* p) { delete static_cast<I*>(p); });
  }
  /// The object kept as `I`, or null.
  template <class I>
  I* find() const {
    return table_.find<I>();
  }
  /// The objects, not owned (PlanCapabilities::by_type).
  const InterfaceTable& table() const { return table_; }

 private:
  InterfaceTable table_;
  std::vector<std::unique_ptr<void, void (*)(void*)>> owned_;
};

}  // namespace collbing::caps
