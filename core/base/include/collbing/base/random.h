// A small, fully specified pseudo-random generator. std::*_distribution output differs between
// standard libraries, so every random number in collbing comes from here: the same seed gives
// the same numbers on every platform and compiler.
#pragma once

#include <cstdint>
#include <string_view>

#include "collbing/base/hash.h"

namespace collbing::base {

/// SplitMix64 (Steele, Lea, Flood 2014). Deterministic, 64-bit state, passes BigCrush.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}

  /// The next 64 random bits.
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1), 53 bits of precision.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n). REQUIRES: n > 0. (Lemire's multiply-shift; tiny bias accepted.)
  std::uint64_t below(std::uint64_t n) {
    __extension__ using U128 = unsigned __int128;
    return static_cast<std::uint64_t>((static_cast<U128>(next()) * n) >> 64);
  }
  /// True with probability p.
  bool chance(double p) { return uniform() < p; }

  /// An independent stream for (seed, label, index): e.g. deriveSeed(seed, "radio", robot).
  static std::uint64_t deriveSeed(std::uint64_t seed, std::string_view label,
                                  std::uint64_t index = 0) {
    return deriveSeedHashed(seed, fnv1a(label), index);
  }
  /// deriveSeed with the label given by its fnv1a (for callers that derive many seeds from one
  /// label): deriveSeedHashed(seed, fnv1a(label), index) == deriveSeed(seed, label, index).
  static std::uint64_t deriveSeedHashed(std::uint64_t seed, std::uint64_t label_fnv1a,
                                        std::uint64_t index = 0) {
    Rng mix(seed ^ label_fnv1a);
    mix.next();
    Rng mix2(mix.next() ^ (index * 0xD1B54A32D192ED03ull));
    return mix2.next();
  }

 private:
  std::uint64_t state_;
};

}  // namespace collbing::base
