// detail::Inbox (apps/src/allocator.h): a receiver's messages as runs of the turn's shared list.
#include <doctest/doctest.h>

#include <memory>
#include <string>
#include <vector>

#include "allocator.h"

using namespace collbing::app::detail;

namespace {

class Named final : public RadioMessage {
 public:
  explicit Named(std::string n) : name_(std::move(n)) {}
  std::string_view name() const override { return name_; }

 private:
  std::string name_;
};

std::vector<std::shared_ptr<const RadioMessage>> fiveMessages() {
  std::vector<std::shared_ptr<const RadioMessage>> out;
  for (int i = 0; i < 5; ++i) {
    out.push_back(std::make_shared<Named>("m" + std::to_string(i)));
  }
  return out;
}

std::vector<std::string> names(const Inbox& in) {
  std::vector<std::string> out;
  for (const RadioMessage* m : in) {
    out.emplace_back(m->name());
  }
  return out;
}

}  // namespace

TEST_CASE("an inbox lists the messages of its runs in order and skips the gaps") {
  const auto messages = fiveMessages();
  const std::vector<Inbox::Run> runs{{0, 2}, {3, 5}};
  const Inbox in(messages, runs);
  CHECK(names(in) == std::vector<std::string>{"m0", "m1", "m3", "m4"});
  CHECK(in.size() == 4);
  CHECK_FALSE(in.empty());
}

TEST_CASE("an inbox of one run of one message holds exactly that message") {
  const auto messages = fiveMessages();
  const std::vector<Inbox::Run> runs{{2, 3}};
  const Inbox in(messages, runs);
  CHECK(names(in) == std::vector<std::string>{"m2"});
  CHECK(in.size() == 1);
}

TEST_CASE("an inbox without runs is empty and iterates over nothing") {
  const auto messages = fiveMessages();
  const Inbox in(messages, {});
  CHECK(in.empty());
  CHECK(in.size() == 0);
  CHECK(names(in).empty());
  CHECK(Inbox().begin() == Inbox().end());
}
