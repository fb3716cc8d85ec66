// Internal: hashing and indexing of task and agent ids. Ids are strings of 3 to 60 bytes that
// share long prefixes ("Find-object-A(n=1)", "Push-object-B(object=4,...)"); every message a
// robot receives looks one task id and one agent name up, so the look-up is kept to a few
// word loads: idHash() reads eight bytes at a time, sameId() compares eight bytes at a time,
// and IdIndex stores each entry's hash beside a pointer to the object that holds the id, so a
// probe compares the text only when the 64-bit hashes agree.
//
// No order depends on any of this: an IdIndex is never iterated, and the event manager's name
// index (which uses idHash too) is not either.
#pragma once

#include <cassert>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <utility>
#include <vector>

namespace collbing::core::detail {

namespace id_detail {
inline std::uint64_t load64(const char* p) {
  std::uint64_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline std::uint32_t load32(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline std::uint64_t step(std::uint64_t h, std::uint64_t word) {
  h = (h ^ word) * 0x9e3779b97f4a7c15ull;
  return h ^ (h >> 32);
}
}  // namespace id_detail

/// A 64-bit hash of an id, never 0 (0 marks an empty IdIndex slot and an unknown hash). Stable
/// within a process; nothing stores it or orders by it.
inline std::uint64_t idHash(std::string_view s) {
  using id_detail::load32;
  using id_detail::load64;
  using id_detail::step;
  const char* p = s.data();
  std::size_t n = s.size();
  std::uint64_t h = 0xcbf29ce484222325ull ^ (n * 0xff51afd7ed558ccdull);
  if (n >= 8) {
    while (n > 8) {
      h = step(h, load64(p));
      p += 8;
      n -= 8;
    }
    h = step(h, load64(p + n - 8));  // the last eight bytes (overlapping the previous word)
  } else if (n >= 4) {
    h = step(h, load32(p) | (static_cast<std::uint64_t>(load32(p + n - 4)) << 32));
  } else if (n > 0) {
    h = step(h, static_cast<unsigned char>(p[0]) |
                    (static_cast<std::uint64_t>(static_cast<unsigned char>(p[n / 2])) << 8) |
                    (static_cast<std::uint64_t>(static_cast<unsigned char>(p[n - 1])) << 16));
  }
  h *= 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 29;
  return h == 0 ? 1 : h;
}

/// a == b, eight bytes at a time (inlined: most ids are shorter than a libc memcmp's setup).
inline bool sameId(std::string_view a, std::string_view b) {
  using id_detail::load32;
  using id_detail::load64;
  const std::size_t n = a.size();
  if (n != b.size()) {
    return false;
  }
  const char* p = a.data();
  const char* q = b.data();
  if (n >= 8) {
    for (std::size_t i = 0; i + 8 < n; i += 8) {
      if (load64(p + i) != load64(q + i)) {
        return false;
      }
    }
    return load64(p + n - 8) == load64(q + n - 8);
  }
  if (n >= 4) {
    return load32(p) == load32(q) && load32(p + n - 4) == load32(q + n - 4);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (p[i] != q[i]) {
      return false;
    }
  }
  return true;
}

/// Id -> T*, for objects that hold their own id and stay where they are (task models, agent
/// names). `KeyOf{}(const T&)` gives the id. Entries are never removed. Open addressing with
/// linear probing; each slot keeps the id's idHash, so a probe reads the id only on a match.
template <class T, class KeyOf>
class IdIndex {
 public:
  /// The entry with id `key`, whose idHash is `h`; nullptr if none. (With an `h` that is not
  /// idHash(key) the answer is nullptr or still the right entry: ids are compared.)
  T* find(std::string_view key, std::uint64_t h) const {
    if (slots_.empty()) {
      return nullptr;
    }
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = h & mask;; i = (i + 1) & mask) {
      const Slot& s = slots_[i];
      if (s.hash == 0) {
        return nullptr;
      }
      if (s.hash == h && sameId(KeyOf{}(*s.item), key)) {
        return s.item;
      }
    }
  }
  T* find(std::string_view key) const { return find(key, idHash(key)); }
  /// Adds `item` under its id, whose idHash is `h`. REQUIRES: no entry has that id.
  void insert(T* item, std::uint64_t h) {
    assert(h == idHash(KeyOf{}(*item)));
    assert(find(KeyOf{}(*item), h) == nullptr);
    if ((size_ + 1) * 4 > slots_.size() * 3) {
      grow();
    }
    place(Slot{h, item});
    ++size_;
  }
  std::size_t size() const { return size_; }

 private:
  struct Slot {
    std::uint64_t hash = 0;  ///< 0: empty.
    T* item = nullptr;
  };
  void place(Slot s) {
    const std::size_t mask = slots_.size() - 1;
    std::size_t i = s.hash & mask;
    while (slots_[i].hash != 0) {
      i = (i + 1) & mask;
    }
    slots_[i] = s;
  }
  void grow() {
    std::vector<Slot> old(slots_.empty() ? 16 : slots_.size() * 2);
    old.swap(slots_);
    for (const Slot& s : old) {
      if (s.hash != 0) {
        place(s);
      }
    }
  }
  std::vector<Slot> slots_;  ///< A power of two in size, at most three quarters full.
  std::size_t size_ = 0;
};

}  // namespace collbing::core::detail
