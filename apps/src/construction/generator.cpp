#include "collbing/app/construction/generator.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <sstream>
#include <vector>

#include "application.h"
#include "collbing/app/construction/vocabulary.h"
#include "collbing/capabilities/default_configs.h"
#include "collbing/configio/numbers.h"
#include "collbing/core/random.h"

namespace collbing::app {

namespace {

namespace ph = physics;
using ph::Rect;
using ph::Vec2;

/// The type `name` of `agents` (one the file declares); an empty type when there is none.
const caps::AgentType& typeNamed(const caps::AgentsConfig& agents, std::string_view name) {
  static const caps::AgentType kNone;
  for (const caps::AgentType& t : agents.types) {
    if (t.name == name) {
      return t;
    }
  }
  return kNone;
}

constexpr int kAttempts = 20000;  // draws per block, robot or structure before giving up
constexpr double kPi = 3.14159265358979323846;

std::string num(double v) {
  return configio::formatExact(v);
}

double mm(double v) {
  return std::round(v * 1000.0) / 1000.0;
}

/// Distance from `p` to the rectangle (0 inside).
double distToRect(Vec2 p, const Rect& r) {
  const double dx = std::max({r.min.x - p.x, 0.0, p.x - r.max.x});
  const double dy = std::max({r.min.y - p.y, 0.0, p.y - r.max.y});
  return std::hypot(dx, dy);
}

bool rectsApart(const Rect& a, const Rect& b, double gap) {
  return a.max.x + gap <= b.min.x || b.max.x + gap <= a.min.x || a.max.y + gap <= b.min.y ||
         b.max.y + gap <= a.min.y;
}

/// Points at least `spacing` apart, looked up in a grid of cells of at least `spacing` (and
/// at most about a million cells, however large the arena).
class PointSet {
 public:
  PointSet(double width, double height, double spacing)
      : spacing_(std::max(spacing, std::sqrt(width * height / 1e6))),
        nx_(static_cast<int>(width / spacing_) + 2),
        ny_(static_cast<int>(height / spacing_) + 2),
        cells_(static_cast<std::size_t>(nx_) * ny_) {}
  bool clear(Vec2 p, double spacing) const {
    const int cx = cellX(p), cy = cellY(p);
    const int reach = static_cast<int>(std::ceil(spacing / spacing_));
    for (int y = std::max(0, cy - reach); y <= std::min(ny_ - 1, cy + reach); ++y) {
      for (int x = std::max(0, cx - reach); x <= std::min(nx_ - 1, cx + reach); ++x) {
        for (const Vec2& o : cells_[static_cast<std::size_t>(y) * nx_ + x]) {
          if (std::hypot(o.x - p.x, o.y - p.y) < spacing) {
            return false;
          }
        }
      }
    }
    return true;
  }
  void add(Vec2 p) { cells_[static_cast<std::size_t>(cellY(p)) * nx_ + cellX(p)].push_back(p); }

 private:
  int cellX(Vec2 p) const { return std::clamp(static_cast<int>(p.x / spacing_), 0, nx_ - 1); }
  int cellY(Vec2 p) const { return std::clamp(static_cast<int>(p.y / spacing_), 0, ny_ - 1); }
  double spacing_;
  int nx_, ny_;
  std::vector<std::vector<Vec2>> cells_;
};

/// The floor a structure keeps free: its cells, a margin around them and the delivery lane on
/// its open side.
Rect keepOut(const ph::StructureDef& st, const GeneratorClearances& c) {
  const Vec2 a = st.cellCentre(0);
  const Vec2 b = st.cellCentre(st.cell_count - 1);
  const double h = 0.5 * st.cell_size + c.structure_margin;
  Rect r{{std::min(a.x, b.x) - h, std::min(a.y, b.y) - h},
         {std::max(a.x, b.x) + h, std::max(a.y, b.y) + h}};
  const Vec2 n = st.approach_normal;
  if (n.x < -0.5) {
    r.min.x -= c.approach_lane;
  } else if (n.x > 0.5) {
    r.max.x += c.approach_lane;
  } else if (n.y < -0.5) {
    r.min.y -= c.approach_lane;
  } else {
    r.max.y += c.approach_lane;
  }
  return r;
}

struct Builder {
  const GeneratorOptions& o;
  GeneratorClearances c;
  std::array<int, 3> team{};    // searchers, AC, B
  std::array<int, 3> blocks{};  // A, B, C
  ph::EnvironmentDef env;
  caps::AgentsConfig agents;
  std::string error;
  std::vector<Rect> keep_out;
  double top_robot = 0.0;  // highest robot row (rows placement)

