#include "collbing/physics/environment.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <utility>

#include "collbing/base/random.h"
#include "collbing/configio/files.h"
#include "collbing/configio/xml_reader.h"
#include "collbing/physics/grid_index.h"

namespace collbing::physics {
namespace {

using configio::Bounds;
using configio::XmlReader;

constexpr int kMaxPlacementAttempts = 10000;
/// Random positions tried for all <random> blocks together: bounds the time a crowded search
/// area can take (each try tests every placed block and structure cell).
constexpr int kMaxTotalPlacementAttempts = 200000;

const Bounds kCoordinate = Bounds::symmetric(limits::kMaxCoordinate);
const Bounds kAngle = Bounds::symmetric(limits::kMaxAngle);
const Bounds kBodySize = Bounds::in(limits::kMinBodySize, limits::kMaxBodySize);
const Bounds kDensity = Bounds::in(limits::kMinDensity, limits::kMaxDensity);
const Bounds kFriction = Bounds::in(0.0, limits::kMaxFriction);
/// Free space kept around randomly placed blocks, m.
constexpr double kRandomClearance = 0.1;

struct PlacedBlock {
  BlockDef def;
  int line = 0;
};

void readArena(XmlReader& r, const pugi::xml_node& node, EnvironmentDef& env) {
  r.onlyAttributes(node, {"width", "height", "wallThickness"});
  const Bounds side = Bounds::in(limits::kMinArena, limits::kMaxArena);
  env.arena_width = r.real(node, "width", side).value_or(env.arena_width);
  env.arena_height = r.real(node, "height", side).value_or(env.arena_height);
  env.wall_thickness = r.real(node, "wallThickness", env.wall_thickness,
                              Bounds::in(limits::kMinWall, limits::kMaxWall));
}

void readPhysics(XmlReader& r, const pugi::xml_node& node, PhysicsSettings& p) {
  r.onlyAttributes(
      node, {"turnSeconds", "stepsPerTurn", "velocityIterations", "positionIterations", "gravity"});
  p.turn_seconds = r.real(node, "turnSeconds", p.turn_seconds,
                          Bounds::in(limits::kMinTurnSeconds, limits::kMaxTurnSeconds));
  p.steps_per_turn = static_cast<int>(r.integer(node, "stepsPerTurn", p.steps_per_turn, 1, 1000));
  p.velocity_iterations =
      static_cast<int>(r.integer(node, "velocityIterations", p.velocity_iterations, 1, 100));
  p.position_iterations =
      static_cast<int>(r.integer(node, "positionIterations", p.position_iterations, 1, 100));
  p.gravity = r.real(node, "gravity", p.gravity, Bounds::in(0.0, limits::kMaxGravity));
}

void readRobots(XmlReader& r, const pugi::xml_node& node, RobotSettings& s) {
  r.onlyAttributes(node, {"radius", "maxSpeed", "density", "friction"});
  s.radius = r.real(node, "radius", s.radius, kBodySize);
  s.max_speed = r.real(node, "maxSpeed", s.max_speed, Bounds::positiveUpTo(limits::kMaxSpeed));
  s.density = r.real(node, "density", s.density, kDensity);
  s.friction = r.real(node, "friction", s.friction, kFriction);
}

/// "A", "A or B", "A, B or C", ...
std::string alternatives(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) {
      out += i + 1 == names.size() ? " or " : ", ";
    }
    out += names[i];
  }
  return out;
}

std::optional<ObjectKind> readType(XmlReader& r, const pugi::xml_node& node,
                                   const EnvironmentVocabulary& vocabulary) {
  const std::optional<std::string> name = r.text(node, "type");
  if (!name) {
    return std::nullopt;
  }
  for (std::size_t i = 0; i < vocabulary.kinds.size(); ++i) {
    if (vocabulary.kinds[i] == *name) {
      return ObjectKind{static_cast<std::uint8_t>(i)};
    }
  }
  r.error(node,
          "unknown block type '" + *name + "' (expected " + alternatives(vocabulary.kinds) + ")");
  return std::nullopt;
}

