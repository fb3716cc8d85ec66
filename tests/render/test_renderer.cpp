#include <doctest/doctest.h>

#include <cstdlib>
#include <string>

#include "collbing/render/renderer.h"
#include "test_scenes.h"

using namespace collbing::render;
using collbing::physics::operator+;

namespace {

/// True when every channel of `a` is within `tol` of `b` (sampled pixels sit inside shapes, so
/// only rounding is tolerated).
bool near(Colour a, Colour b, int tol = 3) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

std::string show(Colour c) {
  return "(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + ")";
}

std::unique_ptr<Renderer> renderer(int w, int h, RenderOptions options = {}) {
  std::string error;
  auto r = makeOsMesaRenderer(w, h, std::move(options), &error);
  INFO(error);
  REQUIRE(r != nullptr);
  return r;
}

/// The colour at world point `p` of a frame of `scene`.
Colour sample(const Image& img, const Scene& scene, Vec2 p) {
  const Pixel px = WorldToPixel::forFrame(scene, img.width, img.height).pixelAt(p);
  REQUIRE(img.contains(px));
  return img.at(px);
}

RenderOptions noText() {
  RenderOptions o;
  o.draw_text = false;
  return o;
}

RenderOptions withSonar() {
  RenderOptions o;
  o.draw_sonar = true;
  return o;
}

RenderOptions withFont(const std::string& path) {
  RenderOptions o;
  o.font_path = path;
  return o;
}

}  // namespace

TEST_CASE("a frame has the asked size and is opaque") {
  auto r = renderer(320, 240);
  CHECK(r->width() == 320);
  CHECK(r->height() == 240);
  CHECK(r->description().find("OSMesa") == 0);
  const RenderResult frame = r->draw(testing::smallScene());
  REQUIRE(frame.ok);
  CHECK(frame.image.width == 320);
  CHECK(frame.image.height == 240);
  REQUIRE(frame.image.rgba.size() == 320u * 240u * 4u);
  bool opaque = true;
  for (std::size_t i = 3; i < frame.image.rgba.size(); i += 4) {
    opaque = opaque && frame.image.rgba[i] == 255;
  }
  CHECK(opaque);
}

TEST_CASE("pixels at known world positions have the colours of the wall, site, blocks and robot") {
  const Scene scene = testing::smallScene();
  auto r = renderer(400, 400, noText());
  const RenderResult frame = r->draw(scene);
  REQUIRE(frame.ok);
  const Image& img = frame.image;
  const Colour wall = sample(img, scene, {-0.15, 2.0});
  CHECK_MESSAGE(near(wall, palette::kWall), show(wall));
  const Colour floor = sample(img, scene, {0.5, 0.5});
  CHECK_MESSAGE(near(floor, palette::kFloor), show(floor));
  const Colour site = sample(img, scene, scene.structures[0].def.cellCentre(1));
  CHECK_MESSAGE(near(site, palette::kStructureFill), show(site));
  const Colour a = sample(img, scene, scene.blocks[0].position);
  CHECK_MESSAGE(near(a, palette::kOrange), show(a));
  const Colour b = sample(img, scene, scene.blocks[1].position);
  CHECK_MESSAGE(near(b, palette::kBlue), show(b));
  const Colour c = sample(img, scene, scene.blocks[2].position);
  CHECK_MESSAGE(near(c, palette::kBluishGreen), show(c));
  // Behind the heading tick, so off the centre towards -x.
  const Vec2 robot = scene.robots[0].position;
  const Colour searcher = sample(img, scene, {robot.x - 0.1, robot.y});
  CHECK_MESSAGE(near(searcher, palette::kYellow), show(searcher));
}

TEST_CASE("with text on, block and robot colours still show away from their letters") {
  const Scene scene = testing::smallScene();
  auto r = renderer(400, 400);
  const RenderResult frame = r->draw(scene);
  REQUIRE(frame.ok);
  // A quarter of the way from the centre to a corner: clear of the letter and the outline.
  const Vec2 off{-0.13, -0.13};
  const Colour a = sample(frame.image, scene, scene.blocks[0].position + off);
  CHECK_MESSAGE(near(a, palette::kOrange), show(a));
  const Colour c = sample(frame.image, scene, scene.blocks[2].position + off);
  CHECK_MESSAGE(near(c, palette::kBluishGreen), show(c));
  const Colour robot = sample(frame.image, scene, scene.robots[0].position + Vec2{-0.1, -0.1});
  CHECK_MESSAGE(near(robot, palette::kYellow), show(robot));
}

