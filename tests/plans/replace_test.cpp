// A placed block knocked out of its building cell: a delivery plan that sees it raises
// displacedX (a Replace-object-X goal), and Replace-object-X puts it back into its cell.
#include <doctest/doctest.h>

#include <string>

#include "fake_world.h"

using namespace collbing;
using namespace collbing::plans;
using namespace collbing::plans::testing;

namespace {

// Building cells at x = 4.0, 4.5, 5.0, 5.5 (y = 10.5, delivered from the south); two A's below
// one B, so the A layer is cells 0 and 1 and the B layer cell 2.
constexpr Vec2 kCell0{4.0, 10.5};
constexpr Vec2 kCell1{4.5, 10.5};
/// Where A1 lies once knocked out of cell 1: 0.9 m in front of it, out of every cell.
constexpr Vec2 kKnockedOut{4.5, 9.6};

struct TwoALayer {
  explicit TwoALayer(Rig& rig)
      : a0(rig.world.addBlock(BlockType::A, kCell0)),
        a1(rig.world.addBlock(BlockType::A, kCell1)),
        b(rig.world.addBlock(BlockType::B, {8.5, 10.5})) {  // in its tower
    rig.knowledge.totals = {2, 1, 0};
    rig.knowledge.placed_blocks = {{a0, BlockType::A}, {a1, BlockType::A}};
  }
  std::uint32_t a0, a1, b;
};

}  // namespace

TEST_CASE("a carrier at the gate raises displacedA once for a placed A knocked out of its cell") {
  Rig rig({7.0, 6.0});
  rig.useProd({BlockType::B});
  const TwoALayer blocks(rig);
  // A loose A near the row that the robot does not believe placed is no placed block.
  const std::uint32_t loose = rig.world.addBlock(BlockType::A, {3.0, 9.4});
  auto plan = startDeliver(rig, "Add-object-B", blocks.b, {8.5, 10.5});

  // Fetch the B; nothing is out of its cell yet.
  CHECK(rig.run(*plan, kLongEnough, [&] { return rig.prod.held().has_value(); }) ==
        PlanStatus::kRunning);
  REQUIRE(rig.prod.held() == physics::BlockId{blocks.b});
  CHECK(rig.events.events.empty());

  // A1 is shoved out of cell 1: the gate shuts, the carrier waits in front of the B layer.
  rig.world.block(blocks.a1).pos = kKnockedOut;
  CHECK(rig.run(*plan, 1500) == PlanStatus::kRunning);
  CHECK(rig.prod.held() == physics::BlockId{blocks.b});
  CHECK_FALSE(rig.world.cellOfBlock(StructureKind::Building, blocks.b).has_value());

  REQUIRE(rig.events.events.size() == 1);
  const RaisedEvent& e = rig.events.events[0];
  CHECK(e.name == "displacedA");
  CHECK(e.params.at("object") == std::to_string(blocks.a1));
  const Vec2 at{std::stod(e.params.at("x")), std::stod(e.params.at("y"))};
  CHECK(dist(at, kKnockedOut) < 0.3);  // the sonar's estimate of the block's centre
  CHECK(rig.world.block(loose).pos == Vec2{3.0, 9.4});

  // Put back by hand: the gate opens, the B goes on top, and nothing more is raised.
  rig.world.block(blocks.a1).pos = kCell1;
  CHECK(rig.run(*plan, kLongEnough) == PlanStatus::kAchieved);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, blocks.b) == 2);
  CHECK(rig.events.events.size() == 1);
}

