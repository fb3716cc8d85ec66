// The built-in allocators. Each is one file of this folder that defines
// `AllocatorRegistry::Entry NAMEAllocator()`; adding one is that file (listed in
// apps/CMakeLists.txt) and its line in COLLBING_ALLOCATORS.
#include "collbing/app/allocators.h"

#define COLLBING_ALLOCATORS(X) \
  X(demircf)                   \
  X(central)

namespace collbing::app {

namespace detail {
#define COLLBING_DECLARE(name) AllocatorRegistry::Entry name##Allocator();
COLLBING_ALLOCATORS(COLLBING_DECLARE)
#undef COLLBING_DECLARE
}  // namespace detail

const AllocatorRegistry& AllocatorRegistry::builtin() {
  static const AllocatorRegistry r = [] {
    AllocatorRegistry reg;
#define COLLBING_ADD(name) reg.add(detail::name##Allocator());
    COLLBING_ALLOCATORS(COLLBING_ADD)
#undef COLLBING_ADD
    return reg;
  }();
  return r;
}

const AllocatorRegistry::Entry* AllocatorRegistry::find(std::string_view name) const {
  for (const Entry& e : entries_) {
    if (e.name == name) {
      return &e;
    }
  }
  return nullptr;
}

std::vector<std::string> AllocatorRegistry::names() const {
  std::vector<std::string> out;
  for (const Entry& e : entries_) {
    out.push_back(e.name);
  }
  return out;
}

std::string AllocatorRegistry::baseline() const {
  for (const Entry& e : entries_) {
    if (e.baseline) {
      return e.name;
    }
  }
  return {};
}

std::string AllocatorRegistry::namesText(std::string_view last) const {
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
