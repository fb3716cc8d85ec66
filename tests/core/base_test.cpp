// The vocabulary library (collbing/base): the one FNV-1a hash every stored hash is built on.
#include <doctest/doctest.h>

#include <cstdint>
#include <type_traits>

#include "collbing/base/hash.h"
#include "collbing/base/random.h"
#include "collbing/base/vec2.h"
#include "collbing/core/types.h"

using collbing::base::Fnv1a;
using collbing::base::fnv1a;

TEST_CASE("fnv1a gives the published 64-bit FNV-1a test vectors") {
  CHECK(fnv1a("") == 0xcbf29ce484222325ull);
  CHECK(fnv1a("a") == 0xaf63dc4c8601ec8cull);
  CHECK(fnv1a("foobar") == 0x85944171f73967e8ull);
  static_assert(fnv1a("a") == 0xaf63dc4c8601ec8cull, "usable at compile time");
}

TEST_CASE("an Fnv1a fed piece by piece equals fnv1a of the whole text") {
  Fnv1a h;
  h.text("foo").byte('b').bytes("ar", 2);
  CHECK(h.value() == fnv1a("foobar"));
}

TEST_CASE("u64 and f32 hash the value's bytes in memory order") {
  const std::uint64_t v = 0x0102030405060708ull;
  CHECK(Fnv1a().u64(v).value() == Fnv1a().bytes(&v, sizeof v).value());
  const float f = 1.5f;
  CHECK(Fnv1a().f32(f).value() == Fnv1a().bytes(&f, sizeof f).value());
  CHECK(Fnv1a().f32(0.0f).value() != Fnv1a().f32(-0.0f).value());
}

TEST_CASE("a capability's key is the FNV-1a hash of its name") {
  CHECK(collbing::core::makeCapability("Move").key() == fnv1a("Move"));
}

TEST_CASE("a copied capability set keeps its members when the original gains one") {
  using collbing::core::CapabilitySet;
  using collbing::core::makeCapability;
  CapabilitySet original{makeCapability("Move"), makeCapability("Sonar")};
  const CapabilitySet copy = original;
  CHECK(&copy.items() == &original.items());  // copies share one list
  original.insert(makeCapability("Gripper"));
  REQUIRE(copy.size() == 2);
  CHECK(copy.contains(makeCapability("Move")));
  CHECK(copy.contains(makeCapability("Sonar")));
  CHECK_FALSE(copy.contains(makeCapability("Gripper")));
  REQUIRE(original.size() == 3);
  CHECK(original.containsAll(copy));
  CHECK_FALSE(copy.containsAll(original));
  CHECK_FALSE(copy == original);
}

TEST_CASE("capability sets with the same members are equal whether or not they share a list") {
  using collbing::core::CapabilitySet;
  using collbing::core::makeCapability;
  const CapabilitySet a{makeCapability("Sonar"), makeCapability("Move")};
  CapabilitySet b;
  b.insert(makeCapability("Move"));
  b.insert(makeCapability("Sonar"));
  b.insert(makeCapability("Move"));  // already there: no change
  CHECK(&a.items() != &b.items());
  CHECK(a == b);
  CHECK(b.size() == 2);
  CHECK(b.items().front().key() < b.items().back().key());  // kept sorted by key
  CHECK(CapabilitySet{} == CapabilitySet{});
  CHECK(CapabilitySet{}.empty());
  CHECK(a.containsAll(CapabilitySet{}));
}

TEST_CASE("core's Vec2, Turn and Rng are the vocabulary library's") {
  static_assert(std::is_same_v<collbing::core::Vec2, collbing::base::Vec2>);
  static_assert(std::is_same_v<collbing::core::Turn, collbing::base::Turn>);
  CHECK(collbing::core::distance({0, 0}, {3, 4}) == 5.0);
  // deriveSeed mixes in the label's FNV-1a hash; this value is the one before the hash moved.
  CHECK(collbing::base::Rng::deriveSeed(1, "radio") == 0x93be248a6a413fd4ull);
}