  bool fail(std::string why) {
    error = std::move(why);
    return false;
  }

  int totalBlocks() const { return blocks[0] + blocks[1] + blocks[2]; }

  /// From the first C cell's centre to the last B cell's centre, along the row.
  double rowSpan() const {
    const double cell = env.zone(construction::kBuilding).cell_size;
    return cell * (std::max(1, blocks[2]) - 1) + 2.75 + cell * (totalBlocks() - 1) + 2.75 +
           cell * (std::max(1, blocks[1]) - 1);
  }

  bool sizes() {
    if (o.team) {
      team = *o.team;
      for (int n : team) {
        if (n < 0) {
          return fail("--team: robot counts must not be negative");
        }
      }
    } else {
      if (o.robots < 1) {
        return fail("--robots must be at least 1");
      }
      const int base = o.robots / 3, rem = o.robots % 3;
      team = {base, base + (rem >= 1 ? 1 : 0), base + (rem == 2 ? 1 : 0)};
    }
    const int robots = team[0] + team[1] + team[2];
    if (robots < 1) {
      return fail("the team has no robots");
    }
    const double s = robots / 6.0;
    if (o.blocks) {
      blocks = *o.blocks;
    } else {
      blocks = {static_cast<int>(std::lround(3 * s)), static_cast<int>(std::lround(2 * s)),
                static_cast<int>(std::lround(2 * s))};
    }
    for (int n : blocks) {
      if (n < 0) {
        return fail("--blocks: block counts must not be negative");
      }
    }
    if (totalBlocks() < 1) {
      return fail("there must be at least one block");
    }
    if ((blocks[0] > 0 || blocks[2] > 0) && team[1] == 0) {
      return fail("A and C blocks need at least one ACAgent (the team has none)");
    }
    if (blocks[1] > 0 && team[2] == 0) {
      return fail("B blocks need at least one BAgent (the team has none)");
    }
    const double row_end = 4.0 + rowSpan() + 0.25;
    if (o.arena) {
      env.arena_width = (*o.arena)[0];
      env.arena_height = (*o.arena)[1];
      if (!(env.arena_width > 0.0 && env.arena_height > 0.0)) {
        return fail("--arena: width and height must be positive");
      }
    } else {
      // 400 m² per 6 robots (the default's density), square unless the row needs more width.
      const double side = 20.0 * std::sqrt(s);
      const double width = std::max(side, row_end + 4.0);
      env.arena_width = width;
      env.arena_height = side * side / width;
    }
    if (o.layout != StructureLayout::kScattered && env.arena_width < row_end + 4.0) {
      return fail("the structure row (" + std::to_string(totalBlocks()) + " building cells and " +
                  "the two towers) needs an arena at least " + num(mm(row_end + 4.0)) +
                  " m wide; it is " + num(env.arena_width) + " m");
    }
    return true;
  }

  void rowAt(double x0, double y) {
    const double cell = env.zone(construction::kBuilding).cell_size;
    const auto row = [&](ph::StructureDef& st, double x, int cells) {
      st.origin = {x, y};
      st.direction = {1.0, 0.0};
      st.approach_normal = {0.0, -1.0};
      st.cell_count = cells;
      return x + cell * (cells - 1);
    };
    double x = row(env.zone(construction::kCTower), x0, std::max(1, blocks[2]));
    x = row(env.zone(construction::kBuilding), x + 2.25 + 0.5, totalBlocks());
    row(env.zone(construction::kBTower), x + 2.25 + 0.5, std::max(1, blocks[1]));
  }

