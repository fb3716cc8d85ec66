// The built-in allocators. Each is one file of this folder that defines
// `AllocatorRegistry::Entry NAMEAllocator()`; adding one is that file (listed in
// apps/CMakeLists.txt) and its line in COLLBING_ALLOCATORS.
#include "collbing/app/allocators.h"

#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>

#define COLLBING_ALLOCATORS(X) \
  X(demircf)                   \
  X(central)                   \
  X(cbba)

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

namespace {

std::optional<double> number(const std::string& text) {
  double v = 0.0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v)) {
    return std::nullopt;
  }
  return v;
}

}  // namespace

double AllocatorRegistry::value(const Entry& entry, const caps::AgentsConfig& agents,
                                std::string_view setting) {
  const Setting* s = nullptr;
  for (const Setting& c : entry.settings) {
    s = c.name == setting ? &c : s;
  }
  assert(s != nullptr && "the setting is one of the entry's");
  for (const auto& a : agents.allocators) {
    if (a.name != entry.name) {
      continue;
    }
    const auto it = a.values.find(s->name);
    if (it != a.values.end()) {
      return number(it->second).value_or(s->default_value);
    }
  }
  return s->default_value;
}

core::Diagnostics AllocatorRegistry::check(const caps::AgentsConfig& agents,
                                           std::string_view filename) const {
  core::Diagnostics d;
  const std::string file(filename);
  for (const auto& a : agents.allocators) {
    const Entry* e = find(a.name);
    if (e == nullptr) {
      d.add(file, a.line,
            "<allocator>: unknown allocator '" + a.name + "' (expected " + namesText() + ")");
      continue;
    }
    for (const auto& [key, text] : a.values) {
      const Setting* s = nullptr;
      std::string known;
      for (const Setting& c : e->settings) {
        s = c.name == key ? &c : s;
        known += (known.empty() ? "" : ", ") + c.name;
      }
      if (s == nullptr) {
        d.add(file, a.line,
              "<allocator name=\"" + a.name + "\">: unknown setting '" + key + "' (expected " +
                  (known.empty() ? std::string("none") : known) + ")");
        continue;
      }
      const auto v = number(text);
      if (!v) {
        d.add(file, a.line,
              "<allocator name=\"" + a.name + "\">: " + key + "=\"" + text + "\" is not a number");
      } else if (*v < s->min || *v > s->max) {
        char range[64];
        std::snprintf(range, sizeof range, "[%g, %g]", s->min, s->max);
        d.add(file, a.line,
              "<allocator name=\"" + a.name + "\">: " + key + "=\"" + text + "\" is outside " +
                  range);
      } else if (s->integer && std::floor(*v) != *v) {
        d.add(file, a.line,
              "<allocator name=\"" + a.name + "\">: " + key + "=\"" + text +
                  "\" must be a whole number");
      }
    }
  }
  return d;
}

std::string AllocatorRegistry::baseline() const {
  for (const Entry& e : entries()) {
    if (e.baseline) {
      return e.name;
    }
  }
  return {};
}

}  // namespace collbing::app