struct RandomRequest {
  ObjectKind type;
  int count;
  int line;
};

void readBlocks(XmlReader& r, const pugi::xml_node& node, const EnvironmentVocabulary& vocabulary,
                EnvironmentDef& env, std::vector<PlacedBlock>& fixed,
                std::vector<RandomRequest>& random) {
  r.onlyAttributes(node, {"size", "density", "groundFriction", "friction"});
  BlockSettings& s = env.block_settings;
  s.size = r.real(node, "size", s.size, kBodySize);
  s.density = r.real(node, "density", s.density, kDensity);
  s.ground_friction = r.real(node, "groundFriction", s.ground_friction, kFriction);
  s.friction = r.real(node, "friction", s.friction, kFriction);
  for (const pugi::xml_node child : node.children()) {
    if (child.type() != pugi::node_element) {
      continue;
    }
    const std::string_view name = child.name();
    if (name == "block") {
      r.onlyAttributes(child, {"type", "x", "y", "angle"});
      const std::optional<ObjectKind> type = readType(r, child, vocabulary);
      const std::optional<double> x = r.real(child, "x", kCoordinate);
      const std::optional<double> y = r.real(child, "y", kCoordinate);
      const double angle = r.real(child, "angle", 0.0, kAngle);
      if (type && x && y) {
        fixed.push_back({{*type, {*x, *y}, angle}, r.line(child)});
      }
    } else if (name == "random") {
      r.onlyAttributes(child, {"type", "count"});
      const std::optional<ObjectKind> type = readType(r, child, vocabulary);
      const std::optional<std::int64_t> count = r.integer(child, "count", 1, limits::kMaxBlocks);
      if (type && count) {
        random.push_back({*type, static_cast<int>(*count), r.line(child)});
      }
    } else {
      r.error(child, "unknown element inside <blocks> (expected <block> or <random>)");
    }
  }
}

/// An axis-aligned rectangle given as x, y (its lower-left corner), width and height; nothing
/// when an attribute is missing or out of bounds (each problem reported).
std::optional<Rect> readRect(XmlReader& r, const pugi::xml_node& node) {
  r.onlyAttributes(node, {"x", "y", "width", "height"});
  const std::optional<double> x = r.real(node, "x", kCoordinate);
  const std::optional<double> y = r.real(node, "y", kCoordinate);
  const std::optional<double> w = r.real(node, "width", Bounds::positiveUpTo(limits::kMaxArena));
  const std::optional<double> h = r.real(node, "height", Bounds::positiveUpTo(limits::kMaxArena));
  if (!(x && y && w && h)) {
    return std::nullopt;
  }
  return Rect{{*x, *y}, {*x + *w, *y + *h}};
}

void readSearchArea(XmlReader& r, const pugi::xml_node& node, EnvironmentDef& env) {
  if (const auto area = readRect(r, node)) {
    env.search_area = *area;
  }
}

void readObstacle(XmlReader& r, const pugi::xml_node& node, EnvironmentDef& env) {
  if (const auto read = readRect(r, node)) {
    const Rect box = *read;
    if (!(env.arena().contains(box.min) && env.arena().contains(box.max))) {
      r.error(node, "must lie inside the arena");
    }
    env.obstacles.push_back(box);
  }
}

/// True when the interiors of `s` and the axis-aligned `box` intersect (separating axes: x, y
/// and the square's two sides).
bool overlapsBox(const Square& s, const Rect& box) {
  const double c = std::cos(s.angle), n = std::sin(s.angle);
  const Vec2 u{c, n}, v{-n, c};
  const double h = 0.5 * s.size;
  const Vec2 corners[4] = {s.centre + u * h + v * h, s.centre + u * h - v * h,
                           s.centre - u * h + v * h, s.centre - u * h - v * h};
  const Vec2 box_corners[4] = {box.min, {box.max.x, box.min.y}, box.max, {box.min.x, box.max.y}};
  const auto apart = [&](Vec2 axis) {
    double s0 = 1e300, s1 = -1e300, b0 = 1e300, b1 = -1e300;
    for (const Vec2& p : corners) {
      const double d = p.x * axis.x + p.y * axis.y;
      s0 = std::min(s0, d);
      s1 = std::max(s1, d);
    }
    for (const Vec2& p : box_corners) {
      const double d = p.x * axis.x + p.y * axis.y;
      b0 = std::min(b0, d);
      b1 = std::max(b1, d);
    }
    return s1 <= b0 || b1 <= s0;
  };
  return !(apart({1.0, 0.0}) || apart({0.0, 1.0}) || apart(u) || apart(v));
}

