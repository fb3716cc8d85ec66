#include "collbing/app/trace.h"

#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

using collbing::app::Trace;
using collbing::base::fnv1a;  // checked against the published test vectors in tests/core

namespace {
std::string readAll(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
std::filesystem::path scratch(const char* name) {
  return std::filesystem::temp_directory_path() / name;
}
}  // namespace

TEST_CASE("a record from fields is the line nlohmann prints for the same record") {
  const auto fast_path = scratch("collbing_trace_fast.jsonl");
  const auto json_path = scratch("collbing_trace_json.jsonl");
  const double costs[] = {0.1,
                          12.345678901234567,
                          -0.0,
                          1e-7,
                          1e21,
                          3.0,
                          2.5e-300,
                          std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::infinity()};
  {
    Trace fast(fast_path.string());
    Trace tree(json_path.string());
    for (double c : costs) {
      fast.write(42, {{"type", "send"}, {"from", "ac1"}, {"task", "PushA(b=A1)"}, {"cost", c}});
      tree.writeJson(42, {{"type", "send"}, {"from", "ac1"}, {"task", "PushA(b=A1)"}, {"cost", c}});
    }
    // Keys out of order, negative and large integers, strings that need escaping or are UTF-8.
    fast.write(0, {{"type", "start"}, {"seed", std::uint64_t{10376293541461622785ull}}});
    tree.writeJson(0, {{"type", "start"}, {"seed", std::uint64_t{10376293541461622785ull}}});
    fast.write(-7, {{"zeta", std::int64_t{-9000000000}},
                    {"type", "odd \"quoted\" \\ back\tslash\n"},
                    {"alpha", "caf\xc3\xa9 \x01"},
                    {"n", 3u}});
    tree.writeJson(-7, {{"zeta", std::int64_t{-9000000000}},
                        {"type", "odd \"quoted\" \\ back\tslash\n"},
                        {"alpha", "caf\xc3\xa9 \x01"},
                        {"n", 3u}});
    // Each character that needs escaping, or is not ASCII, at every place in a string of 8
    // bytes and more (strings are checked 8 bytes at a time).
    for (const char c : {'"', '\\', '\x01', '\x1f', '\x7f', '\xc3', ' ', '~'}) {
      for (std::size_t at = 0; at < 19; ++at) {
        std::string text(19, 'a');
        text[at] = c;
        if (c == '\xc3') {
          text.insert(at + 1, 1, '\xa9');  // keeps the UTF-8 valid
        }
        fast.write(1, {{"type", "probe"}, {"text", text}});
        tree.writeJson(1, {{"type", "probe"}, {"text", text}});
      }
    }
    const Trace::StringMap params{{"y", "2.5"}, {"object", "7"}, {"x", "-1"}};
    const Trace::StringMap none;
    fast.write(9, {{"type", "goal_event"}, {"params", params}, {"none", none}});
    tree.writeJson(9, {{"type", "goal_event"}, {"params", params}, {"none", none}});
    CHECK(fast.hash() == tree.hash());
    CHECK(fast.records() == tree.records());
  }
  const std::string fast_text = readAll(fast_path);
  CHECK(fast_text == readAll(json_path));
  CHECK(fast_text.find("\n{\"turn\":-7,\"alpha\":") != std::string::npos);
  std::filesystem::remove(fast_path);
  std::filesystem::remove(json_path);
}

TEST_CASE("the trace hash is the FNV-1a hash of the trace file's bytes") {
  const auto path = scratch("collbing_trace_hash.jsonl");
  std::uint64_t hash = 0;
  {
    Trace t(path.string());
    t.write(0, {{"type", "start"}, {"seed", 1}});
    t.write(5, {{"type", "send"}, {"from", "s1"}, {"cost", 2.25}});
    hash = t.hash();
  }
  CHECK(hash == fnv1a(readAll(path)));
  std::filesystem::remove(path);
}

TEST_CASE("a trace without a file hashes what it would have written") {
  Trace none;
  const auto path = scratch("collbing_trace_nofile.jsonl");
  Trace file(path.string());
  // Without a file or a listener the bytes are hashed as they are made, never put in a line:
  // every kind of field, strings that need escaping (at the start, inside, at the end) included.
  const Trace::StringMap params{{"y", "2.5"}, {"object", "7"}, {"q\"", "a\\b"}};
  const Trace::IntList poses = {1500, -2, 0};
  for (Trace* t : {&none, &file}) {
    t->write(3, {{"type", "fail"}, {"robot", "b1"}});
    t->write(-4, {{"type", "send"},
                  {"cost", 12.345678901234567},
                  {"seed", std::uint64_t{10376293541461622785ull}},
                  {"n", std::int64_t{-9000000000}},
                  {"params", params},
                  {"poses", poses}});
    for (const char* text : {"\"start", "mid\tdle", "end\\", "caf\xc3\xa9", "", "plain"}) {
      t->write(7, {{"type", "probe"}, {"text", text}});
    }
  }
  CHECK(none.ok());
  CHECK(none.records() == 8);
  CHECK(none.hash() == file.hash());
  std::filesystem::remove(path);
}

TEST_CASE("a list of whole numbers is printed as nlohmann prints the same array") {
  Trace fast;
  Trace tree;
  std::string fast_line, tree_line;
  fast.setListener([&](std::string_view l) { fast_line = l; });
  tree.setListener([&](std::string_view l) { tree_line = l; });
  const Trace::IntList robots = {1500, -2, 0, 9000000000};
  const Trace::IntList none;
  fast.write(5, {{"type", "poses"}, {"robots", robots}, {"blocks", none}});
  tree.writeJson(5, {{"type", "poses"},
                     {"robots", std::vector<std::int64_t>{1500, -2, 0, 9000000000}},
                     {"blocks", nlohmann::json::array()}});
  CHECK(fast_line == R"({"turn":5,"blocks":[],"robots":[1500,-2,0,9000000000],"type":"poses"})");
  CHECK(fast_line == tree_line);
  CHECK(fast.hash() == tree.hash());
}

TEST_CASE("the listener sees every record as written and leaves the hash alone") {
  const auto path = scratch("collbing_trace_listener.jsonl");
  std::string seen;
  std::uint64_t with = 0;
  {
    Trace t(path.string());
    t.setListener([&](std::string_view line) {
      seen += line;
      seen += '\n';
    });
    t.write(0, {{"type", "start"}});
    t.write(3, {{"type", "fail"}, {"robot", "b1"}});
    with = t.hash();
  }
  Trace without;
  without.write(0, {{"type", "start"}});
  without.write(3, {{"type", "fail"}, {"robot", "b1"}});
  CHECK(seen == readAll(path));
  CHECK(with == without.hash());
  std::filesystem::remove(path);
}

TEST_CASE("view records reach the file and the listener but not the hash nor the count") {
  const auto path = scratch("collbing_trace_view.jsonl");
  Trace plain;
  std::vector<std::string> heard;
  {
    Trace file(path.string());
    file.setListener([&](std::string_view line) { heard.emplace_back(line); });
    CHECK(file.recording());
    CHECK_FALSE(plain.recording());
    for (Trace* t : {&plain, &file}) {
      t->write(0, {{"type", "start"}, {"seed", 1}});
      {
        const Trace::ViewScope view(*t);
        t->write(0, {{"type", "poses"}, {"robot", "s1"}});
      }
      t->write(1, {{"type", "fail"}, {"robot", "s1"}});
    }
    CHECK(file.records() == 2);
    CHECK(file.hash() == plain.hash());
  }
  const std::string text = readAll(path);
  CHECK(text ==
        "{\"turn\":0,\"seed\":1,\"type\":\"start\"}\n"
        "{\"turn\":0,\"robot\":\"s1\",\"type\":\"poses\"}\n"
        "{\"turn\":1,\"robot\":\"s1\",\"type\":\"fail\"}\n");
  CHECK(heard.size() == 3);
  CHECK(plain.hash() == fnv1a("{\"turn\":0,\"seed\":1,\"type\":\"start\"}\n"
                              "{\"turn\":1,\"robot\":\"s1\",\"type\":\"fail\"}\n"));
  std::filesystem::remove(path);
}