  bool structures(core::Rng& rng) {
    if (o.layout == StructureLayout::kRow) {
      rowAt(4.0, env.arena_height - 2.5);
    } else if (o.layout == StructureLayout::kMiddle) {
      rowAt((env.arena_width - rowSpan()) / 2.0, env.arena_height / 2.0);
    } else {
      ph::StructureDef* order[3] = {&env.zone(construction::kBuilding),
                                    &env.zone(construction::kBTower),
                                    &env.zone(construction::kCTower)};
      const int cells[3] = {totalBlocks(), std::max(1, blocks[1]), std::max(1, blocks[2])};
      const Vec2 normals[4] = {{0.0, -1.0}, {1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0}};
      const double floor_y = o.placement == Placement::kRows ? top_robot + 1.0 : 1.0;
      std::vector<Rect> placed;
      for (int k = 0; k < 3; ++k) {
        ph::StructureDef& st = *order[k];
        st.cell_count = cells[k];
        bool ok = false;
        for (int attempt = 0; attempt < kAttempts && !ok; ++attempt) {
          const Vec2 n = normals[rng.below(4)];
          st.approach_normal = n;
          st.direction = {-n.y, n.x};
          st.origin = {mm(rng.uniform(0.0, env.arena_width)),
                       mm(rng.uniform(0.0, env.arena_height))};
          const Rect r = keepOut(st, c);
          ok = r.min.x >= 1.0 && r.min.y >= floor_y && r.max.x <= env.arena_width - 1.0 &&
               r.max.y <= env.arena_height - 1.0;
          for (const Rect& p : placed) {
            ok = ok && rectsApart(r, p, 1.0);
          }
        }
        if (!ok) {
          return fail(
              "the three structures do not fit the arena apart from each other; make "
              "it larger or use --layout row");
        }
        placed.push_back(keepOut(st, c));
      }
    }
    for (const auto* st : {&env.zone(construction::kBuilding), &env.zone(construction::kBTower),
                           &env.zone(construction::kCTower)}) {
      keep_out.push_back(keepOut(*st, c));
    }
    return true;
  }

  caps::AgentDef agent(int k, int i) const {
    static const char* kinds[3] = {"searcher", "ac", "b"};
    static const char* types[3] = {"SearcherAgent", "ACAgent", "BAgent"};
    caps::AgentDef a;
    a.name = std::string(kinds[k]) + std::to_string(i + 1);
    a.type = types[k];
    a.heading = 1.5708;
    a.capabilities = typeNamed(agents, a.type).capabilities;
    return a;
  }

  /// Robots in rows from the south wall, 1.2 m apart: searchers, then A/C, then B.
  bool robotRows() {
    const int per_row = static_cast<int>((env.arena_width - 2.0) / 1.2);
    if (per_row < 1) {
      return fail("the arena is too narrow for a row of robots");
    }
    for (int k = 0; k < 3; ++k) {
      for (int i = 0; i < team[k]; ++i) {
        const int idx = static_cast<int>(agents.agents.size());
        caps::AgentDef a = agent(k, i);
        a.position = {1.5 + 1.2 * (idx % per_row), 1.0 + 1.2 * (idx / per_row)};
        top_robot = std::max(top_robot, a.position.y);
        agents.agents.push_back(std::move(a));
      }
    }
    if (top_robot + 3.0 > env.arena_height) {
      return fail("the robots' rows fill the arena; make it larger");
    }
    return true;
  }

  bool freeOfStructures(Vec2 p, double clearance) const {
    for (const Rect& r : keep_out) {
      if (distToRect(p, r) < clearance) {
        return false;
      }
    }
    return true;
  }

  bool freeOfObstacles(Vec2 p, double clearance) const {
    for (const Rect& r : env.obstacles) {
      if (distToRect(p, r) < clearance) {
        return false;
      }
    }
    return true;
  }

  /// Boxes at random, each obstacle_gap from the walls, the keep-outs, the robots' rows and each
  /// other: the free floor stays one connected region with passages a carrying robot fits
  /// through, so every block (kept block_obstacle from every box) stays reachable.
  bool obstacles() {
    if (o.obstacles < 0) {
      return fail("--obstacles must not be negative");
    }
    core::Rng rng(core::Rng::deriveSeed(o.seed, "scenario_obstacles"));
    const double g = c.obstacle_gap;
    const double floor_y = o.placement == Placement::kRows ? top_robot + env.robots.radius : 0.0;
    for (int i = 0; i < o.obstacles; ++i) {
      bool ok = false;
      for (int attempt = 0; attempt < kAttempts && !ok; ++attempt) {
        const double w = mm(rng.uniform(c.obstacle_min, c.obstacle_max));
        const double h = mm(rng.uniform(c.obstacle_min, c.obstacle_max));
        const double x0 = g, x1 = env.arena_width - g - w;
        const double y0 = floor_y + g, y1 = env.arena_height - g - h;
        if (x1 < x0 || y1 < y0) {
          continue;
        }
        const Vec2 lo{mm(rng.uniform(x0, x1)), mm(rng.uniform(y0, y1))};
        const Rect box{lo, {lo.x + w, lo.y + h}};
        ok = box.max.x <= env.arena_width - g && box.max.y <= env.arena_height - g &&
             box.min.y >= floor_y + g;
        for (const Rect& r : keep_out) {
          ok = ok && rectsApart(box, r, g);
        }
        for (const Rect& r : env.obstacles) {
          ok = ok && rectsApart(box, r, g);
        }
        if (ok) {
          env.obstacles.push_back(box);
        }
      }
      if (!ok) {
        return fail("only " + std::to_string(i) + " of " + std::to_string(o.obstacles) +
                    " obstacles fit the free floor (" + num(g) +
                    " m from the walls, the structures, the robots' rows and each other); make "
                    "the arena larger or ask for fewer");
      }
    }
    return true;
  }

