#include "watch.h"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>
#include <utility>

#include "application.h"
#include "view_server.h"

namespace collbing::app {

namespace {

std::atomic<bool> g_interrupted{false};

void onSignal(int) {
  g_interrupted = true;
}

/// Ctrl-C (and SIGTERM) end serving cleanly instead of killing the program mid-write.
void catchInterrupts() {
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
}

/// "turn 1200  blocks placed 3/7  2400 turns/s", rewritten in place on a terminal; `words`
/// says what the application's progress counts (Application::Appearance::progress: "blocks
/// placed", "items delivered").
class ProgressLine {
 public:
  ProgressLine(bool on, std::string words)
      : on_(on), tty_(::isatty(STDERR_FILENO) == 1), words_(std::move(words)) {}
  void update(const Simulation& sim, bool force = false) {
    if (!on_) {
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_ < std::chrono::milliseconds(500)) {
      return;
    }
    const double dt = std::chrono::duration<double>(now - last_).count();
    const double rate = dt > 0 ? static_cast<double>(sim.turn() - last_turn_) / dt : 0.0;
    last_ = now;
    last_turn_ = sim.turn();
    std::fprintf(stderr, "%sturn %lld  %s %d/%d  %.0f turns/s%s", tty_ ? "\r\033[K" : "",
                 static_cast<long long>(sim.turn()), words_.c_str(), sim.itemsDone(),
                 sim.itemsTotal(), rate, tty_ ? "" : "\n");
    std::fflush(stderr);
    shown_ = true;
  }
  void clear() {
    if (on_ && tty_ && shown_) {
      std::fprintf(stderr, "\r\033[K");
      std::fflush(stderr);
    }
  }

 private:
  bool on_;
  bool tty_;
  std::string words_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  core::Turn last_turn_ = 0;
};

}  // namespace

void addWatchOptions(CLI::App& run, WatchOptions& o) {
  run.add_option("--serve", o.serve_port,
                 "watch the run live in a browser: serve it on PORT (default 8765; 0: any free "
                 "port) and print the URL")
      ->expected(0, 1)
      ->default_str("8765")
      ->check(CLI::Range(0, 65535));
  run.add_option("--host", o.host, "address to serve on (default 127.0.0.1: this machine only)");
  run.add_flag("--start", o.start, "with --serve: run at once instead of waiting for Start");
  run.add_option("--speed", o.speed,
                 "with --serve: speed as a multiple of real time (default 1; 0: as fast as "
                 "possible)")
      ->check(CLI::NonNegativeNumber);
  run.add_option("--linger", o.linger,
                 "with --serve: keep serving S seconds after the run ends (default: until Ctrl-C)");
  run.add_flag(
      "--progress", o.progress,
      "print a progress line (turn, the mission's progress, rate) even when stderr is no terminal");
}

struct RunWatcher::Impl {
  WatchOptions watch;
  std::string progress_words;  ///< The application's Appearance::progress.
  std::unique_ptr<LiveFeed> feed;
  std::unique_ptr<ViewServer> server;
};

RunWatcher::RunWatcher(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RunWatcher::~RunWatcher() = default;

std::unique_ptr<RunWatcher> RunWatcher::make(const WatchOptions& watch, const Scenario& scenario,
                                             RunOptions& options, std::string* error) {
  auto impl = std::make_unique<Impl>();
  impl->watch = watch;
  impl->progress_words = detail::makeApplication(scenario.application)->appearance().progress;
  if (watch.serve_port) {
    // --serve with no number gives the default_str; CLI11 stores it as given.
    impl->feed = std::make_unique<LiveFeed>(scenario.environment.physics.turn_seconds, watch.speed,
                                            watch.start);
    LiveFeed* feed = impl->feed.get();
    options.trace_listener = [feed](std::string_view line) { feed->append(line); };
    ViewServerConfig config;
    config.host = watch.host;
    config.port = *watch.serve_port;
    config.live = feed;
    impl->server = ViewServer::start(config, error);
    if (!impl->server) {
      *error = "--serve: " + *error;
      return nullptr;
    }
  }
  return std::unique_ptr<RunWatcher>(new RunWatcher(std::move(impl)));
}

RunSummary RunWatcher::run(Simulation& sim) {
  Impl& m = *impl_;
  const bool tty = ::isatty(STDERR_FILENO) == 1;
  ProgressLine progress(!m.watch.quiet_progress && (m.watch.progress || (tty && !m.server)),
                        m.progress_words);
  if (!m.server) {
    while (sim.step()) {
      progress.update(sim);
    }
    progress.update(sim, true);
    progress.clear();
    return sim.summary();
  }
  catchInterrupts();
  std::fprintf(stderr, "collbing: watch the run at %s%s\n", m.server->url().c_str(),
               m.watch.start ? "" : " (press Start on the page)");
  std::fflush(stderr);
  LiveFeed& feed = *m.feed;
  feed.turnDone(sim.turn(), sim.finished());
  // The page only paces and observes: the simulation steps exactly as in a plain run.
  std::thread interrupts([&] {
    while (!feed.closed()) {
      if (g_interrupted) {
        feed.close();
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });
  bool interrupted = false;
  while (!sim.finished()) {
    if (!feed.waitForTurn()) {
      interrupted = true;
      break;
    }
    sim.step();
    feed.turnDone(sim.turn(), sim.finished());
    progress.update(sim);
  }
  progress.clear();
  if (!interrupted) {
    if (m.watch.linger < 0) {
      std::fprintf(stderr, "collbing: the run is over; still serving %s (Ctrl-C to quit)\n",
                   m.server->url().c_str());
    }
    const auto until = std::chrono::steady_clock::now() +
                       std::chrono::milliseconds(static_cast<long long>(m.watch.linger * 1000));
    while (!feed.closed() && (m.watch.linger < 0 || std::chrono::steady_clock::now() < until)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  feed.close();
  interrupts.join();
  m.server->stop();
  RunSummary summary = sim.summary();
  if (interrupted && summary.reason.empty()) {
    summary.reason = "interrupted at turn " + std::to_string(sim.turn()) + " while serving";
  }
  return summary;
}

ExtraCommand addViewCommand(CLI::App& cli) {
  struct ViewArgs {
    std::string trace;
    int port = 8765;
    std::string host = "127.0.0.1";
  };
  auto args = std::make_shared<ViewArgs>();
  CLI::App* view = cli.add_subcommand("view", "replay a run's trace in the browser");
  view->add_option("trace", args->trace, "a trace written by collbing run --trace")->required();
  view->add_option("--port", args->port, "port to serve on (default 8765; 0: any free port)")
      ->check(CLI::Range(0, 65535));
  view->add_option("--host", args->host,
                   "address to serve on (default 127.0.0.1: this machine only)");
  return {view, [args]() {
            std::error_code ec;
            if (!std::filesystem::is_regular_file(args->trace, ec)) {
              std::cerr << args->trace << ": cannot read the trace (no such file)\n";
              return 2;
            }
            ViewServerConfig config;
            config.host = args->host;
            config.port = args->port;
            config.trace_path = args->trace;
            std::string error;
            auto server = ViewServer::start(config, &error);
            if (!server) {
              std::cerr << "collbing view: " << error << "\n";
              return 2;
            }
            catchInterrupts();
            std::fprintf(stderr, "collbing: replaying %s at %s (Ctrl-C to quit)\n",
                         args->trace.c_str(), server->url().c_str());
            std::fflush(stderr);
            while (!g_interrupted) {
              std::this_thread::sleep_for(std::chrono::milliseconds(100));
            }
            server->stop();
            return 0;
          }};
}

}  // namespace collbing::app
