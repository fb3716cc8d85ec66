// Frame dumping for `collbing run --frames`.
#include <CLI/CLI.hpp>

#include "commands.h"

namespace collbing::app {

void addFrameOptions(CLI::App& run, FrameOptions& o) {
  run.add_option("--frames", o.dir, "write PNG frames of the run into DIR");
  run.add_option("--frame-every", o.every, "a frame every K turns")->check(CLI::PositiveNumber);
  run.add_option("--frame-size", o.size, "frame size WxH in pixels");
  run.add_flag("--draw-sonar", o.draw_sonar, "draw sonar rays");
  run.add_option("--video", o.video, "assemble the frames into FILE.mp4 or FILE.gif (ffmpeg)");
}

std::unique_ptr<FrameRecorder> attachFrames(Simulation&, const Scenario&, const FrameOptions& o,
                                            std::string* error) {
  if (!o.dir.empty() && error != nullptr) {
    *error = "--frames: this build has no renderer";
  }
  return nullptr;
}

std::string finishFrames(FrameRecorder&, const FrameOptions&) {
  return {};
}

}  // namespace collbing::app
