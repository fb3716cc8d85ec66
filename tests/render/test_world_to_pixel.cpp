#include <doctest/doctest.h>

#include "collbing/render/world_to_pixel.h"
#include "test_scenes.h"

using namespace collbing::render;

TEST_CASE("the arena and its walls fit inside the arena band with the aspect ratio kept") {
  const Scene scene = testing::smallScene();
  const FrameLayout layout = frameLayout(400, 400);
  const WorldToPixel map = WorldToPixel::forFrame(scene, 400, 400);
  const Vec2 top_left = map.toPixel({-0.3, 4.3});
  const Vec2 bottom_right = map.toPixel({6.3, -0.3});
  CHECK(top_left.x >= layout.arena.x - 1e-9);
  CHECK(top_left.y >= layout.arena.y - 1e-9);
  CHECK(bottom_right.x <= layout.arena.x + layout.arena.width + 1e-9);
  CHECK(bottom_right.y <= layout.arena.y + layout.arena.height + 1e-9);
  // Wider than tall: the width is the binding side, and one metre is as long both ways.
  CHECK(bottom_right.x - top_left.x == doctest::Approx(layout.arena.width));
  CHECK((bottom_right.x - top_left.x) / 6.6 ==
        doctest::Approx((bottom_right.y - top_left.y) / 4.6));
}

TEST_CASE("up in the world is up in the image and toWorld undoes toPixel") {
  const WorldToPixel map = WorldToPixel::forFrame(testing::smallScene(), 300, 200);
  CHECK(map.toPixel({1.0, 3.0}).y < map.toPixel({1.0, 1.0}).y);
  CHECK(map.toPixel({2.0, 1.0}).x > map.toPixel({1.0, 1.0}).x);
  const Vec2 back = map.toWorld(map.toPixel({2.5, 0.75}));
  CHECK(back.x == doctest::Approx(2.5));
  CHECK(back.y == doctest::Approx(0.75));
}

TEST_CASE("pixelAt names the pixel that contains the point") {
  const WorldToPixel map({{0.0, 0.0}, {10.0, 10.0}}, {0, 0, 100, 100});
  CHECK(map.pixelsPerMetre() == doctest::Approx(10.0));
  CHECK(map.pixelAt({0.05, 9.95}) == Pixel{0, 0});
  CHECK(map.pixelAt({9.95, 0.05}) == Pixel{99, 99});
  CHECK(map.pixelAt({5.0, 5.0}) == Pixel{50, 50});
}

TEST_CASE("a frame keeps a caption band above and a legend band below the arena") {
  const FrameLayout layout = frameLayout(800, 800);
  CHECK(layout.caption.y == 0);
  CHECK(layout.caption.height > 0);
  CHECK(layout.arena.y >= layout.caption.height);
  CHECK(layout.legend.y >= layout.arena.y + layout.arena.height);
  CHECK(layout.legend.y + layout.legend.height == 800);
}
