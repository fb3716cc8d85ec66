#include "view_server.h"

#include <httplib.h>

#include <atomic>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "web_assets.h"

namespace collbing::app {

// --- LiveFeed -----------------------------------------------------------------------------

LiveFeed::LiveFeed(double turn_seconds, double speed, bool running)
    : turn_seconds_(turn_seconds > 0 ? turn_seconds : 0.1) {
  status_.speed = speed;
  status_.running = running;
  resetPace();
}

void LiveFeed::append(std::string_view line) {
  std::lock_guard lock(mutex_);
  lines_.emplace_back(line);
  status_.lines = lines_.size();
  changed_.notify_all();
}

void LiveFeed::resetPace() {
  pace_start_ = std::chrono::steady_clock::now();
  pace_turn_ = status_.turn;
}

bool LiveFeed::control(std::string_view command, double value) {
  std::lock_guard lock(mutex_);
  if (command == "start") {
    status_.running = true;
  } else if (command == "pause") {
    status_.running = false;
  } else if (command == "step") {
    status_.running = false;
    ++steps_;
  } else if (command == "speed") {
    status_.speed = value > 0 ? value : 0.0;
  } else {
    return false;
  }
  resetPace();
  changed_.notify_all();
  return true;
}

bool LiveFeed::waitForTurn() {
  std::unique_lock lock(mutex_);
  for (;;) {
    if (closed_) {
      return false;
    }
    if (steps_ > 0) {
      --steps_;
      return true;
    }
    if (status_.running) {
      if (status_.speed <= 0) {
        return true;
      }
      const auto due =
          pace_start_ +
          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
              std::chrono::duration<double>(static_cast<double>(status_.turn + 1 - pace_turn_) *
                                            turn_seconds_ / status_.speed));
      if (std::chrono::steady_clock::now() >= due) {
        return true;
      }
      changed_.wait_until(lock, due);
    } else {
      changed_.wait_for(lock, std::chrono::milliseconds(200));
    }
  }
}

void LiveFeed::turnDone(std::int64_t turn, bool finished) {
  std::lock_guard lock(mutex_);
  status_.turn = turn;
  status_.finished = finished;
  if (finished) {
    status_.running = false;
  }
  changed_.notify_all();
}

std::vector<std::string> LiveFeed::linesFrom(std::size_t from, std::size_t max,
                                             std::chrono::milliseconds wait, Status* status) {
  std::unique_lock lock(mutex_);
  if (from >= lines_.size() && !closed_) {
    changed_.wait_for(lock, wait, [&] { return closed_ || from < lines_.size(); });
  }
  std::vector<std::string> out;
  for (std::size_t i = from; i < lines_.size() && out.size() < max; ++i) {
    out.push_back(lines_[i]);
  }
  *status = status_;
  return out;
}

LiveFeed::Status LiveFeed::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

void LiveFeed::close() {
  std::lock_guard lock(mutex_);
  closed_ = true;
  changed_.notify_all();
}

bool LiveFeed::closed() const {
  std::lock_guard lock(mutex_);
  return closed_;
}

// --- ViewServer ---------------------------------------------------------------------------

namespace {

std::string statusJson(const LiveFeed::Status& s) {
  return nlohmann::json{{"turn", s.turn},
                        {"running", s.running},
                        {"speed", s.speed},
                        {"finished", s.finished},
                        {"lines", s.lines}}
      .dump();
}

}  // namespace

struct ViewServer::Impl {
  ViewServerConfig config;
  httplib::Server server;
  std::thread thread;
  int port = 0;
  std::atomic<bool> stopping{false};
  std::atomic<bool> listened{false};  ///< listen_after_bind() has returned

  void routes() {
    // Only the assets below are served: anything naming a parent directory is refused
    // outright, whatever it would resolve to.
    server.set_pre_routing_handler([](const httplib::Request& req, httplib::Response& res) {
      if (req.path.find("..") != std::string::npos || req.path.find('\\') != std::string::npos) {
        res.status = 403;
        res.set_content("refused: only the viewer's own files are served\n", "text/plain");
        return httplib::Server::HandlerResponse::Handled;
      }
      return httplib::Server::HandlerResponse::Unhandled;
    });
    server.Get("/info", [this](const httplib::Request&, httplib::Response& res) {
      nlohmann::json j;
      j["mode"] = config.live ? "live" : "replay";
      if (!config.live) {
        j["trace"] = config.trace_path;
      }
      res.set_content(j.dump(), "application/json");
    });
    if (config.live) {
      liveRoutes();
    } else {
      server.Get("/trace", [this](const httplib::Request&, httplib::Response& res) {
        auto in = std::make_shared<std::ifstream>(config.trace_path, std::ios::binary);
        if (!*in) {
          res.status = 404;
          res.set_content("cannot read " + config.trace_path + "\n", "text/plain");
          return;
        }
        in->seekg(0, std::ios::end);
        const auto size = static_cast<std::size_t>(in->tellg());
        in->seekg(0);
        res.set_content_provider(
            size, "text/plain; charset=utf-8",
            [in](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
              char buf[1 << 16];
              in->seekg(static_cast<std::streamoff>(offset));
              in->read(buf, static_cast<std::streamsize>(std::min(length, sizeof buf)));
              const auto n = in->gcount();
              return n > 0 && sink.write(buf, static_cast<std::size_t>(n));
            });
      });
    }
    server.Get(R"(/([A-Za-z0-9_.\-]*))", [](const httplib::Request& req, httplib::Response& res) {
      std::string name = req.matches[1];
      if (name.empty()) {
        name = "index.html";
      }
      for (std::size_t i = 0; i < kWebAssetCount; ++i) {
        if (name == kWebAssets[i].name) {
          res.set_content(reinterpret_cast<const char*>(kWebAssets[i].data), kWebAssets[i].size,
                          kWebAssets[i].content_type);
          res.set_header("Cache-Control", "no-store");
          return;
        }
      }
      res.status = 404;
      res.set_content("not found\n", "text/plain");
    });
  }

