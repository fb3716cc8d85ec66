#include "collbing/configio/xml_reader.h"

#include <algorithm>
#include <cmath>

namespace collbing::configio {

bool Bounds::contains(double v) const {
  const bool low = min_open ? !(v > min) : !(v >= min);
  const bool high = max_open ? !(v < max) : !(v <= max);
  return !low && !high;
}

std::string describe(const Bounds& b) {
  const bool has_min = std::isfinite(b.min);
  const bool has_max = std::isfinite(b.max);
  if (has_min && has_max) {
    return std::string("in ") + (b.min_open ? "(" : "[") + formatNumber(b.min) + ", " +
           formatNumber(b.max) + (b.max_open ? ")" : "]");
  }
  if (has_min) {
    return std::string(b.min_open ? "> " : ">= ") + formatNumber(b.min);
  }
  if (has_max) {
    return std::string(b.max_open ? "< " : "<= ") + formatNumber(b.max);
  }
  return "finite";
}

pugi::xml_node rootElement(const pugi::xml_document& doc) {
  for (const pugi::xml_node n : doc.children()) {
    if (n.type() == pugi::node_element) {
      return n;
    }
  }
  return {};
}

bool XmlReader::load(pugi::xml_document& doc) {
  const pugi::xml_parse_result result = doc.load_buffer(text_.data(), text_.size());
  if (!result) {
    diagnostics_.add(file_, base::lineOfOffset(text_, result.offset),
                     std::string("malformed XML: ") + result.description());
    return false;
  }
  return true;
}

int XmlReader::line(const pugi::xml_node& node) const {
  const std::ptrdiff_t offset = node.offset_debug();
  if (offset < 0) {
    return 0;
  }
  if (!lines_known_) {
    for (std::size_t i = 0; i < text_.size(); ++i) {
      if (text_[i] == '\n') {
        line_starts_.push_back(i + 1);
      }
    }
    lines_known_ = true;
  }
  // As base::lineOfOffset: 1 + the newlines before `offset`.
  const auto end = std::min<std::size_t>(static_cast<std::size_t>(offset), text_.size());
  return 1 + static_cast<int>(std::upper_bound(line_starts_.begin(), line_starts_.end(), end) -
                              line_starts_.begin());
}

void XmlReader::error(const pugi::xml_node& node, const std::string& message) {
  diagnostics_.add(file_, line(node), "<" + std::string(node.name()) + ">: " + message);
}

void XmlReader::report(const pugi::xml_node& node, std::string message) {
  diagnostics_.add(file_, line(node), std::move(message));
}

std::optional<std::string> XmlReader::text(const pugi::xml_node& node, const char* name) {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) {
    error(node, std::string("missing attribute '") + name + "'");
    return std::nullopt;
  }
  if (a.value()[0] == '\0') {
    error(node, std::string("attribute '") + name + "' is empty");
    return std::nullopt;
  }
  return std::string(a.value());
}

std::optional<double> XmlReader::real(const pugi::xml_node& node, const char* name, Bounds bounds) {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) {
    error(node, std::string("missing attribute '") + name + "'");
    return std::nullopt;
  }
  return check(node, a, bounds);
}

double XmlReader::real(const pugi::xml_node& node, const char* name, double fallback,
                       Bounds bounds) {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) {
    return fallback;
  }
  return check(node, a, bounds).value_or(fallback);
}

std::int64_t XmlReader::integer(const pugi::xml_node& node, const char* name, std::int64_t fallback,
                                std::int64_t lo, std::int64_t hi) {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) {
    return fallback;
  }
  return checkInteger(node, a, lo, hi).value_or(fallback);
}

std::optional<std::int64_t> XmlReader::integer(const pugi::xml_node& node, const char* name,
                                               std::int64_t lo, std::int64_t hi) {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) {
    error(node, std::string("missing attribute '") + name + "'");
    return std::nullopt;
  }
  return checkInteger(node, a, lo, hi);
}

std::optional<std::uint64_t> XmlReader::unsigned64(const pugi::xml_node& node, const char* name) {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) {
    return std::nullopt;
  }
  const std::optional<std::uint64_t> v = parseUnsigned(a.value());
  if (!v) {
    error(node, std::string("attribute '") + name + "' = \"" + a.value() +
                    "\" is not an unsigned integer");
  }
  return v;
}

void XmlReader::onlyAttributes(const pugi::xml_node& node,
                               std::initializer_list<std::string_view> allowed) {
  for (const pugi::xml_attribute a : node.attributes()) {
    bool ok = false;
    for (const std::string_view name : allowed) {
      ok = ok || name == a.name();
    }
    if (!ok) {
      error(node, std::string("unknown attribute '") + a.name() + "'");
    }
  }
}

std::optional<double> XmlReader::check(const pugi::xml_node& node, const pugi::xml_attribute& a,
                                       const Bounds& b) {
  const std::optional<double> v = parseReal(a.value());
  if (!v) {
    error(node, std::string("attribute '") + a.name() + "' = \"" + a.value() +
                    "\" is not a finite number");
    return std::nullopt;
  }
  if (!b.contains(*v)) {
    error(node, std::string("attribute '") + a.name() + "' = " + formatNumber(*v) + " must be " +
                    describe(b));
    return std::nullopt;
  }
  return v;
}

std::optional<std::int64_t> XmlReader::checkInteger(const pugi::xml_node& node,
                                                    const pugi::xml_attribute& a, std::int64_t lo,
                                                    std::int64_t hi) {
  const std::optional<std::int64_t> out = parseInteger(a.value());
  if (!out) {
    error(node,
          std::string("attribute '") + a.name() + "' = \"" + a.value() + "\" is not an integer");
    return std::nullopt;
  }
  if (*out < lo || *out > hi) {
    error(node, std::string("attribute '") + a.name() + "' = " + std::to_string(*out) +
                    " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return std::nullopt;
  }
  return out;
}

}  // namespace collbing::configio
