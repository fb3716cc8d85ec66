// The run trace: JSON lines (one object per event, each with its turn), and a hash of every
// event line, kept even when no trace file is written, so that two runs can be compared bit for
// bit. Viewer read-outs (scene, stages, goal trees, poses, agent models) are "view" records:
// written to the file and the listener only, never hashed (docs/trace.md, "Hash").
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
  /// Event records so far (view records not counted).
  std::uint64_t records() const { return records_; }

  /// Whether records go anywhere (a file or a listener). View records are worth building only
  /// then.
  bool recording() const { return out_.is_open() || static_cast<bool>(listener_); }
  /// Within its scope, records written are view records: to the file and the listener, not
  /// into the hash nor the record count. They read the simulation's state, which the world
  /// hash and the event records already cover.
  class ViewScope {
   public:
    explicit ViewScope(Trace& t) : t_(t), was_(t.view_) { t_.view_ = true; }
    ~ViewScope() { t_.view_ = was_; }
    ViewScope(const ViewScope&) = delete;
    ViewScope& operator=(const ViewScope&) = delete;

   private:
    Trace& t_;
    bool was_;
  };

 private:
  void finish();
  std::string path_;
  std::ofstream out_;
  std::string line_;  ///< The record being built; its capacity is reused.
  Listener listener_;
  base::Fnv1a hash_;  ///< Over every record's bytes and its '\n'.
  std::uint64_t records_ = 0;
  bool view_ = false;
};

}  // namespace collbing::app
