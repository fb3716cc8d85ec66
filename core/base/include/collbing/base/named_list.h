// An ordered list of named entries: what every registry of the tree (allocators, applications,
// cost functions) keeps and how it is searched. Entry needs a `std::string name` member.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace collbing::base {

template <class Entry>
class NamedList {
 public:
  /// Appends `e`; entries keep the order they were added in.
  void add(Entry e) { entries_.push_back(std::move(e)); }
  /// The entry called `name`, or null.
  const Entry* find(std::string_view name) const {
    for (const Entry& e : entries_) {
      if (e.name == name) {
        return &e;
      }
    }
    return nullptr;
  }
  const std::vector<Entry>& entries() const { return entries_; }
  /// The names, in order.
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    out.reserve(entries_.size());
    for (const Entry& e : entries_) {
      out.push_back(e.name);
    }
    return out;
  }
  /// The names as "a, b or c" (`last` between the last two), for messages.
  std::string namesText(std::string_view last = " or ") const {
    std::string out;
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      if (i > 0) {
        out += i + 1 == entries_.size() ? last : std::string_view(", ");
      }
      out += entries_[i].name;
    }
    return out;
  }

 private:
  std::vector<Entry> entries_;
};

}  // namespace collbing::base
