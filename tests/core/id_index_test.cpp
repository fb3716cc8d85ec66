#include "id_index.h"

#include <doctest/doctest.h>

#include <deque>
#include <string>
#include <string_view>

using namespace collbing::core::detail;

namespace {
struct Named {
  std::string id;
};
struct NamedId {
  std::string_view operator()(const Named& n) const { return n.id; }
};
}  // namespace

TEST_CASE("sameId agrees with string equality for every length and every differing byte") {
  for (std::size_t n = 0; n <= 40; ++n) {
    const std::string a(n, 'x');
    CHECK(sameId(a, std::string(n, 'x')));
    CHECK_FALSE(sameId(a, std::string(n + 1, 'x')));
    for (std::size_t i = 0; i < n; ++i) {
      std::string b = a;
      b[i] = 'y';
      CHECK_FALSE(sameId(a, b));
    }
  }
}

TEST_CASE("idHash tells apart ids that differ in one byte or in length, and is never zero") {
  CHECK(idHash("") != 0);
  CHECK(idHash("Find-object-A(n=1)") != idHash("Find-object-A(n=2)"));
  CHECK(idHash("Find-object-A(n=1)") != idHash("Find-object-B(n=1)"));
  CHECK(idHash("r1") != idHash("r2"));
  CHECK(idHash("abcdefgh") != idHash("abcdefgh "));
  CHECK(idHash(std::string_view("ab\0", 3)) != idHash("ab"));
  CHECK(idHash("Push-object-B(object=4,x=14.985,y=5.271)") ==
        idHash(std::string("Push-object-B(object=4,x=14.985,y=5.271)")));
}

TEST_CASE("an IdIndex finds every id it was given, and no other, across its growth") {
  std::deque<Named> items;  // stays put
  IdIndex<Named, NamedId> index;
  for (int k = 0; k < 1000; ++k) {
    items.push_back(Named{"Find-object-A(n=" + std::to_string(k) + ")"});
    index.insert(&items.back(), idHash(items.back().id));
  }
  CHECK(index.size() == 1000);
  for (const Named& n : items) {
    CHECK(index.find(n.id) == &n);
  }
  CHECK(index.find("Find-object-A(n=1000)") == nullptr);
  CHECK(index.find("") == nullptr);
  const IdIndex<Named, NamedId> empty;
  CHECK(empty.find("Find-object-A(n=1)") == nullptr);
}