/// The obstacles, binned so that a placement check looks only at the ones near a square.
class ObstacleIndex {
 public:
  explicit ObstacleIndex(const std::vector<Rect>& boxes) : boxes_(&boxes), index_(1.0) {
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      index_.add(boxes[i], static_cast<std::uint32_t>(i));
    }
  }
  bool overlaps(const Square& sq) const {
    index_.near(GridIndex::around(sq), near_);
    return std::any_of(near_.begin(), near_.end(),
                       [&](std::uint32_t i) { return overlapsBox(sq, (*boxes_)[i]); });
  }

 private:
  const std::vector<Rect>* boxes_;
  GridIndex index_;
  mutable std::vector<std::uint32_t> near_;
};

/// Squares (blocks or cells) binned for overlap queries; `add` as they become known.
class SquareIndex {
 public:
  explicit SquareIndex(double cell) : index_(std::max(cell, 1e-3)) {}
  void add(const Square& sq) {
    index_.add(GridIndex::around(sq), static_cast<std::uint32_t>(squares_.size()));
    squares_.push_back(sq);
  }
  /// The first square added (in order) whose interior meets `sq`'s, if any.
  std::optional<std::size_t> firstOverlap(const Square& sq) const {
    index_.near(GridIndex::around(sq), near_);
    for (const std::uint32_t i : near_) {
      if (overlaps(sq, squares_[i])) {
        return i;
      }
    }
    return std::nullopt;
  }

 private:
  GridIndex index_;
  std::vector<Square> squares_;
  mutable std::vector<std::uint32_t> near_;
};

/// Reads one structure; `default_cells` is used when the cells attribute is absent.
bool readStructure(XmlReader& r, const pugi::xml_node& node, StructureDef& s) {
  r.onlyAttributes(
      node, {"x", "y", "directionX", "directionY", "normalX", "normalY", "cellSize", "cells"});
  bool ok = true;
  const std::optional<double> x = r.real(node, "x", kCoordinate);
  const std::optional<double> y = r.real(node, "y", kCoordinate);
  ok = ok && x && y;
  if (x && y) {
    s.origin = {*x, *y};
  }
  const Vec2 dir{r.real(node, "directionX", 1.0, kCoordinate),
                 r.real(node, "directionY", 0.0, kCoordinate)};
  if (length(dir) < 1e-9) {
    r.error(node, "direction (directionX, directionY) must not be zero");
    ok = false;
  } else {
    s.direction = normalized(dir);
  }
  // Default normal: the direction turned -90 degrees.
  const Vec2 normal{r.real(node, "normalX", s.direction.y, kCoordinate),
                    r.real(node, "normalY", -s.direction.x, kCoordinate)};
  if (length(normal) < 1e-9) {
    r.error(node, "approach normal (normalX, normalY) must not be zero");
    ok = false;
  } else {
    s.approach_normal = normalized(normal);
    if (std::abs(dot(s.approach_normal, s.direction)) > 1e-6) {
      r.error(node, "approach normal must be perpendicular to the row direction");
      ok = false;
    }
  }
  s.cell_size = r.real(node, "cellSize", s.cell_size, kBodySize);
  s.cell_count = static_cast<int>(r.integer(node, "cells", 0, 1, limits::kMaxCells));
  return ok;
}

}  // namespace

std::optional<ZoneId> EnvironmentDef::findZone(std::string_view zone_name) const {
  for (std::size_t i = 0; i < zones.size(); ++i) {
    if (zones[i].name == zone_name) {
      return ZoneId{static_cast<std::uint32_t>(i)};
    }
  }
  return std::nullopt;
}