  /// The bench family (row layout, robots in rows): blocks uniform in the band between the
  /// robots and the row, as bench/mission_bench has always drawn them.
  bool benchBlocks() {
    const double width = env.arena_width, height = env.arena_height;
    const double y_row = env.zone(construction::kBuilding).origin.y;
    const double y0 = std::max(0.125 * height, top_robot + 1.5);
    const double y1 = std::min(0.75 * height, y_row - 2.0);
    if (y1 - y0 < 1.5) {
      return fail(
          "no room for blocks between the robots and the structures; make the arena "
          "larger");
    }
    env.search_area = {{0.05 * width, y0}, {0.95 * width, y1}};
    // The stream's name is the bench's, so that its figures stay reproducible.
    core::Rng rng(core::Rng::deriveSeed(o.seed, "mission_bench_blocks"));
    return placeBlocks(
        [&] {
          return Vec2{rng.uniform(0.05 * width + 0.5, 0.95 * width - 0.5),
                      rng.uniform(y0 + 0.5, y1 - 0.5)};
        },
        // In arenas narrower than 20 m the 5% margin is less than the wall clearance.
        [&](Vec2 p) {
          return p.x >= c.block_wall && p.x <= width - c.block_wall &&
                 freeOfObstacles(p, c.block_obstacle);
        });
  }

  /// Places every block at the first of up to kAttempts points from `draw` that `fits` and
  /// keeps the block-to-block clearance; refuses at the first block that finds none.
  template <class Draw, class Fits>
  bool placeBlocks(Draw draw, Fits fits) {
    PointSet set(env.arena_width, env.arena_height, 1.0);
    for (int i = 0; i < totalBlocks(); ++i) {
      ph::BlockDef b;
      b.kind = typeOf(i);
      bool ok = false;
      for (int attempt = 0; attempt < kAttempts && !ok; ++attempt) {
        const Vec2 p = draw();
        if (fits(p) && set.clear(p, c.block_block)) {
          b.position = p;
          set.add(p);
          ok = true;
        }
      }
      if (!ok) {
        return tooMany(i);
      }
      env.blocks.push_back(b);
    }
    return true;
  }

  construction::BlockType typeOf(int i) const {
    return i < blocks[0] ? construction::BlockType::A
                         : (i < blocks[0] + blocks[1] ? construction::BlockType::B
                                                      : construction::BlockType::C);
  }

  bool tooMany(int placed) {
    return fail("only " + std::to_string(placed) + " of " + std::to_string(totalBlocks()) +
                " blocks fit the free floor (" + num(c.block_block) + " m apart, " +
                num(c.block_wall) + " m from the walls, clear of the structures and their " +
                "delivery lanes); make the arena larger or ask for fewer blocks");
  }

  /// Blocks anywhere on the free floor (above the robots' rows with rows placement).
  bool randomBlocks() {
    const double width = env.arena_width, height = env.arena_height;
    const double lo_y =
        o.placement == Placement::kRows ? std::max(c.block_wall, top_robot + 1.5) : c.block_wall;
    env.search_area = {{1.0, o.placement == Placement::kRows ? lo_y - 0.5 : 1.0},
                       {width - 1.0, height - 1.0}};
    if (width - 2 * c.block_wall <= 0.0 || height - c.block_wall - lo_y <= 0.0) {
      return tooMany(0);
    }
    core::Rng rng(core::Rng::deriveSeed(o.seed, "scenario_blocks"));
    const double half = 0.5 * env.block_settings.size;
    return placeBlocks(
        [&] {
          return Vec2{mm(rng.uniform(c.block_wall, width - c.block_wall)),
                      mm(rng.uniform(lo_y, height - c.block_wall))};
        },
        [&](Vec2 p) {
          return freeOfStructures(p, half + 0.1) && freeOfObstacles(p, c.block_obstacle);
        });
  }

