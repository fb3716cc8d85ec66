// The run trace: JSON lines (one object per event, each with its turn), and a hash of every
// line, kept even when no trace file is written, so that two runs can be compared bit for bit.
#pragma once

#include <cstdint>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "collbing/base/hash.h"

namespace collbing::app {

class Trace {
 public:
  /// Names and values, printed as a JSON object of strings.
  using StringMap = std::map<std::string, std::string>;
  /// Whole numbers, printed as a JSON array (poses in millimetres, see docs/trace.md).
  using IntList = std::vector<std::int64_t>;
  /// Sees every line (without its newline) as it is recorded, e.g. to stream a live run.
  using Listener = std::function<void(std::string_view line)>;
  /// One field of a record: a key and a string, integer, floating-point or string-map value.
  struct Field {
    Field(std::string_view k, std::string_view v) : key(k), value(v) {}
    Field(std::string_view k, const char* v) : key(k), value(std::string_view(v)) {}
    Field(std::string_view k, const std::string& v) : key(k), value(std::string_view(v)) {}
    Field(std::string_view k, std::int64_t v) : key(k), value(v) {}
    Field(std::string_view k, int v) : key(k), value(static_cast<std::int64_t>(v)) {}
    Field(std::string_view k, unsigned v) : key(k), value(static_cast<std::uint64_t>(v)) {}
    Field(std::string_view k, unsigned long v) : key(k), value(static_cast<std::uint64_t>(v)) {}
    Field(std::string_view k, unsigned long long v)
        : key(k), value(static_cast<std::uint64_t>(v)) {}
    Field(std::string_view k, bool v) = delete;  // nlohmann prints true/false: not needed yet
    Field(std::string_view k, double v) : key(k), value(v) {}
    Field(std::string_view k, const StringMap& v) : key(k), value(&v) {}
    Field(std::string_view k, const IntList& v) : key(k), value(&v) {}
    std::string_view key;
    std::variant<std::string_view, std::int64_t, std::uint64_t, double, const StringMap*,
                 const IntList*>
        value;
  };

  /// With an empty path, records are hashed but not written.
  explicit Trace(const std::string& path = {});
  bool ok() const { return path_.empty() || static_cast<bool>(out_); }
  /// Records one event: `fields` must hold "type" and no "turn". The line is "turn" and then
  /// the fields in key order, byte for byte what nlohmann::json prints for the same record,
  /// built without a JSON tree (the simulation records an event per message sent).
  void write(std::int64_t turn, std::initializer_list<Field> fields) {
    write(turn, std::span<const Field>(fields.begin(), fields.size()));
  }
  /// The same for a record whose fields are chosen at run time.
  void write(std::int64_t turn, std::span<const Field> fields);
  /// The same from a JSON object, for other values.
  void writeJson(std::int64_t turn, const nlohmann::json& record);
  /// Every later record is also passed to `listener` (empty: none). Does not change the hash.
  void setListener(Listener listener) { listener_ = std::move(listener); }
  std::uint64_t hash() const { return hash_.value(); }
  std::uint64_t records() const { return records_; }

 private:
  void finish();
  std::string path_;
  std::ofstream out_;
  std::string line_;  ///< The record being built; its capacity is reused.
  Listener listener_;
  base::Fnv1a hash_;  ///< Over every record's bytes and its '\n'.
  std::uint64_t records_ = 0;
};

}  // namespace collbing::app
