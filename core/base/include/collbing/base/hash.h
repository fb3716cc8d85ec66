// FNV-1a, 64 bit (Fowler, Noll, Vo): the one hash collbing uses for capability keys, RNG stream
// labels, goal parameters, trace and world hashes. Changing it changes every stored hash.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace collbing::base {

/// An FNV-1a hash being built: feed it bytes, read value(). A default-constructed hash holds
/// the offset basis, so Fnv1a().text(s).value() == fnv1a(s).
class Fnv1a {
 public:
  static constexpr std::uint64_t kOffsetBasis = 0xcbf29ce484222325ull;
  static constexpr std::uint64_t kPrime = 0x100000001b3ull;

  constexpr Fnv1a() = default;

  constexpr Fnv1a& byte(unsigned char b) {
    hash_ = (hash_ ^ b) * kPrime;
    return *this;
  }
  /// The bytes of `s`, in order.
  constexpr Fnv1a& text(std::string_view s) {
    // A local accumulator: stores to the member could alias the bytes being read, which would
    // keep the compiler from holding the hash in a register across the loop.
    std::uint64_t h = hash_;
    for (const char c : s) {
      h = (h ^ static_cast<unsigned char>(c)) * kPrime;
    }
    hash_ = h;
    return *this;
  }
  /// `n` raw bytes from `data`.
  Fnv1a& bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    std::uint64_t h = hash_;  // local, as in text()
    for (std::size_t i = 0; i < n; ++i) {
      h = (h ^ p[i]) * kPrime;
    }
    hash_ = h;
    return *this;
  }
  /// The 8 bytes of `v` in memory order (host byte order).
  Fnv1a& u64(std::uint64_t v) { return bytes(&v, sizeof v); }
  /// The 4 bytes of `v`'s IEEE bits in memory order.
  Fnv1a& f32(float v) {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(v);
    return bytes(&bits, sizeof bits);
  }

  constexpr std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = kOffsetBasis;
};

/// FNV-1a of the bytes of `s`.
constexpr std::uint64_t fnv1a(std::string_view s) {
  return Fnv1a().text(s).value();
}

}  // namespace collbing::base