  void liveRoutes() {
    LiveFeed* feed = config.live;
    // Server-Sent Events: every trace line from the first, then new ones as they are
    // recorded, many lines per event; a "status" event after each batch and when idle.
    server.Get("/events", [this, feed](const httplib::Request&, httplib::Response& res) {
      auto next = std::make_shared<std::size_t>(0);
      res.set_header("Cache-Control", "no-store");
      res.set_chunked_content_provider(
          "text/event-stream", [this, feed, next](std::size_t, httplib::DataSink& sink) {
            if (stopping || feed->closed()) {
              sink.done();
              return true;
            }
            LiveFeed::Status st;
            const auto lines = feed->linesFrom(*next, 4000, std::chrono::milliseconds(250), &st);
            std::string chunk;
            if (!lines.empty()) {
              chunk += "data: ";
              for (std::size_t i = 0; i < lines.size(); ++i) {
                if (i > 0) {
                  chunk += "\ndata: ";
                }
                chunk += lines[i];
              }
              chunk += "\n\n";
              *next += lines.size();
            }
            chunk += "event: status\ndata: " + statusJson(st) + "\n\n";
            return sink.write(chunk.data(), chunk.size());
          });
    });
    server.Post("/control", [feed](const httplib::Request& req, httplib::Response& res) {
      const std::string command = req.get_param_value("command");
      double value = 0;
      if (!req.get_param_value("value").empty()) {
        try {
          value = std::stod(req.get_param_value("value"));
        } catch (const std::exception&) {
          res.status = 400;
          res.set_content("bad value\n", "text/plain");
          return;
        }
      }
      if (!feed->control(command, value)) {
        res.status = 400;
        res.set_content("unknown command '" + command + "'\n", "text/plain");
        return;
      }
      res.set_content(statusJson(feed->status()), "application/json");
    });
  }
};

std::unique_ptr<ViewServer> ViewServer::start(const ViewServerConfig& config, std::string* error) {
  auto impl = std::make_unique<Impl>();
  impl->config = config;
  // httplib's default also sets SO_REUSEPORT, with which a second server on a busy port binds
  // too and the two share its connections: address reuse only, so a busy port is an error.
  impl->server.set_socket_options([](socket_t sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  impl->routes();
  if (config.port == 0) {
    impl->port = impl->server.bind_to_any_port(config.host);
  } else if (impl->server.bind_to_port(config.host, config.port)) {
    impl->port = config.port;
  }
  if (impl->port <= 0) {
    *error = "cannot listen on " + config.host + ":" + std::to_string(config.port) +
             " (is the port in use, or the address not this machine's?)";
    return nullptr;
  }
  Impl* raw = impl.get();
  impl->thread = std::thread([raw] {
    raw->server.listen_after_bind();
    raw->listened = true;
  });
  // httplib's stop() does nothing before the listening loop runs: wait for it, so that a
  // server stopped right after starting really stops.
  while (!impl->server.is_running() && !impl->listened) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return std::unique_ptr<ViewServer>(new ViewServer(std::move(impl)));
}

ViewServer::ViewServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

ViewServer::~ViewServer() {
  stop();
}

int ViewServer::port() const {
  return impl_->port;
}

std::string ViewServer::url() const {
  const std::string& h = impl_->config.host;
  const bool v6 = h.find(':') != std::string::npos;
  return "http://" + (v6 ? "[" + h + "]" : h) + ":" + std::to_string(impl_->port) + "/";
}

void ViewServer::stop() {
  if (impl_->thread.joinable()) {
    impl_->stopping = true;
    if (impl_->config.live) {
      impl_->config.live->close();
    }
    impl_->server.stop();
    impl_->thread.join();
  }
}

}  // namespace collbing::app
