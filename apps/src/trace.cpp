#include "collbing/app/trace.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <charconv>

namespace collbing::app {
namespace {

// Whether `c` may be copied into a JSON string as it is: printable ASCII other than the quote
// and the backslash.
bool plain(char c) {
  const auto u = static_cast<unsigned char>(c);
  return static_cast<unsigned char>(u - 0x20) < 0x5f && c != '"' && c != '\\';
}

// A string that is not all plain goes through nlohmann's serializer, so escapes and UTF-8
// checks are exactly its own.
std::string escaped(std::string_view s) {
  return nlohmann::ordered_json(std::string(s)).dump();
}

// Where a record's bytes go: appended to the line (written to a file or a listener), or only
// hashed, byte for byte the same, when nothing reads the line.
struct LineOut {
  std::string& line;
  void ch(char c) { line += c; }
  void raw(std::string_view s) { line.append(s); }
  // `s` as a JSON string.
  void str(std::string_view s) {
    if (!std::all_of(s.begin(), s.end(), plain)) {
      line += escaped(s);
      return;
    }
    line += '"';
    line.append(s);
    line += '"';
  }
};

struct HashOut {
  base::Fnv1a& hash;
  void ch(char c) { hash.byte(static_cast<unsigned char>(c)); }
  void raw(std::string_view s) { hash.text(s); }
  void str(std::string_view s) {
    // One pass: hash while checking; a string that needs escaping starts again from `hash`.
    base::Fnv1a h = hash;
    h.byte('"');
    for (const char c : s) {
      if (!plain(c)) {
        hash.text(escaped(s));
        return;
      }
      h.byte(static_cast<unsigned char>(c));
    }
    h.byte('"');
    hash = h;
  }
};

template <class Out, class Int>
void putInt(Out& out, Int v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.raw(std::string_view(buf, static_cast<std::size_t>(r.ptr - buf)));
}

// The record's line: "turn" and then the fields in key order (`sorted`), as nlohmann prints it.
template <class Out>
void putRecord(Out& out, std::int64_t turn, std::span<const Trace::Field* const> sorted) {
  out.raw("{\"turn\":");
  putInt(out, turn);
  for (const Trace::Field* f : sorted) {
    out.ch(',');
    out.str(f->key);
    out.ch(':');
    if (const auto* s = std::get_if<std::string_view>(&f->value)) {
      out.str(*s);
    } else if (const auto* i = std::get_if<std::int64_t>(&f->value)) {
      putInt(out, *i);
    } else if (const auto* u = std::get_if<std::uint64_t>(&f->value)) {
      putInt(out, *u);  // unsigned, as nlohmann prints a uint64 (seeds use all 64 bits)
    } else if (const auto* m = std::get_if<const Trace::StringMap*>(&f->value)) {
      out.ch('{');
      bool first = true;
      for (const auto& [name, value] : **m) {  // ascending keys, as nlohmann keeps them
        if (!first) {
          out.ch(',');
        }
        first = false;
        out.str(name);
        out.ch(':');
        out.str(value);
      }
      out.ch('}');
    } else if (const auto* list = std::get_if<const Trace::IntList*>(&f->value)) {
      out.ch('[');
      for (std::size_t e = 0; e < (*list)->size(); ++e) {
        if (e > 0) {
          out.ch(',');
        }
        putInt(out, (**list)[e]);
      }
      out.ch(']');
    } else {
      // Numbers as nlohmann prints them (shortest round trip, its exponent style, null for
      // NaN and infinities).
      out.raw(nlohmann::ordered_json(std::get<double>(f->value)).dump());
    }
  }
  out.ch('}');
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
            [](const Field* a, const Field* b) {
              // Keys mostly differ in their first letter: compare it before calling memcmp.
              const char fa = a->key.empty() ? '\0' : a->key[0];
              const char fb = b->key.empty() ? '\0' : b->key[0];
              return fa != fb ? static_cast<unsigned char>(fa) < static_cast<unsigned char>(fb)
                              : a->key < b->key;
            });
  const std::span<const Field* const> in_order(sorted.data(), n);
  if (!recording()) {
    // Nothing reads the line: hash its bytes as they are made (the simulation records an
    // event per message sent and per task state change).
    if (!view_) {
      HashOut out{hash_};
      putRecord(out, turn, in_order);
      hash_.byte('\n');
      ++records_;
    }
    return;
  }
  line_.clear();
  LineOut out{line_};
  putRecord(out, turn, in_order);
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