  /// Robots anywhere on the free floor, clear of blocks, structures and each other.
  bool randomRobots() {
    const double width = env.arena_width, height = env.arena_height;
    core::Rng rng(core::Rng::deriveSeed(o.seed, "scenario_robots"));
    PointSet robots(width, height, 1.0);
    PointSet blocks_set(width, height, 1.0);
    for (const auto& b : env.blocks) {
      blocks_set.add(b.position);
    }
    for (int k = 0; k < 3; ++k) {
      for (int i = 0; i < team[k]; ++i) {
        caps::AgentDef a = agent(k, i);
        bool ok = false;
        for (int attempt = 0; attempt < kAttempts && !ok; ++attempt) {
          const Vec2 p{mm(rng.uniform(c.robot_wall, width - c.robot_wall)),
                       mm(rng.uniform(c.robot_wall, height - c.robot_wall))};
          if (freeOfStructures(p, env.robots.radius) && freeOfObstacles(p, c.robot_obstacle) &&
              robots.clear(p, c.robot_robot) && blocks_set.clear(p, c.robot_block)) {
            a.position = p;
            a.heading = std::round(rng.uniform(-kPi, kPi) * 10000.0) / 10000.0;
            robots.add(p);
            ok = true;
          }
        }
        if (!ok) {
          return fail("only " + std::to_string(agents.agents.size()) + " robots fit the free " +
                      "floor beside the blocks; make the arena larger");
        }
        agents.agents.push_back(std::move(a));
      }
    }
    return true;
  }

  bool robotsClearOfStructures() {
    for (const auto& a : agents.agents) {
      if (!freeOfStructures(a.position, env.robots.radius)) {
        return fail("robot " + a.name + " would start on a structure; make the arena larger");
      }
    }
    return true;
  }

