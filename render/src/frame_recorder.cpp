#include "collbing/render/frame_recorder.h"

#include <chrono>
#include <filesystem>

#include "collbing/render/frames.h"

namespace collbing::render {

FrameRecorder::FrameRecorder(std::unique_ptr<Renderer> renderer, std::string dir,
                             std::size_t max_pending)
    : renderer_(std::move(renderer)),
      dir_(std::move(dir)),
      max_pending_(max_pending == 0 ? 1 : max_pending),
      worker_([this] { work(); }) {}

FrameRecorder::~FrameRecorder() {
  {
    std::unique_lock lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

bool FrameRecorder::submit(base::Turn turn, Scene scene) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return queue_.size() < max_pending_ || !error_.empty(); });
  if (!error_.empty()) {
    return false;
  }
  queue_.emplace_back(turn, std::move(scene));
  lock.unlock();
  changed_.notify_all();
  return true;
}

bool FrameRecorder::finish(std::string* error) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return (queue_.empty() && !busy_) || !error_.empty(); });
  if (!error_.empty()) {
    if (error != nullptr) {
      *error = error_;
    }
    return false;
  }
  return true;
}

std::vector<std::string> FrameRecorder::takeWarnings() {
  std::lock_guard lock(mutex_);
  return std::exchange(warnings_, {});
}

FrameRecorder::Stats FrameRecorder::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

void FrameRecorder::work() {
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); };
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return !queue_.empty() || stopping_; });
    if (queue_.empty()) {
      return;  // stopping, nothing left
    }
    auto [turn, scene] = std::move(queue_.front());
    queue_.pop_front();
    if (!error_.empty()) {
      continue;  // drop the rest after a failure
    }
    busy_ = true;
    lock.unlock();
    changed_.notify_all();  // room in the queue

    const auto t0 = Clock::now();
    RenderResult frame = renderer_->draw(scene);
    const auto t1 = Clock::now();
    std::string error;
    const std::string path = (std::filesystem::path(dir_) / frameFileName(turn)).string();
    bool ok = frame.ok;
    if (!ok) {
      error = "frame of turn " + std::to_string(turn) + ": " + frame.error;
    } else if (!writePng(frame.image, path, &error)) {
      ok = false;
    }
    const auto t2 = Clock::now();

    lock.lock();
    busy_ = false;
    if (!frame.warning.empty()) {
      warnings_.push_back(std::move(frame.warning));
    }
    if (ok) {
      ++stats_.frames_written;
      stats_.draw_ms += ms(t1 - t0);
      stats_.png_ms += ms(t2 - t1);
    } else if (error_.empty()) {
      error_ = error;
    }
    changed_.notify_all();
  }
}

}  // namespace collbing::render
