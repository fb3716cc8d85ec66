// The run trace: JSON lines (one object per event, each with its turn), and a hash of every
// line, kept even when no trace file is written, so that two runs can be compared bit for bit.
#pragma once

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

namespace collbing::app {

class Trace {
 public:
  /// With an empty path, records are hashed but not written.
  explicit Trace(const std::string& path = {});
  bool ok() const { return path_.empty() || static_cast<bool>(out_); }
  /// Records one event: `record` must already hold "type"; "turn" is added first.
  void write(std::int64_t turn, const nlohmann::json& record);
  std::uint64_t hash() const { return hash_; }
  std::uint64_t records() const { return records_; }

 private:
  std::string path_;
  std::ofstream out_;
  std::uint64_t hash_ = 0xcbf29ce484222325ull;
  std::uint64_t records_ = 0;
};

}  // namespace collbing::app