  bool build() {
    const auto base_env = ph::parseEnvironment(caps::defaultEnvironmentXml(), "<built-in>",
                                               construction::environmentVocabulary());
    const auto base_agents = detail::parseAgentsOf(*detail::makeApplication("construction"),
                                                   caps::defaultAgentsXml(), "<built-in>");
    if (!base_env.environment || !base_agents.agents) {
      return fail("the built-in scenario does not load");
    }
    env = *base_env.environment;
    agents = *base_agents.agents;
    agents.agents.clear();
    env.blocks.clear();
    if (!sizes()) {
      return false;
    }
    env.name = "generated";
    env.seed = o.seed;
    core::Rng structure_rng(core::Rng::deriveSeed(o.seed, "scenario_structures"));
    if (o.placement == Placement::kRows) {
      if (!robotRows() || !structures(structure_rng) || !robotsClearOfStructures() ||
          !obstacles()) {
        return false;
      }
      return o.layout == StructureLayout::kRow ? benchBlocks() : randomBlocks();
    }
    return structures(structure_rng) && obstacles() && randomBlocks() && randomRobots();
  }
};

void attr(std::ostringstream& out, const char* name, double v) {
  out << ' ' << name << "=\"" << num(v) << '"';
}

void structureXml(std::ostringstream& out, const char* tag, const ph::StructureDef& s) {
  out << "  <" << tag;
  attr(out, "x", s.origin.x);
  attr(out, "y", s.origin.y);
  attr(out, "directionX", s.direction.x);
  attr(out, "directionY", s.direction.y);
  attr(out, "normalX", s.approach_normal.x);
  attr(out, "normalY", s.approach_normal.y);
  attr(out, "cellSize", s.cell_size);
  out << " cells=\"" << s.cell_count << "\"/>\n";
}

std::string xmlComment(std::string_view text) {
  std::string t(text);
  for (std::size_t i = t.find("--"); i != std::string::npos; i = t.find("--", i)) {
    t.replace(i, 2, "- -");
  }
  return t;
}

}  // namespace

GeneratorResult generateScenario(const GeneratorOptions& options) {
  GeneratorResult out;
  Builder b{options, {}, {}, {}, {}, {}, {}, {}, 0.0};
  if (!b.build()) {
    out.error = b.error;
    return out;
  }
  // The files must load as written: check them as the loaders will.
  const auto d = caps::checkAgainstEnvironment(b.agents, b.env, "agents.xml");
  if (!d.ok()) {
    out.error = "the generated scenario is inconsistent (a bug): " + d.str();
    return out;
  }
  out.scenario = GeneratedScenario{std::move(b.env), std::move(b.agents)};
  return out;
}

std::string environmentXml(const physics::EnvironmentDef& e, std::string_view comment) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  if (!comment.empty()) {
    out << "<!-- " << xmlComment(comment) << " -->\n";
  }
  out << "<environment name=\"" << e.name << "\" seed=\"" << e.seed << "\">\n";
  out << "  <arena";
  attr(out, "width", e.arena_width);
  attr(out, "height", e.arena_height);
  attr(out, "wallThickness", e.wall_thickness);
  out << "/>\n  <physics";
  attr(out, "turnSeconds", e.physics.turn_seconds);
  out << " stepsPerTurn=\"" << e.physics.steps_per_turn << "\" velocityIterations=\""
      << e.physics.velocity_iterations << "\" positionIterations=\""
      << e.physics.position_iterations << '"';
  attr(out, "gravity", e.physics.gravity);
  out << "/>\n  <robots";
  attr(out, "radius", e.robots.radius);
  attr(out, "maxSpeed", e.robots.max_speed);
  attr(out, "density", e.robots.density);
  attr(out, "friction", e.robots.friction);
  out << "/>\n  <blocks";
  attr(out, "size", e.block_settings.size);
  attr(out, "density", e.block_settings.density);
  attr(out, "groundFriction", e.block_settings.ground_friction);
  attr(out, "friction", e.block_settings.friction);
  out << ">\n";
  for (const auto& b : e.blocks) {
    out << "    <block type=\"" << construction::blockTypeName(b.kind) << '"';
    attr(out, "x", b.position.x);
    attr(out, "y", b.position.y);
    if (b.angle != 0.0) {
      attr(out, "angle", b.angle);
    }
    out << "/>\n";
  }
  out << "  </blocks>\n  <searchArea";
  attr(out, "x", e.search_area.min.x);
  attr(out, "y", e.search_area.min.y);
  attr(out, "width", e.search_area.width());
  attr(out, "height", e.search_area.height());
  out << "/>\n";
  structureXml(out, "building", e.zone(construction::kBuilding));
  structureXml(out, "bTower", e.zone(construction::kBTower));
  structureXml(out, "cTower", e.zone(construction::kCTower));
  for (const auto& box : e.obstacles) {
    // The size in millimetres when that reads back as the same box (as the generator's do).
    const auto side = [](double lo, double hi) {
      return lo + mm(hi - lo) == hi ? mm(hi - lo) : hi - lo;
    };
    out << "  <obstacle";
    attr(out, "x", box.min.x);
    attr(out, "y", box.min.y);
    attr(out, "width", side(box.min.x, box.max.x));
    attr(out, "height", side(box.min.y, box.max.y));
    out << "/>\n";
  }
  out << "</environment>\n";
  return out.str();
}

std::string agentsXml(const caps::AgentsConfig& a, std::string_view comment) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  if (!comment.empty()) {
    out << "<!-- " << xmlComment(comment) << " -->\n";
  }
  const auto& t = a.timing;
  out << "<agents>\n  <timing auctionTimeout=\"" << t.auction_timeout << "\" bidTimeout=\""
      << t.bid_timeout << "\" confirmTimeout=\"" << t.confirm_timeout << "\" achievedTaskCycle=\""
      << t.achieved_task_cycle << "\" execMsgCycle=\"" << t.exec_msg_cycle << "\" commsTimeout=\""
      << t.comms_timeout << '"';
  if (t.achieved_relay != core::AchievedRelay::kEach) {
    out << " achievedRelay=\"" << core::nameOf(t.achieved_relay) << '"';
  }
  out << "/>\n";
  out << "  <communication";
  attr(out, "range", a.radio.range);
  attr(out, "loss", a.radio.loss);
  out << "/>\n  <sensors sonarRays=\"" << a.sensors.sonar_rays << '"';
  attr(out, "sonarRange", a.sensors.sonar_range);
  attr(out, "blobFinderRange", a.sensors.blob_range);
  attr(out, "blobFinderTolerance", a.sensors.blob_tolerance);
  attr(out, "prodReach", a.sensors.prod_reach);
  attr(out, "locationNoise", a.sensors.location_noise);
  attr(out, "headingNoise", a.sensors.heading_noise);
  out << "/>\n";
  for (const auto& type : a.types) {
    out << "  <agentType name=\"" << type.name << "\" capabilities=\"";
    for (std::size_t i = 0; i < type.capabilities.size(); ++i) {
      out << (i > 0 ? " " : "") << type.capabilities[i].name;
    }
    out << "\"/>\n";
  }
  for (const auto& g : a.agents) {
    out << "  <agent name=\"" << g.name << "\" type=\"" << g.type << '"';
    attr(out, "x", g.position.x);
    attr(out, "y", g.position.y);
    attr(out, "heading", g.heading);
    const auto& defaults = typeNamed(a, g.type).capabilities;
    std::vector<std::string> extra;
    for (const auto& c : g.capabilities) {
      const bool is_default = std::find(defaults.begin(), defaults.end(), c) != defaults.end();
      if (!is_default) {
        extra.push_back("    <capability name=\"" + c.name + "\" score=\"" + num(c.score) +
                        "\"/>\n");
      }
    }
    if (extra.empty()) {
      out << "/>\n";
    } else {
      out << ">\n";
      for (const auto& x : extra) {
        out << x;
      }
      out << "  </agent>\n";
    }
  }
  out << "</agents>\n";
  return out.str();
}

