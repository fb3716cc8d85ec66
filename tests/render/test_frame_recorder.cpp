#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "collbing/render/frame_recorder.h"
#include "collbing/render/frames.h"
#include "test_scenes.h"

using namespace collbing::render;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("collbing_recorder_tests_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<char> bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::unique_ptr<Renderer> renderer() {
  std::string error;
  auto r = makeOsMesaRenderer(160, 120, {}, &error);
  INFO(error);
  REQUIRE(r != nullptr);
  return r;
}

}  // namespace

TEST_CASE("the recorder writes one file per submitted turn, as inline drawing would") {
  const fs::path dir = freshDir("files");
  Scene scene = testing::smallScene();
  {
    FrameRecorder recorder(renderer(), dir.string(), 2);
    for (collbing::base::Turn turn : {0, 10, 20, 30, 40}) {
      scene.caption.turn = turn;
      scene.robots[0].position.x = 1.0 + turn * 0.05;
      CHECK(recorder.submit(turn, scene));
    }
    std::string error;
    CHECK(recorder.finish(&error));
    CHECK(error.empty());
    CHECK(recorder.stats().frames_written == 5);
  }
  for (collbing::base::Turn turn : {0, 10, 20, 30, 40}) {
    CHECK(fs::exists(dir / frameFileName(turn)));
  }
  // The last frame, drawn inline, has the same bytes.
  auto inline_renderer = renderer();
  const RenderResult frame = inline_renderer->draw(scene);
  REQUIRE(frame.ok);
  REQUIRE(writePng(frame.image, (dir / "inline.png").string(), nullptr));
  CHECK(bytes(dir / "inline.png") == bytes(dir / frameFileName(40)));
  fs::remove_all(dir);
}

TEST_CASE("a frame folder that does not exist makes finish and later submits fail") {
  const fs::path dir = fs::temp_directory_path() / "collbing_recorder_tests_missing" / "deeper";
  fs::remove_all(dir.parent_path());
  FrameRecorder recorder(renderer(), dir.string());
  CHECK(recorder.submit(0, testing::smallScene()));
  std::string error;
  CHECK_FALSE(recorder.finish(&error));
  CHECK(error.find(dir.string()) != std::string::npos);
  CHECK_FALSE(recorder.submit(10, testing::smallScene()));
}