TEST_CASE("a failed robot is grey whatever its kind") {
  Scene scene = testing::smallScene();
  auto r = renderer(400, 400, noText());
  const Vec2 p = scene.robots[1].position;
  const Vec2 behind{p.x - 0.1, p.y - 0.1};
  RenderResult frame = r->draw(scene);
  REQUIRE(frame.ok);
  CHECK(near(sample(frame.image, scene, behind), palette::kFailedRobot));
  scene.robots[1].failed = false;
  frame = r->draw(scene);
  REQUIRE(frame.ok);
  CHECK(near(sample(frame.image, scene, behind), palette::kReddishPurple));
}

TEST_CASE("a held block is drawn on top of the robot that holds it") {
  Scene scene = testing::smallScene();
  scene.blocks[0].position = scene.robots[0].position;
  scene.blocks[0].size = 0.3;
  scene.blocks[0].held = true;
  auto r = renderer(400, 400, noText());
  const RenderResult frame = r->draw(scene);
  REQUIRE(frame.ok);
  CHECK(near(sample(frame.image, scene, scene.robots[0].position + Vec2{-0.05, 0.05}),
             palette::kOrange));
}

TEST_CASE("rendering the same scene twice gives identical bytes") {
  const Scene scene = testing::smallScene();
  auto r = renderer(300, 300, withSonar());
  const RenderResult first = r->draw(scene);
  const RenderResult second = r->draw(scene);
  REQUIRE(first.ok);
  REQUIRE(second.ok);
  CHECK(first.image.rgba == second.image.rgba);
  // A second renderer of its own agrees too.
  auto other = renderer(300, 300, withSonar());
  CHECK(other->draw(scene).image.rgba == first.image.rgba);
}

TEST_CASE("text is drawn with a real font and changes the frame") {
  const Scene scene = testing::smallScene();
  auto with = renderer(400, 400);
  if (with->fontPath().empty()) {
    MESSAGE("no system font installed: skipping");
    return;
  }
  CHECK(with->fontPath().find(".ttf") != std::string::npos);
  auto without = renderer(400, 400, noText());
  CHECK(without->fontPath().empty());
  const RenderResult a = with->draw(scene);
  const RenderResult b = without->draw(scene);
  REQUIRE(a.ok);
  REQUIRE(b.ok);
  CHECK(a.warning.empty());
  CHECK(a.image.rgba != b.image.rgba);
  // The caption band is empty without text and holds dark glyph pixels with it.
  const FrameLayout layout = frameLayout(400, 400);
  int dark = 0;
  for (int y = layout.caption.y; y < layout.caption.y + layout.caption.height; ++y) {
    for (int x = 0; x < 400; ++x) {
      const Colour c = a.image.at(x, y);
      dark += (c.r < 100 && c.g < 100 && c.b < 100) ? 1 : 0;
      CHECK(b.image.at(x, y) == palette::kBackground);
    }
  }
  CHECK(dark > 50);
}

TEST_CASE("a font path that does not exist falls back to a system font and says so once") {
  auto r = renderer(200, 200, withFont("/no/such/font.ttf"));
  const RenderResult first = r->draw(testing::smallScene());
  const RenderResult second = r->draw(testing::smallScene());
  REQUIRE(first.ok);
  CHECK_FALSE(first.warning.empty());
  CHECK(first.warning.find("/no/such/font.ttf") != std::string::npos);
  CHECK(second.warning.empty());
}

TEST_CASE("a frame size of zero or beyond the driver's limit is refused with a reason") {
  std::string error;
  CHECK(makeOsMesaRenderer(0, 100, {}, &error) == nullptr);
  CHECK(error.find("0x100") != std::string::npos);
  CHECK(makeOsMesaRenderer(100, 100000, {}, &error) == nullptr);
  CHECK(error.find("100x100000") != std::string::npos);
}

TEST_CASE("a font file that cannot be read as a font gives frames without text and one notice") {
  // Tests run from the repository root; a CMake file is readable but no font.
  auto r = renderer(200, 200, withFont("CMakeLists.txt"));
  CHECK(r->fontPath().empty());
  const RenderResult first = r->draw(testing::smallScene());
  const RenderResult second = r->draw(testing::smallScene());
  REQUIRE(first.ok);
  REQUIRE(second.ok);
  CHECK(first.warning.find("frames have no text") != std::string::npos);
  CHECK(second.warning.empty());
  auto plain = renderer(200, 200, noText());
  CHECK(plain->draw(testing::smallScene()).image.rgba == first.image.rgba);
}

TEST_CASE("an empty scene and a degenerate arena still give a frame") {
  auto r = renderer(120, 90);
  const RenderResult empty = r->draw(Scene{});
  CHECK(empty.ok);
  Scene flat;
  flat.arena_width = 0.0;
  flat.arena_height = 0.0;
  flat.wall_thickness = 0.0;
  flat.robots.push_back({});
  flat.blocks.push_back({});
  const RenderResult degenerate = r->draw(flat);
  CHECK(degenerate.ok);
  CHECK(degenerate.image.width == 120);
}