TEST_CASE("a block knocked out again after it was put back is reported again") {
  Rig rig({7.0, 6.0});
  rig.useProd({BlockType::B});
  const TwoALayer blocks(rig);
  auto plan = startDeliver(rig, "Add-object-B", blocks.b, {8.5, 10.5});
  REQUIRE(rig.run(*plan, kLongEnough, [&] { return rig.prod.held().has_value(); }) ==
          PlanStatus::kRunning);

  rig.world.block(blocks.a1).pos = kKnockedOut;
  CHECK(rig.run(*plan, 600) == PlanStatus::kRunning);
  CHECK(rig.events.count("displacedA") == 1);
  // Back in its cell for a turn, then out again: a second time out of the cell.
  rig.world.block(blocks.a1).pos = kCell1;
  CHECK(rig.run(*plan, 1) == PlanStatus::kRunning);
  rig.world.block(blocks.a1).pos = kKnockedOut;
  CHECK(rig.run(*plan, 600) == PlanStatus::kRunning);
  CHECK(rig.events.count("displacedA") == 2);
  CHECK(rig.events.events.size() == 2);
}

TEST_CASE("a block the robot does not believe placed raises nothing out of its cell") {
  Rig rig({7.0, 6.0});
  rig.useProd({BlockType::B});
  const TwoALayer blocks(rig);
  rig.knowledge.placed_blocks.erase(blocks.a1);  // its Push-object-A is not achieved here
  auto plan = startDeliver(rig, "Add-object-B", blocks.b, {8.5, 10.5});
  rig.world.block(blocks.a1).pos = kKnockedOut;
  CHECK(rig.run(*plan, 1500) == PlanStatus::kRunning);
  CHECK(rig.events.events.empty());
}

TEST_CASE("replace-object-A puts the knocked-out A back, and the B layer then completes") {
  Rig rig({7.0, 6.0});
  const TwoALayer blocks(rig);
  rig.world.block(blocks.a1).pos = kKnockedOut;
  rig.knowledge.placed_blocks.erase(blocks.a1);  // a Replace-object-A task for it is open

  // The re-placement, from where the event said the block lies, into the free A cell.
  auto replace = startDeliver(rig, "Replace-object-A", blocks.a1, {4.52, 9.63});
  CHECK(rig.run(*replace, kLongEnough) == PlanStatus::kAchieved);
  CHECK_FALSE(rig.prod.held().has_value());
  CHECK(rig.world.cellOfBlock(StructureKind::Building, blocks.a1) == 1);
  CHECK(dist(rig.world.block(blocks.a1).pos, kCell1) < 0.06);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, blocks.a0) == 0);
  CHECK(rig.events.events.empty());  // the building raises no drop event

  // The layer above can complete now: the B goes on top of the A layer.
  rig.knowledge.placed_blocks[blocks.a1] = BlockType::A;
  rig.useProd({BlockType::B});
  auto add = startDeliver(rig, "Add-object-B", blocks.b, {8.5, 10.5});
  CHECK(rig.run(*add, kLongEnough) == PlanStatus::kAchieved);
  const auto cells = rig.world.occupancy(StructureKind::Building);
  CHECK(cells[0] == blocks.a0);
  CHECK(cells[1] == blocks.a1);
  CHECK(cells[2] == blocks.b);
  CHECK(cells[3] == std::nullopt);
  CHECK(rig.events.events.empty());
}

TEST_CASE("replace-object-B waits for the A layer before it docks its block") {
  Rig rig({7.0, 6.0});
  rig.useProd({BlockType::B});
  rig.knowledge.totals = {1, 1, 0};
  const std::uint32_t b = rig.world.addBlock(BlockType::B, {6.3, 10.5});  // beside the row
  auto plan = startDeliver(rig, "Replace-object-B", b, {6.3, 10.5});
  bool on_building = false;
  CHECK(rig.run(*plan, 1500, [&] {
    on_building = on_building || rig.world.cellOfBlock(StructureKind::Building, b).has_value();
    return false;
  }) == PlanStatus::kRunning);
  CHECK_FALSE(on_building);
  CHECK(rig.prod.held() == physics::BlockId{b});

  const std::uint32_t a = rig.world.addBlock(BlockType::A, kCell0);
  CHECK(rig.run(*plan, kLongEnough) == PlanStatus::kAchieved);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, b) == 1);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, a) == 0);
  CHECK(rig.events.events.empty());
}
