#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "collbing/render/frames.h"

using namespace collbing::render;
namespace fs = std::filesystem;

namespace {

/// A fresh, empty folder under the system temporary folder.
fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("collbing_render_tests_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void touch(const fs::path& p) {
  std::ofstream(p) << "x";
}

}  // namespace

TEST_CASE("frame file names are zero padded to six digits") {
  CHECK(frameFileName(0) == "frame_000000.png");
  CHECK(frameFileName(120) == "frame_000120.png");
  CHECK(frameFileName(999999) == "frame_999999.png");
  CHECK(frameFileName(1234567) == "frame_1234567.png");
}

TEST_CASE("frame file names sort in time order") {
  const std::vector<collbing::base::Turn> turns = {0, 5, 10, 90, 100, 1000, 20000, 999999};
  std::vector<std::string> names;
  for (auto t : turns) {
    names.push_back(frameFileName(t));
  }
  CHECK(std::is_sorted(names.begin(), names.end()));
}

TEST_CASE("assembling a video without ffmpeg says so and names the frame folder") {
  const fs::path dir = freshDir("no_ffmpeg");
  touch(dir / frameFileName(0));
  const VideoResult r =
      assembleVideo(dir.string(), (dir / "run.mp4").string(), 10, "collbing-no-such-ffmpeg");
  CHECK(r.status == VideoResult::Status::FfmpegMissing);
  CHECK_FALSE(r.ok());
  CHECK(r.message == "ffmpeg is not installed; frames are in " + dir.string());
  CHECK_FALSE(fs::exists(dir / "run.mp4"));

  // The default name "ffmpeg" is looked up on PATH: a PATH without it gives the same answer.
  const char* old_path = std::getenv("PATH");
  const std::string saved = old_path != nullptr ? old_path : "";
  ::setenv("PATH", dir.string().c_str(), 1);
  const VideoResult on_path = assembleVideo(dir.string(), (dir / "run.gif").string(), 10);
  ::setenv("PATH", saved.c_str(), 1);
  CHECK(on_path.status == VideoResult::Status::FfmpegMissing);
  CHECK(on_path.message == "ffmpeg is not installed; frames are in " + dir.string());
  fs::remove_all(dir);
}

TEST_CASE("assembling a video from an empty folder or to an unknown format is refused") {
  const fs::path dir = freshDir("no_frames");
  CHECK(assembleVideo(dir.string(), (dir / "run.mp4").string(), 10).status ==
        VideoResult::Status::NoFrames);
  touch(dir / frameFileName(3));
  const VideoResult r = assembleVideo(dir.string(), (dir / "run.avi").string(), 10);
  CHECK(r.status == VideoResult::Status::UnsupportedFormat);
  CHECK(r.message.find(".mp4 or .gif") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("the video helper hands ffmpeg the frame glob and the output and reports failures") {
  const fs::path dir = freshDir("fake_ffmpeg");
  touch(dir / frameFileName(0));
  touch(dir / frameFileName(10));
  // A stand-in ffmpeg that records its arguments and writes the output file it is given last.
  const fs::path fake = dir / "fake-ffmpeg";
  std::ofstream(fake) << "#!/bin/sh\nprintf '%s\\n' \"$@\" > \"" << (dir / "args.txt").string()
                      << "\"\nfor last; do :; done\necho video > \"$last\"\n";
  fs::permissions(fake, fs::perms::owner_all);
  const VideoResult ok = assembleVideo(dir.string(), (dir / "run.gif").string(), 12, fake.string());
  CHECK(ok.ok());
  CHECK(fs::exists(dir / "run.gif"));
  std::ifstream in(dir / "args.txt");
  std::vector<std::string> args;
  for (std::string line; std::getline(in, line);) {
    args.push_back(line);
  }
  auto has = [&args](const std::string& a) {
    return std::find(args.begin(), args.end(), a) != args.end();
  };
  CHECK(has("-y"));
  CHECK(has("12"));
  CHECK(has("glob"));
  CHECK(has(dir.string() + "/frame_*.png"));
  CHECK(args.back() == (dir / "run.gif").string());

  const fs::path failing = dir / "failing-ffmpeg";
  std::ofstream(failing) << "#!/bin/sh\necho 'Unknown encoder libx264' >&2\nexit 1\n";
  fs::permissions(failing, fs::perms::owner_all);
  const VideoResult bad =
      assembleVideo(dir.string(), (dir / "run.mp4").string(), 10, failing.string());
  CHECK(bad.status == VideoResult::Status::Failed);
  CHECK(bad.message.find("Unknown encoder libx264") != std::string::npos);
  fs::remove_all(dir);
}
