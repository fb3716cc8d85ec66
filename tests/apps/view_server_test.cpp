#include "view_server.h"

#include <doctest/doctest.h>
#include <httplib.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

using collbing::app::LiveFeed;
using collbing::app::ViewServer;
using collbing::app::ViewServerConfig;
using namespace std::chrono_literals;

TEST_CASE("a paused feed lets exactly one turn through per step") {
  LiveFeed feed(0.1, 0.0, /*running=*/false);
  CHECK(feed.control("step", 0));
  CHECK(feed.waitForTurn());
  feed.turnDone(1, false);
  // No step asked for and paused: the run loop would wait; close() releases it with false.
  std::thread closer([&] {
    std::this_thread::sleep_for(50ms);
    feed.close();
  });
  CHECK_FALSE(feed.waitForTurn());
  closer.join();
  CHECK(feed.status().turn == 1);
  CHECK_FALSE(feed.status().running);
}

TEST_CASE("a running feed paces turns at the asked multiple of real time") {
  // 0.1 s turns at 10x: one turn every 10 ms; five turns take at least 40 ms after the first.
  LiveFeed feed(0.1, 10.0, /*running=*/true);
  const auto start = std::chrono::steady_clock::now();
  for (int t = 1; t <= 5; ++t) {
    REQUIRE(feed.waitForTurn());
    feed.turnDone(t, false);
  }
  CHECK(std::chrono::steady_clock::now() - start >= 40ms);
  CHECK(feed.control("speed", 0));
  CHECK(feed.status().speed == 0.0);
  CHECK_FALSE(feed.control("rewind", 0));
}

TEST_CASE("the feed hands out every line from any index and says how many there are") {
  LiveFeed feed(0.1, 1.0, false);
  feed.append(R"({"turn":0,"type":"start"})");
  feed.append(R"({"turn":0,"type":"scene"})");
  feed.append(R"({"turn":1,"type":"fail","robot":"b1"})");
  LiveFeed::Status st;
  const auto all = feed.linesFrom(0, 10, 0ms, &st);
  REQUIRE(all.size() == 3);
  CHECK(all[2] == R"({"turn":1,"type":"fail","robot":"b1"})");
  CHECK(st.lines == 3);
  CHECK(feed.linesFrom(1, 1, 0ms, &st) == std::vector<std::string>{R"({"turn":0,"type":"scene"})"});
  CHECK(feed.linesFrom(3, 10, 10ms, &st).empty());
}

TEST_CASE("the server serves its page and the trace and refuses paths outside them") {
  const auto trace = std::filesystem::temp_directory_path() / "collbing_view_server_test.jsonl";
  {
    std::ofstream out(trace);
    out << R"({"turn":0,"blocks":7,"robots":6,"schema":2,"seed":1,"type":"start"})"
        << "\n";
  }
  ViewServerConfig config;
  config.trace_path = trace.string();
  std::string error;
  auto server = ViewServer::start(config, &error);
  REQUIRE_MESSAGE(server, error);
  CHECK(server->url() == "http://127.0.0.1:" + std::to_string(server->port()) + "/");
  httplib::Client client("127.0.0.1", server->port());
  auto page = client.Get("/");
  REQUIRE(page);
  CHECK(page->status == 200);
  CHECK(page->body.find("<canvas id=\"arena\">") != std::string::npos);
  CHECK(client.Get("/viewer.js")->get_header_value("Content-Type") ==
        "text/javascript; charset=utf-8");
  auto served = client.Get("/trace");
  REQUIRE(served);
  CHECK(served->body ==
        std::string(R"({"turn":0,"blocks":7,"robots":6,"schema":2,"seed":1,"type":"start"})") +
            "\n");
  CHECK(client.Get("/info")->body.find("\"mode\":\"replay\"") != std::string::npos);
  CHECK(client.Get("/../CMakeLists.txt")->status == 403);
  CHECK(client.Get("/%2e%2e/%2e%2e/etc/passwd")->status == 403);
  CHECK(client.Get("/web/../../etc/passwd")->status == 403);
  CHECK(client.Get("/CMakeLists.txt")->status == 404);
  CHECK(client.Get("/events")->status == 404);  // a replay has no live feed
  server->stop();
  std::filesystem::remove(trace);
}

TEST_CASE("a port already in use is reported, not crashed on") {
  ViewServerConfig config;
  config.trace_path = "unused.jsonl";
  std::string error;
  auto first = ViewServer::start(config, &error);
  REQUIRE(first);
  config.port = first->port();
  auto second = ViewServer::start(config, &error);
  CHECK_FALSE(second);
  CHECK(error == "cannot listen on 127.0.0.1:" + std::to_string(first->port()) +
                     " (is the port in use, or the address not this machine's?)");
}
