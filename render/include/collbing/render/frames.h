// Frame files and videos: names that sort in time order, and ffmpeg to join them.
#pragma once

#include <string>

#include "collbing/base/turn.h"

namespace collbing::render {

/// The file name of the frame of `turn`: "frame_000120.png" (at least 6 digits, zero padded,
/// so names sort in time order). REQUIRES: turn >= 0.
std::string frameFileName(base::Turn turn);

/// What assembleVideo did.
struct VideoResult {
  enum class Status {
    /// The video was written.
    Written,
    /// No ffmpeg executable on PATH; the frames are left as they are.
    FfmpegMissing,
    /// The frame folder has no frame_*.png files.
    NoFrames,
    /// The output name ends neither in .mp4 nor in .gif.
    UnsupportedFormat,
    /// ffmpeg ran and failed.
    Failed,
  };
  Status status = Status::Failed;
  /// A sentence for the user, e.g. "ffmpeg is not installed; frames are in out/frames".
  std::string message;
  bool ok() const { return status == Status::Written; }
};

/// Joins `dir`/frame_*.png, in name order, into `out_file` at `fps` frames per second: H.264
/// (libx264, yuv420p) for ".mp4", a palette GIF for ".gif". Runs `ffmpeg` (an executable name
/// looked up on PATH, or a path); when it is not found, returns FfmpegMissing and leaves the
/// frames alone. ffmpeg's own messages are returned in `message` when it fails.
VideoResult assembleVideo(const std::string& dir, const std::string& out_file, int fps,
                          const std::string& ffmpeg = "ffmpeg");

}  // namespace collbing::render
