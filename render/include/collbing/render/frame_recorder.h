// Frames drawn and written off the simulation's thread.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "collbing/base/turn.h"
#include "collbing/render/renderer.h"

namespace collbing::render {

/// Draws each submitted Scene and writes it to `dir`/frameFileName(turn) on a worker thread, so
/// the simulation pays only for building the snapshot. The files are byte for byte those an
/// inline draw() + writePng() would give. After the first failure nothing more is drawn, and
/// submit() and finish() report it.
class FrameRecorder {
 public:
  /// Time spent by the worker, for reports.
  struct Stats {
    int frames_written = 0;
    double draw_ms = 0.0;
    double png_ms = 0.0;
  };

  /// Takes `renderer` (REQUIRES: not null) for the worker's sole use. `dir` must exist. At most
  /// `max_pending` scenes wait to be drawn; submit() blocks while that many are queued.
  FrameRecorder(std::unique_ptr<Renderer> renderer, std::string dir, std::size_t max_pending = 4);
  /// Finishes the queued frames and stops the worker.
  ~FrameRecorder();
  FrameRecorder(const FrameRecorder&) = delete;
  FrameRecorder& operator=(const FrameRecorder&) = delete;

  /// Queues the frame of `turn`. Returns false (and queues nothing) once a frame has failed.
  bool submit(base::Turn turn, Scene scene);
  /// Waits until every queued frame is written. Returns false and sets `*error` (when not null)
  /// to the first failure. The recorder stays usable when everything succeeded.
  bool finish(std::string* error);
  /// Notices the renderer raised (such as "no font found"), each returned once.
  std::vector<std::string> takeWarnings();
  Stats stats() const;

 private:
  void work();

  std::unique_ptr<Renderer> renderer_;
  std::string dir_;
  std::size_t max_pending_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<base::Turn, Scene>> queue_;
  bool busy_ = false;
  bool stopping_ = false;
  std::string error_;
  std::vector<std::string> warnings_;
  Stats stats_;
  std::thread worker_;
};

}  // namespace collbing::render
