#include "collbing/app/trace.h"

namespace collbing::app {

Trace::Trace(const std::string& path) : path_(path) {
  if (!path_.empty()) {
    out_.open(path_, std::ios::binary | std::ios::trunc);
  }
}

void Trace::write(std::int64_t turn, const nlohmann::json& record) {
  nlohmann::ordered_json line;
  line["turn"] = turn;
  for (const auto& [k, v] : record.items()) {
    line[k] = v;
  }
  const std::string text = line.dump();
  for (unsigned char c : text) {
    hash_ = (hash_ ^ c) * 0x100000001b3ull;
  }
  hash_ = (hash_ ^ '\n') * 0x100000001b3ull;
  ++records_;
  if (out_) {
    out_ << text << '\n';
  }
}

}  // namespace collbing::app
