#include "collbing/app/trace.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <charconv>

namespace collbing::app {
namespace {

// Appends `s` as a JSON string. Printable ASCII without quote or backslash is copied; anything
// else goes through nlohmann's serializer, so escapes and UTF-8 checks are exactly its own.
void appendString(std::string& out, std::string_view s) {
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7f || c == '"' || c == '\\') {
      out += nlohmann::ordered_json(std::string(s)).dump();
      return;
    }
  }
  out += '"';
  out.append(s);
  out += '"';
}

template <class Int>
void appendInt(std::string& out, Int v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace

Trace::Trace(const std::string& path) : path_(path) {
  if (!path_.empty()) {
    out_.open(path_, std::ios::binary | std::ios::trunc);
  }
}

void Trace::write(std::int64_t turn, std::span<const Field> fields) {
  // nlohmann::json keeps an object's keys sorted: so does this.
  std::array<const Field*, 16> sorted{};
  assert(fields.size() <= sorted.size());
  std::size_t n = 0;
  for (const Field& f : fields) {
    sorted[n++] = &f;
  }
  std::sort(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(n),
            [](const Field* a, const Field* b) { return a->key < b->key; });
  line_.assign("{\"turn\":");
  appendInt(line_, turn);
  for (std::size_t k = 0; k < n; ++k) {
    const Field& f = *sorted[k];
    line_ += ',';
    appendString(line_, f.key);
    line_ += ':';
    if (const auto* s = std::get_if<std::string_view>(&f.value)) {
      appendString(line_, *s);
    } else if (const auto* i = std::get_if<std::int64_t>(&f.value)) {
      appendInt(line_, *i);
    } else if (const auto* u = std::get_if<std::uint64_t>(&f.value)) {
      appendInt(line_, *u);  // unsigned, as nlohmann prints a uint64 (seeds use all 64 bits)
    } else if (const auto* m = std::get_if<const StringMap*>(&f.value)) {
      line_ += '{';
      bool first = true;
      for (const auto& [name, value] : **m) {  // ascending keys, as nlohmann keeps them
        if (!first) {
          line_ += ',';
        }
        first = false;
        appendString(line_, name);
        line_ += ':';
        appendString(line_, value);
      }
      line_ += '}';
    } else if (const auto* list = std::get_if<const IntList*>(&f.value)) {
      line_ += '[';
      for (std::size_t e = 0; e < (*list)->size(); ++e) {
        if (e > 0) {
          line_ += ',';
        }
        appendInt(line_, (**list)[e]);
      }
      line_ += ']';
    } else {
      // Numbers as nlohmann prints them (shortest round trip, its exponent style, null for
      // NaN and infinities).
      line_ += nlohmann::ordered_json(std::get<double>(f.value)).dump();
    }
  }
  line_ += '}';
  finish();
}

void Trace::writeJson(std::int64_t turn, const nlohmann::json& record) {
  nlohmann::ordered_json line;
  line["turn"] = turn;
  for (const auto& [k, v] : record.items()) {
    line[k] = v;
  }
  line_ = line.dump();
  finish();
}

void Trace::finish() {
  if (!view_) {
    hash_.text(line_).byte('\n');
    ++records_;
  }
  if (out_) {
    out_ << line_ << '\n';
  }
  if (listener_) {
    listener_(line_);
  }
}

}  // namespace collbing::app