std::optional<std::array<int, 3>> parseCounts(std::string_view text) {
  std::array<int, 3> v{};
  std::size_t pos = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t end = text.find(',', pos);
    const std::string_view part =
        text.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
    const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), v[i]);
    if (part.empty() || part.size() > 6 || ec != std::errc() || ptr != part.data() + part.size() ||
        v[i] < 0) {
      return std::nullopt;
    }
    if ((i < 2) != (end != std::string_view::npos)) {
      return std::nullopt;
    }
    pos = end + 1;
  }
  return v;
}

std::optional<std::array<double, 2>> parseArenaSize(std::string_view text) {
  const std::size_t x = text.find('x');
  if (x == std::string_view::npos) {
    return std::nullopt;
  }
  std::array<double, 2> v{};
  const std::string_view parts[2] = {text.substr(0, x), text.substr(x + 1)};
  for (int i = 0; i < 2; ++i) {
    const auto [ptr, ec] = std::from_chars(parts[i].data(), parts[i].data() + parts[i].size(), v[i],
                                           std::chars_format::general);
    if (parts[i].empty() || ec != std::errc() || ptr != parts[i].data() + parts[i].size() ||
        !(v[i] > 0.0) || !(v[i] <= 10000.0)) {
      return std::nullopt;
    }
  }
  return v;
}

std::optional<StructureLayout> parseLayout(std::string_view name) {
  for (auto l : {StructureLayout::kRow, StructureLayout::kMiddle, StructureLayout::kScattered}) {
    if (name == layoutName(l)) {
      return l;
    }
  }
  return std::nullopt;
}

std::optional<Placement> parsePlacement(std::string_view name) {
  for (auto p : {Placement::kRows, Placement::kRandom}) {
    if (name == placementName(p)) {
      return p;
    }
  }
  return std::nullopt;
}

std::string_view layoutName(StructureLayout layout) {
  switch (layout) {
    case StructureLayout::kRow:
      return "row";
    case StructureLayout::kMiddle:
      return "middle";
    case StructureLayout::kScattered:
      return "scattered";
  }
  return "row";
}

std::string_view placementName(Placement placement) {
  return placement == Placement::kRows ? "rows" : "random";
}

std::string describeOptions(const GeneratorOptions& o) {
  std::ostringstream out;
  if (o.team) {
    out << "--team " << (*o.team)[0] << ',' << (*o.team)[1] << ',' << (*o.team)[2];
  } else {
    out << "--robots " << o.robots;
  }
  if (o.blocks) {
    out << " --blocks " << (*o.blocks)[0] << ',' << (*o.blocks)[1] << ',' << (*o.blocks)[2];
  }
  if (o.arena) {
    out << " --arena " << num((*o.arena)[0]) << 'x' << num((*o.arena)[1]);
  }
  out << " --layout " << layoutName(o.layout) << " --placement " << placementName(o.placement);
  if (o.obstacles != 0) {
    out << " --obstacles " << o.obstacles;
  }
  out << " --seed " << o.seed;
  return out.str();
}

}  // namespace collbing::app