int EnvironmentDef::count(ObjectKind kind) const {
  int n = 0;
  for (const BlockDef& b : blocks) {
    n += b.kind == kind ? 1 : 0;
  }
  return n;
}

std::string_view EnvironmentDef::kindName(ObjectKind kind) const {
  return kind.value < kinds.size() ? std::string_view(kinds[kind.value]) : std::string_view("?");
}

EnvironmentLoad parseEnvironment(std::string_view xml, std::string_view filename,
                                 const EnvironmentVocabulary& vocabulary,
                                 std::optional<std::uint64_t> seed) {
  EnvironmentLoad out;
  XmlReader r(xml, filename, out.diagnostics);
  pugi::xml_document doc;
  if (!r.load(doc)) {
    return out;
  }
  const pugi::xml_node root = doc.document_element();
  if (std::string_view(root.name()) != "environment") {
    r.error(root, "the root element must be <environment>");
    return out;
  }
  r.onlyAttributes(root, {"name", "seed"});
  EnvironmentDef env;
  env.kinds = vocabulary.kinds;
  for (const EnvironmentVocabulary::ZoneSpec& z : vocabulary.zones) {
    env.zones.push_back({z.element, StructureDef{}});
  }
  if (const pugi::xml_attribute name = root.attribute("name")) {
    env.name = name.value();
  }
  env.seed = r.unsigned64(root, "seed").value_or(env.seed);
  if (seed) {
    env.seed = *seed;
  }

  std::vector<PlacedBlock> fixed;
  std::vector<RandomRequest> random;
  bool have_arena = false;
  bool have_search_area = false;
  struct StructureSlot {
    std::string element;
    StructureDef* def = nullptr;
    bool seen = false;
    bool ok = false;
    int line = 0;
    pugi::xml_node node;
  };
  std::vector<StructureSlot> slots(vocabulary.zones.size());
  for (std::size_t k = 0; k < slots.size(); ++k) {
    slots[k].element = vocabulary.zones[k].element;
    slots[k].def = &env.zones[k].def;
  }

  std::vector<pugi::xml_node> obstacle_nodes;
  for (const pugi::xml_node child : root.children()) {
    if (child.type() != pugi::node_element) {
      continue;
    }
    const std::string_view name = child.name();
    if (name == "arena") {
      readArena(r, child, env);
      have_arena = true;
    } else if (name == "physics") {
      readPhysics(r, child, env.physics);
    } else if (name == "robots") {
      readRobots(r, child, env.robots);
    } else if (name == "blocks") {
      readBlocks(r, child, vocabulary, env, fixed, random);
    } else if (name == "obstacle") {
      obstacle_nodes.push_back(child);
    } else if (name == "searchArea") {
      readSearchArea(r, child, env);
      have_search_area = true;
    } else {
      bool known = false;
      for (StructureSlot& slot : slots) {
        if (name == slot.element) {
          known = true;
          if (slot.seen) {
            r.error(child, "duplicate element");
          }
          slot.seen = true;
          slot.ok = readStructure(r, child, *slot.def);
          slot.line = r.line(child);
          slot.node = child;
        }
      }
      if (!known) {
        r.error(child, "unknown element");
      }
    }
  }
  if (!have_arena) {
    r.error(root, "missing element <arena>");
  }
  // After the loop: an obstacle must lie inside the arena, wherever <arena> stands.
  for (const pugi::xml_node& node : obstacle_nodes) {
    readObstacle(r, node, env);
  }
  // Box2D moves no body more than kMaxStepTravel in one step: a faster robot would silently
  // be slowed down.
  const double step_travel =
      env.robots.max_speed * env.physics.turn_seconds / env.physics.steps_per_turn;
  if (step_travel > limits::kMaxStepTravel) {
    const pugi::xml_node at = root.child("robots") ? root.child("robots") : root.child("physics");
    r.error(at, "a robot at maxSpeed " + configio::formatNumber(env.robots.max_speed) +
                    " m/s would move " + configio::formatNumber(step_travel) +
                    " m in one physics step (turnSeconds / stepsPerTurn); at most " +
                    configio::formatNumber(limits::kMaxStepTravel) +
                    " m: lower maxSpeed or turnSeconds, or raise stepsPerTurn");
  }
  {
    std::int64_t total = static_cast<std::int64_t>(fixed.size());
    for (const RandomRequest& q : random) {
      total += q.count;
    }
    if (total > limits::kMaxBlocks) {
      r.error(root.child("blocks"), std::to_string(total) + " blocks; at most " +
                                        std::to_string(limits::kMaxBlocks) + " are allowed");
      return out;
    }
  }
  for (const StructureSlot& slot : slots) {
    if (!slot.seen) {
      r.error(root, std::string("missing element <") + slot.element + ">");
    }
  }
  if (!have_search_area) {
    env.search_area = env.arena();
  }

  const Rect arena = env.arena();
  const double size = env.block_settings.size;
  if (have_search_area &&
      !(arena.contains(env.search_area.min) && arena.contains(env.search_area.max))) {
    r.error(root.child("searchArea"), "search area must lie inside the arena");
  }

  // Fixed blocks: inside the arena, no overlap with an earlier block.
  const ObstacleIndex obstacles(env.obstacles);
  std::vector<PlacedBlock> placed;
  SquareIndex placed_squares(2.0 * (size + kRandomClearance));  // parallel to `placed`
  for (const PlacedBlock& b : fixed) {
    const Square sq{b.def.position, size, b.def.angle};
    bool ok = true;
    if (!insideRect(sq, arena)) {
      out.diagnostics.add(r.file(), b.line,
                          "<block>: block at (" + configio::formatNumber(b.def.position.x) + ", " +
                              configio::formatNumber(b.def.position.y) +
                              ") is not entirely inside the arena");
      ok = false;
    }
    if (obstacles.overlaps(sq)) {
      out.diagnostics.add(r.file(), b.line,
                          "<block>: block at (" + configio::formatNumber(b.def.position.x) + ", " +
                              configio::formatNumber(b.def.position.y) + ") overlaps an obstacle");
      ok = false;
    }
    if (const std::optional<std::size_t> other = placed_squares.firstOverlap(sq)) {
      out.diagnostics.add(
          r.file(), b.line,
          "<block>: block overlaps the block at line " + std::to_string(placed[*other].line));
      ok = false;
    }
    if (ok) {
      placed.push_back(b);
      placed_squares.add(sq);
    }
  }

  // Structures: the cell counts default to the number of blocks each one must hold.
  std::vector<int> counts(vocabulary.kinds.size(), 0);
  for (const PlacedBlock& b : fixed) {
    ++counts[b.def.kind.value];
  }
  for (const RandomRequest& q : random) {
    counts[q.type.value] += q.count;
  }
  std::vector<int> needed(slots.size(), 0);
  for (std::size_t k = 0; k < slots.size(); ++k) {
    for (const ObjectKind held : vocabulary.zones[k].holds) {
      needed[k] += counts[held.value];
    }
  }
  bool structures_ok = true;
  for (std::size_t k = 0; k < slots.size(); ++k) {
    StructureSlot& slot = slots[k];
    if (!slot.seen) {
      structures_ok = false;
      continue;
    }
    if (slot.def->cell_count == 0) {
      slot.def->cell_count = std::max(needed[k], 1);
    } else if (slot.def->cell_count < needed[k]) {
      r.error(slot.node, "has " + std::to_string(slot.def->cell_count) + " cells but " +
                             std::to_string(needed[k]) + " blocks must fit in it");
    }
    if (!slot.ok) {
      structures_ok = false;
      continue;
    }
    for (int i = 0; i < slot.def->cell_count; ++i) {
      if (!insideRect(slot.def->cellSquare(i), arena)) {
        r.error(slot.node, "cell " + std::to_string(i) + " lies outside the arena");
        break;
      }
      if (obstacles.overlaps(slot.def->cellSquare(i))) {
        r.error(slot.node, "cell " + std::to_string(i) + " overlaps an obstacle");
        break;
      }
    }
  }
  if (structures_ok) {
    for (std::size_t a = 0; a < slots.size(); ++a) {
      SquareIndex cells_a(slots[a].def->cell_size);
      for (int i = 0; i < slots[a].def->cell_count; ++i) {
        cells_a.add(slots[a].def->cellSquare(i));
      }
      for (std::size_t b = a + 1; b < slots.size(); ++b) {
        bool hit = false;
        for (int j = 0; j < slots[b].def->cell_count && !hit; ++j) {
          hit = cells_a.firstOverlap(slots[b].def->cellSquare(j)).has_value();
        }
        if (hit) {
          r.error(slots[b].node, std::string("cells overlap those of <") + slots[a].element + ">");
        }
      }
    }
  }

  // Random blocks: inside the search area, clear of other blocks and of structure cells.
  if (out.diagnostics.ok()) {
    base::Rng rng(base::Rng::deriveSeed(env.seed, "environment.blocks"));
    const Rect& area = env.search_area;
    const double h = 0.5 * size;
    int budget = kMaxTotalPlacementAttempts;
    double widest_cell = 1e-3;
    for (const Zone& z : env.zones) {
      widest_cell = std::max(widest_cell, z.def.cell_size);
    }
    SquareIndex cells(widest_cell);
    for (const Zone& z : env.zones) {
      for (int i = 0; i < z.def.cell_count; ++i) {
        cells.add(z.def.cellSquare(i));
      }
    }
    // Random blocks' centres are at least size + clearance apart: each needs that square.
    double needed_area = 0.0;
    const double footprint = (size + kRandomClearance) * (size + kRandomClearance);
    for (const RandomRequest& q : random) {
      needed_area += footprint * q.count;
      if (area.width() < size || area.height() < size) {
        out.diagnostics.add(r.file(), q.line, "<random>: the search area is smaller than a block");
        break;
      }
      if (needed_area > area.width() * area.height()) {
        out.diagnostics.add(r.file(), q.line,
                            "<random>: the random blocks, " +
                                configio::formatNumber(kRandomClearance) +
                                " m apart, cannot fit in the search area");
        break;
      }
      bool placed_all = true;
      for (int n = 0; n < q.count && placed_all; ++n) {
        bool done = false;
        for (int attempt = 0; attempt < kMaxPlacementAttempts && !done && budget > 0;
             ++attempt, --budget) {
          const Vec2 p{rng.uniform(area.min.x + h, area.max.x - h),
                       rng.uniform(area.min.y + h, area.max.y - h)};
          const Square sq{p, size + 2.0 * kRandomClearance, 0.0};
          if (!placed_squares.firstOverlap(sq) && !cells.firstOverlap(sq) &&
              !obstacles.overlaps(sq)) {
            placed.push_back({{q.type, p, 0.0}, q.line});
            placed_squares.add({p, size, 0.0});
            done = true;
          }
        }
        if (!done) {
          out.diagnostics.add(r.file(), q.line,
                              "<random>: could not place block " + std::to_string(n + 1) + " of " +
                                  std::to_string(q.count) + " in the search area without overlap");
          placed_all = false;
        }
      }
      if (!placed_all) {
        break;  // one report is enough; later requests would only fail the same way
      }
    }
  }

  if (!out.diagnostics.ok()) {
    return out;
  }
  for (const PlacedBlock& b : placed) {
    env.blocks.push_back(b.def);
  }
  out.environment = std::move(env);
  return out;
}

EnvironmentLoad loadEnvironment(const std::string& path, const EnvironmentVocabulary& vocabulary,
                                std::optional<std::uint64_t> seed) {
  EnvironmentLoad out;
  const std::optional<std::string> text =
      configio::readTextFile(path, out.diagnostics, "environment file");
  if (!text) {
    return out;
  }
  return parseEnvironment(*text, path, vocabulary, seed);
}

}  // namespace collbing::physics
