// Problems found while loading input, collected as values and reported all at once as
// "file:line: what is wrong". Every loader in collbing (goal models, role models, the
// environment, agents, cost functions, experiments) reports through this type.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace collbing::base {

struct Diagnostic {
  std::string file;
  int line = 0;  ///< 1-based; 0 when the problem has no line (e.g. a missing file).
  std::string message;

  /// "file:line: message" (or "file: message" without a line).
  std::string str() const {
    if (line > 0) {
      return file + ":" + std::to_string(line) + ": " + message;
    }
    return file + ": " + message;
  }
};

class Diagnostics {
 public:
  void add(std::string file, int line, std::string message) {
    items_.push_back({std::move(file), line, std::move(message)});
  }
  void append(const Diagnostics& other) {
    items_.insert(items_.end(), other.items_.begin(), other.items_.end());
  }
  bool ok() const { return items_.empty(); }
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  /// Every diagnostic, one per line, each ending in '\n'.
  std::string str() const {
    std::string out;
    for (const auto& d : items_) {
      out += d.str();
      out += '\n';
    }
    return out;
  }
  /// True when some diagnostic's message contains `needle` (for tests).
  bool mentions(std::string_view needle) const {
    return std::any_of(items_.begin(), items_.end(), [&](const Diagnostic& d) {
      return d.str().find(needle) != std::string::npos;
    });
  }

 private:
  std::vector<Diagnostic> items_;
};

/// The 1-based line of byte `offset` in `text` (pugixml reports node positions as offsets).
inline int lineOfOffset(std::string_view text, std::ptrdiff_t offset) {
  if (offset < 0) {
    return 0;
  }
  const auto end = std::min<std::size_t>(static_cast<std::size_t>(offset), text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + end, '\n'));
}

}  // namespace collbing::base
