#include "run_limits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "collbing/app/simulation.h"
#include "collbing/plans/plan.h"

namespace collbing::app {

core::Turn defaultMaxTurns(const Scenario& scenario) {
  const auto& env = scenario.environment;
  int constructors = 0;
  for (const auto& a : scenario.agents.agents) {
    constructors += (a.has("ACProd") || a.has("BProd")) ? 1 : 0;
  }
  const double blocks = static_cast<double>(env.blocks.size());
  const double side = std::sqrt(env.arena_width * env.arena_height);
  const double scaled = kBaseMaxTurns * (blocks / 7.0) * (side / 20.0) *
                        (4.0 / static_cast<double>(std::max(1, constructors)));
  const double rounded = std::ceil(scaled / 1000.0 - 1e-9) * 1000.0;
  return std::max<core::Turn>(kBaseMaxTurns, static_cast<core::Turn>(std::min(rounded, 1e9)));
}

core::Turn defaultStallTurns() {
  return std::max<core::Turn>(3000, plans::PlanSettings{}.give_up_turns + 1000);
}

namespace detail {

namespace {

using physics::BlockType;
using physics::StructureKind;

/// Distance from `p` to the segment through a structure's cell centres.
double toRow(physics::Vec2 p, const physics::StructureDef& s) {
  const physics::Vec2 a = s.cellCentre(0);
  const physics::Vec2 b = s.cellCentre(s.cell_count - 1);
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

std::string fixed1(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

constexpr std::size_t kListed = 6;

}  // namespace

std::string describeStuck(const physics::World& world, int placed, unsigned types,
                          std::span<const RobotView> robots) {
  const auto& building = world.structure(StructureKind::Building);
  std::vector<std::string> blocks;
  bool need_ac = false, need_b = false;
  int not_placed = 0;
  for (const physics::BlockId b : world.blocks()) {
    const auto cell = world.holder(b) ? std::nullopt : building.cellOf(world.blockPosition(b));
    if (cell && *cell < placed) {
      continue;
    }
    ++not_placed;
    const BlockType t = world.blockType(b);
    if ((types & (1u << static_cast<unsigned>(t))) == 0) {
      continue;
    }
    need_ac = need_ac || t != BlockType::B;
    need_b = need_b || t == BlockType::B;
    const auto p = world.blockPosition(b);
    blocks.push_back(std::string(physics::blockTypeName(t)) + " block " + std::to_string(b.value) +
                     " at (" + fixed1(p.x) + ", " + fixed1(p.y) + ")" +
                     (world.holder(b) ? " held" : "") + (world.identified(b) ? "" : " not found"));
  }
  std::vector<std::string> movers;
  for (const RobotView& r : robots) {
    if ((need_ac && r.ac_prod) || (need_b && r.b_prod)) {
      movers.push_back(r.name + " " + (r.failed ? "failed" : r.task.empty() ? "idle" : r.task));
    }
  }
  const auto list = [](const std::vector<std::string>& v) {
    std::string out;
    for (std::size_t i = 0; i < v.size() && i < kListed; ++i) {
      out += (i == 0 ? "" : ", ") + v[i];
    }
    if (v.size() > kListed) {
      out += " and " + std::to_string(v.size() - kListed) + " more";
    }
    return out;
  };
  std::string out = std::to_string(not_placed) + " of " + std::to_string(world.blockCount()) +
                    " blocks not in place";
  if (!blocks.empty()) {
    out += ": " + list(blocks);
  }
  out += "; robots that can move them: " + (movers.empty() ? std::string("none") : list(movers));
  return out;
}

ProgressWatch::ProgressWatch(const physics::World& world, core::Turn window)
    : window_(window), last_progress_(world.turn()), area_(world.environment().search_area) {
  for (const physics::BlockId b : world.blocks()) {
    best_.push_back(potential(world, b));
    identified_ += world.identified(b) ? 1 : 0;
  }
  cols_ = std::max(1, static_cast<int>(std::ceil(area_.width() / kSquare)));
  rows_ = std::max(1, static_cast<int>(std::ceil(area_.height() / kSquare)));
}

double ProgressWatch::potential(const physics::World& world, physics::BlockId block) const {
  const auto& building = world.structure(StructureKind::Building);
  const physics::Vec2 p = world.blockPosition(block);
  if (!world.holder(block) && building.cellOf(p)) {
    return 0.0;
  }
  const BlockType t = world.blockType(block);
  if (t == BlockType::A) {
    return toRow(p, building);
  }
  const auto& tower =
      world.structure(t == BlockType::B ? StructureKind::BTower : StructureKind::CTower);
  if (!world.holder(block) && tower.cellOf(p)) {
    return toRow(p, building);
  }
  return toRow(p, tower) + toRow(tower.cellCentre(0), building);
}

void ProgressWatch::taskState(const core::TaskId& task, core::TaskState state, core::Turn now) {
  unsigned& bits = seen_[task.value];
  const unsigned bit = 1u << static_cast<unsigned>(state);
  if ((bits & bit) == 0) {
    bits |= bit;
    last_progress_ = now;
  }
}

void ProgressWatch::searchStarted(std::size_t robot) {
  if (swept_.size() <= robot) {
    swept_.resize(robot + 1);
  }
  swept_[robot].assign(static_cast<std::size_t>(cols_ * rows_), false);
}

void ProgressWatch::searching(std::size_t robot, physics::Vec2 p, core::Turn now) {
  if (swept_.size() <= robot || swept_[robot].empty()) {
    searchStarted(robot);
  }
  const int col = static_cast<int>(std::floor((p.x - area_.min.x) / kSquare));
  const int row = static_cast<int>(std::floor((p.y - area_.min.y) / kSquare));
  if (col < 0 || col >= cols_ || row < 0 || row >= rows_) {
    return;
  }
  std::vector<bool>& swept = swept_[robot];
  const auto square = static_cast<std::size_t>(row * cols_ + col);
  if (!swept[square]) {
    swept[square] = true;
    last_progress_ = now;
  }
}

bool ProgressWatch::stalled(const physics::World& world, int placed, int achieved) {
  const core::Turn now = world.turn();
  bool progress = placed > placed_ || achieved > achieved_;
  placed_ = std::max(placed_, placed);
  achieved_ = std::max(achieved_, achieved);
  if (now % kBlockPeriod == 0) {
    int identified = 0;
    for (const physics::BlockId b : world.blocks()) {
      identified += world.identified(b) ? 1 : 0;
      double& best = best_[b.value];
      if (best == 0.0) {
        continue;  // in place: nothing left to gain
      }
      const double v = potential(world, b);
      if (v < best - 0.5) {
        best = v;
        progress = true;
      }
    }
    if (identified > identified_) {
      identified_ = identified;
      progress = true;
    }
  }
  if (progress) {
    last_progress_ = now;
  }
  return window_ > 0 && now - last_progress_ >= window_;
}

}  // namespace detail
}  // namespace collbing::app
