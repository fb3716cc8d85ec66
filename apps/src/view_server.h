// The viewer's HTTP server (`collbing view`, `collbing run --serve`): the page compiled into
// the program, plus either a trace file to replay or a live run's feed. It binds to 127.0.0.1
// unless told otherwise and serves nothing but its own assets and data.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace collbing::app {

/// A live run as the page sees it: the trace lines recorded so far, the run's status, and the
/// controls (start, pause, step, speed) the page sends back. Thread-safe: the run loop, the
/// trace listener and the server's threads share it.
class LiveFeed {
 public:
  struct Status {
    std::int64_t turn = 0;
    bool running = false;   ///< Started and not paused.
    double speed = 1.0;     ///< Multiple of real time; 0: as fast as possible.
    bool finished = false;  ///< The run is over.
    std::size_t lines = 0;
  };
  LiveFeed(double turn_seconds, double speed, bool running);

  /// The trace listener: keeps a copy of `line`.
  void append(std::string_view line);
  /// "start", "pause", "step" or "speed" (with `value`); false for an unknown command.
  bool control(std::string_view command, double value);
  /// For the run loop: blocks until the next turn is due (running at the chosen speed, or a
  /// step was asked for). False when the feed is closing.
  bool waitForTurn();
  /// For the run loop: the turn just taken.
  void turnDone(std::int64_t turn, bool finished);
  /// For the page: up to `max` lines from index `from`, waiting up to `wait` when there are
  /// none yet. Fills `status`.
  std::vector<std::string> linesFrom(std::size_t from, std::size_t max,
                                     std::chrono::milliseconds wait, Status* status);
  Status status() const;
  /// Wakes every waiter; later waits return at once.
  void close();
  bool closed() const;

 private:
  void resetPace();  // REQUIRES: mutex_ held
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::string> lines_;
  Status status_;
  double turn_seconds_;
  int steps_ = 0;
  bool closed_ = false;
  std::chrono::steady_clock::time_point pace_start_;
  std::int64_t pace_turn_ = 0;
};

struct ViewServerConfig {
  std::string host = "127.0.0.1";
  int port = 0;              ///< 0: any free port.
  std::string trace_path;    ///< Replay this trace (`collbing view`) ...
  LiveFeed* live = nullptr;  ///< ... or stream this run (`collbing run --serve`).
};

class ViewServer {
 public:
  /// Binds and starts serving on a thread of its own. Null, with `error` set, when the address
  /// cannot be bound.
  static std::unique_ptr<ViewServer> start(const ViewServerConfig& config, std::string* error);
  ~ViewServer();
  int port() const;
  /// "http://HOST:PORT/".
  std::string url() const;
  /// Stops serving (also done by the destructor).
  void stop();

  struct Impl;

 private:
  explicit ViewServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace collbing::app
