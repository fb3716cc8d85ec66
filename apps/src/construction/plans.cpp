#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "plans.h"

#include "collbing/app/construction/vocabulary.h"
#include "collbing/plans/format.h"
#include "collbing/plans/navigator.h"
#include "collbing/plans/plan.h"

namespace collbing::construction {

namespace {

using namespace collbing::plans;  // NOLINT: the plan interface, written as in plans/
using detail::formatNumber;
using detail::Navigator;
using physics::dist;
using physics::HitKind;
using physics::normalized;

char letter(BlockType t) {
  return static_cast<char>('A' + static_cast<int>(t));
}

// ---------------------------------------------------------------------------------------------
/// Load-scenario (every robot executes it): raises loadA(n), loadB(n), loadC(n) once per object
/// of each type, which creates one Find-object-X goal per object, then is achieved.
class LoadScenarioPlan final : public Plan {
 public:
  explicit LoadScenarioPlan(const PlanEnv& env) : env_(env) {}
  void start(const core::Task&, const PlanArgs&) override { done_ = false; }
  PlanStatus tick() override {
    if (!done_) {
      GoalEventRuns runs;
      for (BlockType t : {BlockType::A, BlockType::B, BlockType::C}) {
        runs.push_back({std::string("load") + letter(t), "n", 1, env_.knowledge->total(t)});
      }
      env_.events->raiseRuns(runs);  // in one go: every replica raises the same runs
      done_ = true;
    }
    return PlanStatus::kAchieved;
  }
  void halt() override {}
  core::Turn estimateRemaining() const override { return 1; }
  std::string_view phase() const override { return "load"; }

 private:
  const PlanEnv& env_;
  bool done_ = false;
};

// ---------------------------------------------------------------------------------------------
/// Find-object-X(n): sweep the search area, look at every block the sonar sees with the blob
/// finder, and raise foundX(object, x, y) for blocks of type X that nobody has identified yet.
/// Task n of the N objects of type X owns sector n of N of the search area (sectorOf): it sweeps
/// its sector first, claiming only blocks there (or in the squares of the sweep it owns, see
/// claims) and reporting every one it sees, and is achieved
/// once the sector is swept if it reported any; otherwise it sweeps on over the whole area and is
/// achieved at its first report. Also achieved as soon as this robot knows that every object of
/// type X has been found (by anyone), since no more can be. The sweep covers the area in squares of
/// kCoverCell: the robot heads for the centre of an unvisited square, marks a square visited
/// once it passes within kSeenFromCentre of its centre (or gives up reaching it, kMaxStalls), and
/// starts over once every square is visited. The next square is the nearest unvisited one, counting
/// each of its unvisited neighbours as kCoverCell / 2 further (so the sweep runs along the edge
/// of what is left, a spiral, rather than leaving pockets to come back for), give or take a
/// random metre and a half (so that searchers spread). One pass over a 28 m square takes about
/// 2,500 turns. A block of type X that someone identified before (the blob finder says so) but
/// that no task this robot knows of covers (MissionKnowledge::covered: no Push/Add-object-X of
/// that object among its goals) was reported by a robot that died at once, or the report was
/// lost: if it is still uncovered kReportAgainTurns after this task first saw it, the task
/// reports it again, where it saw it, and that counts as its report.
class FindObjectPlan final : public Plan {
 public:
  FindObjectPlan(const PlanEnv& env, BlockType type) : env_(env), type_(type), nav_(env) {}
  void start(const core::Task&, const PlanArgs& args) override {
    started_ = env_.caps.clock->turns();
    target_.reset();
    nav_.reset();
    const auto& a = env_.settings.search_area;
    cols_ = std::max(1, static_cast<int>(std::ceil((a.max.x - a.min.x) / kCoverCell)));
    rows_ = std::max(1, static_cast<int>(std::ceil((a.max.y - a.min.y) / kCoverCell)));
    visited_.assign(static_cast<std::size_t>(cols_ * rows_), false);
    stalls_.assign(visited_.size(), 0);
    aside_.reset();
    const auto n = args.integer("n");
    sector_ = n ? sectorOf(static_cast<int>(*n), env_.knowledge->total(type_)) : std::nullopt;
    found_any_ = false;
    unreported_.clear();
    covered_.clear();
  }
  PlanStatus tick() override {
    if (env_.knowledge->found(type_) >= env_.knowledge->total(type_)) {
      nav_.stop();
      return PlanStatus::kAchieved;
    }
    const auto& scan = env_.caps.sonar->scan();
    // The ray hits the block's face: its centre lies about half a block further on (exactly so
    // only for a ray meeting the face square on).
    const auto centreOf = [&](const caps::SonarReading& r) {
      const Vec2 dir{std::cos(r.angle), std::sin(r.angle)};
      return r.point + dir * (env_.settings.block_size * 0.5);
    };
    // Reported: the middle one of the rays that hit the block this turn, which meets it nearest
    // its middle and so most nearly square on.
    const auto reportedCentre = [&](std::uint32_t block) {
      std::vector<Vec2> centres;
      for (const auto& o : scan) {
        if (o.kind == HitKind::Block && o.id == block) {
          centres.push_back(centreOf(o));
        }
      }
      return centres[centres.size() / 2];
    };
    const core::Turn now = env_.caps.clock->turns();
    for (const auto& r : scan) {
      if (r.kind != HitKind::Block) {
        continue;
      }
      const Vec2 centre = centreOf(r);
      if (sector_ && !claims(centre)) {
        continue;  // another searcher's sector: left to it while this one sweeps its own
      }
      const auto seen = env_.caps.blob_finder->identify(centre, type_);
      if (!seen || seen->type != type_) {
        continue;
      }
      const std::uint32_t id = seen->block.value;
      if (seen->newly_identified) {
        report(seen->block, reportedCentre(r.id));
      } else if (!covered_.contains(id) && !unreported_.contains(id)) {
        // Identified by someone before: known to this robot as some task's block, or its
        // report died with its finder or was lost. Watched for kReportAgainTurns.
        if (env_.knowledge->covered(type_, seen->block)) {
          covered_.insert(id);
        } else {
          unreported_.emplace(id, Sighting{reportedCentre(r.id), now});
        }
      }
    }
    // A block that stayed uncovered, as far as this robot heard, for kReportAgainTurns since it
    // saw it: reported again, where it was seen.
    for (auto it = unreported_.begin(); it != unreported_.end();) {
      const caps::BlockId block{it->first};
      if (env_.knowledge->covered(type_, block)) {
        covered_.insert(it->first);
        it = unreported_.erase(it);
      } else if (now - it->second.since >= kReportAgainTurns) {
        report(block, it->second.at);
        it = unreported_.erase(it);
      } else {
        ++it;
      }
    }
    if (found_any_ && (!sector_ || env_.knowledge->found(type_) >= env_.knowledge->total(type_))) {
      nav_.stop();
      return PlanStatus::kAchieved;
    }
    const Vec2 pos = env_.caps.location->position();
    if (const auto c = squareOf(pos); c && dist(pos, squareCentre(*c)) < kSeenFromCentre) {
      visited_[static_cast<std::size_t>(*c)] = true;
    }
    if (aside_) {
      // Stepping aside after a stalled leg; then the same square again.
      if (dist(pos, *aside_) < 0.3 || nav_.stalled()) {
        aside_.reset();
        nav_.reset();
      } else {
        nav_.drive(*aside_, env_.settings.cruise_speed, true);
        return PlanStatus::kRunning;
      }
    }
    if (!target_ || dist(pos, *target_) < 0.3 || nav_.stalled()) {
      if (target_) {
        if (const auto c = squareOf(*target_)) {
          const auto i = static_cast<std::size_t>(*c);
          if (nav_.stalled() && dist(pos, *target_) > kStallSeen && ++stalls_[i] < kMaxStalls) {
            // The way is blocked (an obstacle, robots) short of the square: not swept yet.
            // Step aside, try again.
            aside_ = detail::clampInto(stepAside(pos, *target_), env_.settings.arena, 1.0);
            nav_.reset();
            nav_.drive(*aside_, env_.settings.cruise_speed, true);
            return PlanStatus::kRunning;
          }
          visited_[i] = true;  // reached, or cannot be reached
        }
      }
      target_ = detail::clampInto(nextSquare(pos), env_.settings.arena, 1.0);
      nav_.reset();
      if (found_any_ && !sector_) {
        nav_.stop();
        return PlanStatus::kAchieved;  // its sector swept, and something found there
      }
    }
    nav_.drive(*target_, env_.settings.cruise_speed, true);
    return PlanStatus::kRunning;
  }
  void halt() override { nav_.stop(); }
  core::Turn estimateRemaining() const override {
    // Searching has no known end: a fixed horizon, shrinking as the search goes on.
    const core::Turn elapsed = env_.caps.clock->turns() - started_;
    return std::max<core::Turn>(50, 400 - elapsed);
  }
  std::string_view phase() const override { return "search"; }

 private:
  /// Side of a square of the sweep, m. A robot driving straight sees, with its rays 22.5
  /// degrees apart and 3 m long, every block up to 2.7 m either side of its path; driven through
  /// within kSeenFromCentre of the centre, the whole square is within that.
  static constexpr double kCoverCell = 4.0;
  static constexpr double kSeenFromCentre = 0.7;
  /// A square is passed over (counted as swept) once kMaxStalls legs to it stalled in one pass
  /// (farther than kStallSeen from its centre);
  /// after each earlier one the robot steps kStepAside across the way (kStepBack back) first.
  static constexpr int kMaxStalls = 3;
  /// A leg that stalls within this distance of its square's centre counts as the square's sweep
  /// at once: the robot's sonar covers most of the square from there.
  static constexpr double kStallSeen = 2.0;
  static constexpr double kStepAside = 2.5;
  static constexpr double kStepBack = 0.5;
  /// A block this close outside the sector (its centre as the sonar estimates it, which can be
  /// 0.29 m off) still counts as inside, so that a block on a border is claimed by either side.
  static constexpr double kSectorMargin = 0.5;

  /// Raises foundX(block, at) and remembers the block as covered (its task is in this robot's
  /// own goals from now on).
  void report(caps::BlockId block, Vec2 at) {
    env_.events->raise(std::string("found") + letter(type_),
                       {{"object", std::to_string(block.value)},
                        {"x", formatNumber(at.x)},
                        {"y", formatNumber(at.y)}});
    covered_.insert(block.value);
    found_any_ = true;
  }

  /// Sector `n` (1-based) of `count`: the search area cut into `count` pieces of about equal
  /// area, as square as the area allows (rows of near-equal numbers of columns). Empty when
  /// there is only one piece or `n` is out of range.
  std::optional<physics::Rect> sectorOf(int n, int count) const {
    if (count <= 1 || n < 1 || n > count) {
      return std::nullopt;
    }
    const auto& a = env_.settings.search_area;
    const double w = a.max.x - a.min.x;
    const double h = a.max.y - a.min.y;
    const int rows = std::clamp(static_cast<int>(std::lround(std::sqrt(count * h / w))), 1, count);
    // Row r holds the pieces [first(r), first(r + 1)).
    const auto first = [&](int r) { return r * count / rows; };
    int row = 0;
    while (first(row + 1) < n) {
      ++row;
    }
    const int in_row = first(row + 1) - first(row);
    const int col = n - 1 - first(row);
    const double y0 = a.min.y + h * row / rows;
    const double x0 = a.min.x + w * col / in_row;
    return physics::Rect{{x0, y0}, {x0 + w / in_row, y0 + h / rows}};
  }
  /// Whether a block whose centre is estimated at `p` is this sector task's to claim: it lies
  /// in the sector (or within kSectorMargin of it), or in a square of the sweep that belongs to
  /// the sector. Squares belong to the sector their centre lies in, so a square on a border
  /// reaches up to half a square into the next sector; the blocks there are claimed by the
  /// sweep that drives through that square (the sector they lie in does not sweep it).
  bool claims(Vec2 p) const {
    if (inside(*sector_, p, kSectorMargin)) {
      return true;
    }
    const auto c = squareOf(p);
    return c && inSector(*c);
  }
  static bool inside(const physics::Rect& r, Vec2 p, double margin) {
    return p.x >= r.min.x - margin && p.x <= r.max.x + margin && p.y >= r.min.y - margin &&
           p.y <= r.max.y + margin;
  }
  /// Whether square `c` belongs to the sector: its centre lies in it, or, for a sector too
  /// small to hold a square's centre, it is the square holding the sector's centre.
  bool inSector(int c) const {
    if (inside(*sector_, squareCentre(c), 0.0)) {
      return true;
    }
    const Vec2 mid = (sector_->min + sector_->max) * 0.5;
    const auto own = squareOf(mid);
    return own && *own == c && !inside(*sector_, squareCentre(*own), 0.0);
  }

  Vec2 squareCentre(int c) const {
    const auto& a = env_.settings.search_area;
    return Vec2{std::min(a.min.x + kCoverCell * (c % cols_ + 0.5), a.max.x),
                std::min(a.min.y + kCoverCell * (c / cols_ + 0.5), a.max.y)};
  }
  std::optional<int> squareOf(Vec2 p) const {
    const auto& a = env_.settings.search_area;
    const int col = static_cast<int>(std::floor((p.x - a.min.x) / kCoverCell));
    const int row = static_cast<int>(std::floor((p.y - a.min.y) / kCoverCell));
    if (col < 0 || col >= cols_ || row < 0 || row >= rows_) {
      return std::nullopt;
    }
    return row * cols_ + col;
  }
  /// The centre of the unvisited square nearest `pos` (plus a random 0..2 m each); when every
  /// square is visited, the sweep starts over.
  Vec2 nextSquare(Vec2 pos) {
    if (sector_) {
      bool left = false;
      for (int c = 0; c < cols_ * rows_ && !left; ++c) {
        left = !visited_[static_cast<std::size_t>(c)] && inSector(c);
      }
      if (!left) {
        sector_.reset();  // its own sector swept: from now on the whole area, any block
      }
    }
    if (found_any_ && !sector_) {
      return pos;  // done: tick() reports achievement
    }
    if (std::find(visited_.begin(), visited_.end(), false) == visited_.end()) {
      std::fill(visited_.begin(), visited_.end(), false);
      std::fill(stalls_.begin(), stalls_.end(), 0);
    }
    int best = 0;
    double best_cost = 1e18;
    for (int c = 0; c < cols_ * rows_; ++c) {
      if (visited_[static_cast<std::size_t>(c)] || (sector_ && !inSector(c))) {
        continue;
      }
      const double cost = dist(pos, squareCentre(c)) + 0.5 * kCoverCell * unvisitedAround(c) +
                          env_.rng->uniform(0.0, 1.5);
      if (cost < best_cost) {
        best_cost = cost;
        best = c;
      }
    }
    return squareCentre(best);
  }

  /// Where to step aside to when the leg from `pos` to `target` stalled: kStepAside across the
  /// way (and a little back), to the side where the sonar sees more free room (the summed
  /// distances of the rays on that side; a ray that hits nothing reads its range).
  Vec2 stepAside(Vec2 pos, Vec2 target) const {
    const Vec2 d = target - pos;
    const double len = std::hypot(d.x, d.y);
    const Vec2 dir = len > 1e-9 ? d * (1.0 / len) : Vec2{1.0, 0.0};
    const Vec2 left{-dir.y, dir.x};
    double room_left = 0.0;
    double room_right = 0.0;
    for (const auto& r : env_.caps.sonar->scan()) {
      const double side = std::cos(r.angle) * left.x + std::sin(r.angle) * left.y;
      if (side > 1e-9) {
        room_left += r.distance;
      } else if (side < -1e-9) {
        room_right += r.distance;
      }
    }
    const Vec2 across = room_right > room_left ? left * -1.0 : left;
    return pos + across * kStepAside - dir * kStepBack;
  }

  /// How many of square `c`'s four neighbours in the grid are unvisited.
  int unvisitedAround(int c) const {
    const int col = c % cols_;
    const int row = c / cols_;
    int n = 0;
    for (const auto& [dc, dr] :
         {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
      const int cc = col + dc;
      const int rr = row + dr;
      if (cc >= 0 && cc < cols_ && rr >= 0 && rr < rows_ &&
          !visited_[static_cast<std::size_t>(rr * cols_ + cc)]) {
        ++n;
      }
    }
    return n;
  }

  const PlanEnv& env_;
  BlockType type_;
  Navigator nav_;
  core::Turn started_ = 0;
  std::optional<Vec2> target_;
  int cols_ = 1;
  int rows_ = 1;
  std::vector<bool> visited_;
  /// Stalled legs to each square in this pass over the area (see kMaxStalls).
  std::vector<int> stalls_;
  /// While set: the point the robot steps aside to after a stalled leg, before trying again.
  std::optional<Vec2> aside_;
  /// While set: the part of the search area this task sweeps first, and where it claims blocks.
  std::optional<physics::Rect> sector_;
  bool found_any_ = false;  ///< This task has reported a block.
  /// Where and when this task first saw a block of its type that someone had identified but
  /// that no task it knows of covers, by block id.
  struct Sighting {
    Vec2 at;
    core::Turn since = 0;
  };
  std::map<std::uint32_t, Sighting> unreported_;
  std::set<std::uint32_t> covered_;  ///< Blocks known to be covered by a task (or reported).
};

// ---------------------------------------------------------------------------------------------
/// Push-object-A/B/C and Add-object-B/C: fetch a block and deliver it to the next free cell of a
/// structure. Seek (go to where the block was last seen; search by id if it is not there),
/// approach it from the destination's open side, grab it, carry it to a staging point in front
/// of the cell, wait for the gate (Add: the layers below are complete on the building), dock it
/// onto the cell, drop it, raise the drop event (adjacentB/C for towers), and back off.
class DeliverPlan final : public Plan {
 public:
  struct Config {
    BlockType type;
    caps::ZoneId destination;
    const char* drop_event;  ///< Event raised on drop, or null.
    bool gate;               ///< Wait until every lower layer is complete on the building.
    /// Replace-object-X: the block was knocked out of its building cell after it was placed;
    /// (x, y) is where a sonar saw it, not a tower cell the block is known to lie in.
    bool replace = false;
  };

  DeliverPlan(const PlanEnv& env, Config config) : env_(env), cfg_(config), nav_(env) {}

  void start(const core::Task&, const PlanArgs& args) override {
    started_ = env_.caps.clock->turns();
    phase_ = Phase::kSeek;
    nav_.reset();
    const auto x = args.number("x");
    const auto y = args.number("y");
    const auto object = args.integer("object");
    block_id_ = object ? static_cast<std::uint32_t>(*object) : ~0u;
    estimate_ = Vec2{x.value_or(0.0), y.value_or(0.0)};
    known_ = estimate_;
    seen_ = false;
    side_chosen_ = false;
    valid_ = x && y && object;
    grab_attempts_ = 0;
    regrips_ = 0;
    dock_regrips_ = 0;
    regripped_ = false;
    pushes_ = 0;
    side_ = 0;
    cell_.reset();
    gate_cell_taken_ = false;
    progress_turn_ = started_;
    best_stage_ = -1;
    best_remaining_ = 1e18;
    waiting_ = false;
    estimate_moved_ = false;
    give_up_ = false;
    front_searched_ = false;
    front_.clear();
    displaced_.clear();
  }

  PlanStatus tick() override {
    if (!valid_ || env_.caps.prod == nullptr || !env_.caps.prod->allows(cfg_.type)) {
      return PlanStatus::kUnachievable;
    }
    if (!trackProgress()) {
      halt();
      return PlanStatus::kUnachievable;
    }
    waiting_ = false;
    if (phase_ == Phase::kSeek && (env_.caps.clock->turns() - started_) % 25 == 0) {
      if (const auto cell = placedCell()) {
        // Already in a cell of its layer (a robot that failed while docking it, or one whose
        // drop event was lost, left it there): the goal is achieved without moving it.
        nav_.stop();
        cell_ = *cell;
        raiseDrop();
        return PlanStatus::kAchieved;
      }
      if (onBuilding()) {
        // A tower's block already on the building: its drop event was raised (the Add task
        // that moved it needed it) by a robot that died before its Push task was achieved
        // (central seed 28 of the seed's design, searcher1@543 b1@618). Fetching it back to
        // the tower would undo the Add task for good.
        nav_.stop();
        return PlanStatus::kAchieved;
      }
    }
    lookForDisplaced();
    if (phase_ != Phase::kCarry && phase_ != Phase::kDock && phase_ != Phase::kBackOff &&
        phase_ != Phase::kRegrip && phase_ != Phase::kLift && phase_ != Phase::kPushAside) {
      look();
    }
    switch (phase_) {
      case Phase::kSeek:
        return seek();
      case Phase::kSearch:
        return search();
      case Phase::kApproach:
        return approach();
      case Phase::kGrab:
        return grab();
      case Phase::kLift:
        return lift();
      case Phase::kRegrip:
        return regrip();
      case Phase::kCarry:
        return carry();
      case Phase::kPushAside:
        return pushAside();
      case Phase::kDock:
        return dock();
      case Phase::kBackOff:
        return backOff();
    }
    return PlanStatus::kRunning;
  }

  void halt() override {
    nav_.stop();
    if (env_.caps.prod != nullptr && env_.caps.prod->held()) {
      env_.caps.prod->drop();
    }
  }

  core::Turn estimateRemaining() const override {
    const Vec2 pos = env_.caps.location->position();
    const Vec2 dest = destination().cellCentre(cell_.value_or(0));
    double metres = 0.0;
    switch (phase_) {
      case Phase::kSeek:
      case Phase::kSearch:
      case Phase::kApproach:
      case Phase::kGrab:
        metres = dist(pos, estimate_) + dist(estimate_, dest);
        break;
      case Phase::kLift:
      case Phase::kRegrip:
      case Phase::kCarry:
      case Phase::kPushAside:
      case Phase::kDock:
        metres = dist(pos, dest);
        break;
      case Phase::kBackOff:
        metres = 1.0;
        break;
    }
    const double turns = metres / (env_.settings.cruise_speed * env_.settings.turn_seconds);
    return static_cast<core::Turn>(std::ceil(turns)) + 30;
  }

  std::optional<core::Vec2> objectPosition(core::Vec2 robot) const override {
    if (!valid_) {
      return std::nullopt;
    }
    switch (phase_) {
      case Phase::kSeek:
      case Phase::kSearch:
      case Phase::kApproach:
      case Phase::kGrab:
        return core::Vec2{estimate_.x, estimate_.y};
      case Phase::kLift:
      case Phase::kRegrip:
      case Phase::kCarry:
      case Phase::kPushAside:
      case Phase::kDock:
      case Phase::kBackOff:
        break;
    }
    return robot;  // held, or delivered
  }

  std::string_view phase() const override {
    switch (phase_) {
      case Phase::kSeek:
        return "to block";
      case Phase::kSearch:
        return "search block";
      case Phase::kApproach:
        return "approach";
      case Phase::kGrab:
        return "grab";
      case Phase::kLift:
        return "lift";
      case Phase::kRegrip:
        return "regrip";
      case Phase::kCarry:
        return "carry";
      case Phase::kPushAside:
        return "push aside";
      case Phase::kDock:
        return "dock";
      case Phase::kBackOff:
        return "back off";
    }
    return "?";
  }

 private:
  enum class Phase {
    kSeek,
    kSearch,
    kApproach,
    kGrab,
    kLift,
    kRegrip,
    kCarry,
    kPushAside,
    kDock,
    kBackOff
  };
  /// A robot that has stood this long (turns) on the only free lanes is pushed aside.
  static constexpr int kPushAsideTurns = 300;
  /// Stalls on the way to the blocker before the push is given up.
  static constexpr int kPushTries = 4;
  /// Pushes of a blocker per plan that do not count as a lack of progress (see pushAside).
  static constexpr int kMaxPushes = 4;
  /// A lane (the way from a cell's staging point into the cell) is taken while another robot's
  /// centre is within kLaneTaken (m) of its staging point: a robot and a carried block are
  /// 0.7 m wide together. Another lane counts as clear only beyond kLaneClear, so that sensing
  /// noise cannot make a robot switch to and fro between two lanes the same robot blocks.
  static constexpr double kLaneTaken = 0.7;
  static constexpr double kLaneClear = 0.85;

  caps::StructureStatus& destination() const { return *env_.caps.zone(cfg_.destination); }
  Vec2 normal() const { return destination().approachNormal(); }
  double standOff() const {
    return env_.settings.robot_radius + env_.settings.block_size * 0.5 + 0.04;
  }

  void to(Phase p) {
    if (p == Phase::kSeek) {
      side_chosen_ = false;
    }
    phase_ = p;
    nav_.reset();
    seek_best_ = 1e18;
    seek_since_ = 0;
    dock_best_ = 1e18;
    dock_since_ = 0;
  }

  /// This turn's sonar readings, scanned once per turn however often the plan asks (the world
  /// does not move within a turn).
  const std::vector<caps::SonarReading>& readings() const {
    const core::Turn now = env_.caps.clock->turns();
    if (now != scan_turn_) {
      scan_ = env_.caps.sonar->scan();
      scan_turn_ = now;
    }
    return scan_;
  }

  /// Updates the block's estimated centre from sonar rays that hit it. Returns whether seen.
  bool look() {
    int hits = 0;
    Vec2 sum{0, 0};
    for (const auto& r : readings()) {
      if (r.kind == HitKind::Block && r.id == block_id_) {
        const Vec2 dir{std::cos(r.angle), std::sin(r.angle)};
        sum = sum + r.point + dir * (env_.settings.block_size * 0.5);
        ++hits;
      }
    }
    if (hits > 0) {
      const Vec2 seen = sum * (1.0 / hits);
      // Sonar estimates of a block's centre wobble by several centimetres with the ray angles.
      // A block waiting in a tower cell is where the cell is (Add plans know it exactly) while
      // the sonar agrees; anywhere else the sonar is the best guess.
      const Vec2 before = estimate_;
      if (cfg_.gate && !cfg_.replace && dist(seen, known_) <= 0.25) {
        estimate_ = known_;
      } else {
        estimate_ = seen;
        seen_ = true;
      }
      estimate_moved_ = estimate_moved_ || dist(before, estimate_) > 0.5;
    }
    return hits > 0;
  }

  /// The side the robot takes the block from: 0 is the destination's open side (the block then
  /// sits straight in front of the robot for docking); 1..3 are the others, tried when that side
  /// cannot be reached (a wall, a failed robot, a stall); 4 and 5 are diagonals on the open
  /// side, kDiagonalAngle off the row's direction either way, from which the robot takes the
  /// block by a corner and pulls it out along the row (see diagonal()).
  Vec2 side() const {
    const Vec2 n = normal();
    const Vec2 along = destination().geometry().direction;
    switch (side_ % kSides) {
      case 0:
        return n;
      case 1:
        return physics::perpendicular(n);
      case 2:
        return physics::perpendicular(n) * -1.0;
      case 3:
        return n * -1.0;
      case 4:
        return along * std::cos(kDiagonalAngle) + n * std::sin(kDiagonalAngle);
      default:
        return along * -std::cos(kDiagonalAngle) + n * std::sin(kDiagonalAngle);
    }
  }
  /// The diagonal sides are for a block that lies just in front of a row with a robot between
  /// it and the open side (a robot that died docking it: seeds 4 and 25 of the seed's design).
  /// Neither the open side (the dead robot) nor the ends (the row) can be stood on; from a
  /// diagonal the prod reaches the block's corner, and the block is pulled along the row,
  /// clear of the dead robot, then put down in the open and taken again straight (the regrip).
  bool diagonal() const { return side_ % kSides >= 4; }
  static constexpr int kSides = 6;
  static constexpr double kDiagonalAngle = 0.35;  ///< rad (20 degrees)
  static constexpr double kDiagonalStand = 0.75;  ///< m from the block's centre
  static constexpr double kLift = 0.8;            ///< m pulled straight back after the grab

  double standDistance() const { return diagonal() ? kDiagonalStand : standOff(); }

  /// Where the robot standing at `p` pulls the block after the grab: straight back the way it
  /// came, or from a diagonal along the row. When the pull along the row would sweep a placed
  /// block (the block lies in front of a free cell between two placed ones: seed 10 of the
  /// seed's design, CBBA, `ac2@841`), a diagonal pulls straight back along itself instead, away
  /// from the row and from the dead robot behind the block. Empty when neither pull is clear.
  std::optional<Vec2> liftDirection(Vec2 p) const {
    if (!diagonal()) {
      return side();
    }
    const Vec2 along = destination().geometry().direction;
    for (const Vec2 dir : {side_ % kSides == 4 ? along : along * -1.0, side()}) {
      if (pullClear(p, dir * kLift)) {
        return dir;
      }
    }
    return std::nullopt;
  }

  /// Whether pulling the block by `pull` from `p` keeps the robot inside the arena and sweeps no
  /// placed block, with the block or the robot.
  bool pullClear(Vec2 p, Vec2 pull) const {
    const double margin = env_.settings.robot_radius + 0.05;
    const auto& a = env_.settings.arena;
    const Vec2 end = p + pull;
    if (end.x < a.min.x + margin || end.x > a.max.x - margin || end.y < a.min.y + margin ||
        end.y > a.max.y - margin) {
      return false;
    }
    const double block = env_.settings.block_size;
    for (caps::StructureStatus* st : detail::structures(env_.caps)) {
      const auto cells = st->occupancy();
      for (int i = 0; i < static_cast<int>(cells.size()); ++i) {
        if (!cells[static_cast<std::size_t>(i)] ||
            cells[static_cast<std::size_t>(i)]->block.value == block_id_) {
          continue;
        }
        const Vec2 c = st->cellCentre(i);
        if (distanceToSegment(c, estimate_, estimate_ + pull) < block * 1.15 ||
            distanceToSegment(c, p, end) < env_.settings.robot_radius + block * 0.75) {
          return false;
        }
      }
    }
    return true;
  }

  /// Where the robot stands to take the block from side(), `extra` further out than the grab
  /// distance. Against a wall the point slides along the wall into the arena: the robot then
  /// takes the block off-centre, pulls it out backing away, and puts it down in the open to take
  /// it again straight (the regrip).
  Vec2 standPoint(double extra) const {
    const Vec2 p = estimate_ + side() * (standDistance() + extra);
    return detail::clampInto(p, env_.settings.arena, env_.settings.robot_radius + 0.05);
  }

  /// Whether a robot can stand at `p` to take the block from side(): on that side at the full
  /// distance and close enough across it for the prod, inside the arena, off the rows of cells
  /// and not taken by another robot (unless `mind_robots` is false). From a diagonal, also: the
  /// pull along the row sweeps no placed block, with the block or the robot.
  bool standable(Vec2 p, bool mind_robots = true) const {
    const Vec2 o = p - estimate_;
    if (physics::dot(o, side()) < standDistance() - 0.05 ||
        std::abs(physics::dot(o, physics::perpendicular(side()))) > 0.15) {
      return false;
    }
    const double margin = env_.settings.robot_radius + 0.05;
    const auto& a = env_.settings.arena;
    if (p.x < a.min.x + margin || p.x > a.max.x - margin || p.y < a.min.y + margin ||
        p.y > a.max.y - margin) {
      return false;
    }
    // Not on a row of cells: standing there would shove placed blocks. (In front of a cell, a
    // stand-off point is a robot radius plus half a block out: that is allowed.)
    if (nav_.structureClearance(p) < env_.settings.robot_radius - 0.1) {
      return false;
    }
    if (diagonal() && !liftDirection(p)) {
      return false;
    }
    return !mind_robots || !robotNear(p, env_.settings.robot_radius);
  }

  static double distanceToSegment(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 ab = b - a;
    const double len2 = physics::dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(physics::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return dist(p, a + ab * t);
  }

  /// Moves on to the next side whose stand-off point is usable (at most one full turn).
  void nextSide() {
    for (int i = 0; i < kSides; ++i) {
      ++side_;
      if (standable(standPoint(0.0))) {
        return;
      }
    }
  }

  PlanStatus seek() {
    if (!side_chosen_) {
      // The open side first; another only when its stand-off point is unusable. The choice
      // holds until the robot stalls, so that sensing noise cannot make it dither.
      side_chosen_ = true;
      // After a regrip only the open side will do: from any other the block is held by its
      // side again. A robot on the way in (0.6 m out) does not make it give the open side up
      // then: the regrip spot lies about 4 m out, where idle robots keep clear of the rows, and
      // they give way to a robot coming through (r60 seed 3 of the middle layout, central,
      // ac9@5100..5650: three regrips found one there each time, took the block from the end
      // again, docked it held by its side and shoved the neighbouring cell's C block behind
      // the row, where no task puts it back). A stall on the way still moves it on.
      const bool keep_open =
          regripped_ && standable(standPoint(0.0)) && standable(standPoint(0.6), false);
      if (!keep_open && (!standable(standPoint(0.0)) || !standable(standPoint(0.6)))) {
        nextSide();
      }
    }
    const Vec2 waypoint = standPoint(0.6);
    // The block itself is an obstacle here: the robot goes around it to the chosen side.
    const double d = nav_.drive(waypoint, env_.settings.cruise_speed, true);
    if (d < 0.15) {
      if (!look()) {
        startSearch();  // not where it was: look for it around there
      } else {
        to(Phase::kApproach);
      }
    } else if ((nav_.stalled() && d < 2.0) || seekStuck(d)) {
      nextSide();  // something is in the way on this side
      nav_.reset();
      seek_best_ = 1e18;
      seek_since_ = 0;
    }

    return PlanStatus::kRunning;
  }

  /// Whether the way to this side's stand-off point made no headway near the block: not
  /// kSeekHeadway (m) closer within kSeekStuckTurns while within kSeekNear. The navigator's
  /// own stall flag flickers when the robot rocks to and fro in front of an obstacle (run r06
  /// seed 4: a dead robot, the block and an idle robot around the stand-off point), so the
  /// seek keeps its own count.
  bool seekStuck(double d) {
    if (d < seek_best_ - kSeekHeadway) {
      seek_best_ = d;
      seek_since_ = 0;
      return false;
    }
    return ++seek_since_ > kSeekStuckTurns && d < kSeekNear;
  }
  static constexpr double kSeekHeadway = 0.1;
  static constexpr int kSeekStuckTurns = 150;
  static constexpr double kSeekNear = 3.0;

  void startSearch() {
    to(Phase::kSearch);
    search_started_ = env_.caps.clock->turns();
    lost_at_ = estimate_;
    search_ring_ = 0;
    search_point_ = 0;
    front_.clear();
    if (!front_searched_) {
      // Once per plan, first along the front of the destination's layer, kFrontOut out: a
      // block that is not where it was found was most often carried towards its cell by a
      // robot that died on the way or docking it (run r12 seed 6: C block 11 lay 0.3 m out of
      // the C tower, 20 m from where it was found, and the rings never got there).
      front_searched_ = true;
      const auto [first, end] = layer();
      Vec2 a = destination().cellCentre(first) + normal() * kFrontOut;
      Vec2 b = destination().cellCentre(std::max(first, end - 1)) + normal() * kFrontOut;
      if (distanceToSegment(lost_at_, a, b) > 3.0) {
        // The pass reaches kFrontBeyond past the layer's end cells: a block left half docked
        // with its dead robot right behind it is hidden from straight in front of the cells
        // (run demircf seed 20 of the seed's design, b2@1191 ac2@1365: a C tower of two cells
        // is 0.5 m long, all of it behind the dead robot), and seen from aslant.
        const Vec2 along =
            dist(a, b) > 1e-9 ? (b - a) * (1.0 / dist(a, b)) : destination().geometry().direction;
        a = a - along * kFrontBeyond;
        b = b + along * kFrontBeyond;
        const int steps = std::max(1, static_cast<int>(std::ceil(dist(a, b) / kRingStep)));
        const bool from_a =
            dist(env_.caps.location->position(), a) < dist(env_.caps.location->position(), b);
        for (int i = 0; i <= steps; ++i) {
          const double t = static_cast<double>(from_a ? i : steps - i) / steps;
          front_.push_back(detail::clampInto(a + (b - a) * t, env_.settings.arena, 0.6));
        }
      }
    }
  }
  static constexpr double kFrontOut = 1.8;
  static constexpr double kFrontBeyond = 1.8;

  /// The search walks rings of growing radius around where the block was last seen, kRingStep
  /// apart (the sonar sees a block reliably within about half of that), each ring in points
  /// about kRingStep apart. Points outside the arena are skipped; past the arena's diagonal the
  /// rings start again.
  static constexpr double kRingStep = 2.0;
  static double ringRadius(int ring) { return 1.0 + kRingStep * ring; }
  static int ringPoints(int ring) {
    return std::max(
        6, static_cast<int>(std::ceil(2.0 * std::numbers::pi * ringRadius(ring) / kRingStep)));
  }
  Vec2 searchPoint() const {
    const double a = 2.0 * std::numbers::pi * search_point_ / ringPoints(search_ring_);
    return lost_at_ + Vec2{std::cos(a), std::sin(a)} * ringRadius(search_ring_);
  }
  void nextSearchPoint() {
    const auto& arena = env_.settings.arena;
    const double diagonal = dist(arena.min, arena.max);
    for (int guard = 0; guard < 1000; ++guard) {
      if (++search_point_ >= ringPoints(search_ring_)) {
        search_point_ = 0;
        search_ring_ = ringRadius(search_ring_ + 1) > diagonal ? 0 : search_ring_ + 1;
      }
      const Vec2 p = searchPoint();
      if (dist(detail::clampInto(p, arena, 0.6), p) < 1e-9) {
        return;
      }
    }
  }

  /// Looks for a block that is not where it was: walks rings around where it was last seen
  /// until the sonar sees it. After search_turns the block is reported unreachable.
  PlanStatus search() {
    if (look()) {
      to(Phase::kSeek);
      return PlanStatus::kRunning;
    }
    waiting_ = true;  // bounded by search_turns instead of the progress watchdog
    if (env_.caps.clock->turns() - search_started_ > env_.settings.search_turns) {
      give_up_ = true;
      return PlanStatus::kRunning;
    }
    const Vec2 pos = env_.caps.location->position();
    if (!front_.empty()) {
      if (dist(pos, front_.front()) < 0.5 || nav_.stalled()) {
        front_.erase(front_.begin());
        nav_.reset();
      }
      if (!front_.empty()) {
        nav_.drive(front_.front(), env_.settings.cruise_speed, true);
        return PlanStatus::kRunning;
      }
    }
    Vec2 target = detail::clampInto(searchPoint(), env_.settings.arena, 0.6);
    if (dist(pos, target) < 0.5 || nav_.stalled()) {
      nextSearchPoint();
      target = detail::clampInto(searchPoint(), env_.settings.arena, 0.6);
      nav_.reset();
    }
    nav_.drive(target, env_.settings.cruise_speed, true);
    return PlanStatus::kRunning;
  }

  /// The progress watchdog. Progress is a stage reached for the first time (holding the block,
  /// having dropped it) or, within the best stage so far, the remaining distance (to the block
  /// and on to the cell, or of the held block to its cell) 0.25 m shorter than ever before; a
  /// block seen far from where the plan thought it was starts its distance afresh. Returns
  /// false once there was none for give_up_turns (waiting at a gate or for a free cell does not
  /// count), or when the search gave up.
  bool trackProgress() {
    const core::Turn now = env_.caps.clock->turns();
    if (give_up_) {
      return false;
    }
    if (waiting_) {
      progress_turn_ = now;
      return true;
    }
    const Vec2 pos = env_.caps.location->position();
    const Vec2 dest = destination().cellCentre(cell_.value_or(0));
    int stage = 0;
    double remaining = dist(pos, estimate_) + dist(estimate_, dest);
    const auto held = env_.caps.prod->held();
    if (phase_ == Phase::kBackOff) {
      stage = 2;
      remaining = 0.0;
    } else if (held && held->value == block_id_) {
      stage = 1;
      remaining = dist(*env_.caps.prod->heldBlockPosition(), dest);
    }
    if (stage == 0 && estimate_moved_) {
      estimate_moved_ = false;
      if (best_stage_ == 0) {
        best_remaining_ = 1e18;
      }
    }
    if (stage > best_stage_ || (stage == best_stage_ && remaining < best_remaining_ - 0.25)) {
      best_stage_ = std::max(best_stage_, stage);
      best_remaining_ = remaining;
      progress_turn_ = now;
    }
    return now - progress_turn_ <= env_.settings.give_up_turns;
  }

  PlanStatus approach() {
    const Vec2 grab_point = standPoint(0.0);
    const double d = nav_.drive(grab_point, env_.settings.dock_speed, false);
    if (d < 0.05 || nav_.stalled()) {
      nav_.stop();
      to(Phase::kGrab);
    }
    return PlanStatus::kRunning;
  }

  PlanStatus grab() {
    nav_.stop();
    const auto got = env_.caps.prod->grabAt(estimate_);
    if (got && got->value == block_id_) {
      regripped_ = false;
      lift_from_ = env_.caps.location->position();
      lift_dir_ = liftDirection(lift_from_).value_or(side());
      choose();
      to(Phase::kLift);
      return PlanStatus::kRunning;
    }
    if (got) {
      env_.caps.prod->drop();  // someone else's block: put it back
    }
    if (++grab_attempts_ >= 5) {
      grab_attempts_ = 0;
      to(Phase::kSeek);
    } else {
      to(Phase::kApproach);
    }
    return PlanStatus::kRunning;
  }

  /// Backs straight out along the destination's normal before travelling, so that a block taken
  /// from a tower does not sweep along the row of cells it came from.
  PlanStatus lift() {
    const Vec2 out = lift_from_ + lift_dir_ * kLift;  // straight back the way it came
    const double d = nav_.drive(out, env_.settings.dock_speed * 2.0, false);
    if (d < 0.1 || nav_.stalled()) {
      nav_.stop();
      if (!aligned() && regrips_ < 3) {
        // The block sits askew on the prod: docking it would sweep the neighbouring cells.
        // Put it down in the open in front of the destination and take it again from the
        // right side.
        ++regrips_;
        if (!cell_) {
          choose();
        }
        regrip_spot_ = regripSpot(cell_.value_or(0));
        to(Phase::kRegrip);
        return PlanStatus::kRunning;
      }
      to(Phase::kCarry);
    }
    return PlanStatus::kRunning;
  }

  PlanStatus regrip() {
    const double d = nav_.drive(regrip_spot_, env_.settings.cruise_speed, true);
    if (d < 0.2 || nav_.stalled()) {
      nav_.stop();
      env_.caps.prod->drop();
      side_ = 0;
      regripped_ = true;
      to(Phase::kSeek);
    }
    return PlanStatus::kRunning;
  }

  /// Where a regrip puts the block down: kRegripOut in front of `cell`, in the open; nearer the
  /// row where a wall in front leaves less room than the way round the block to its open side
  /// needs (its stand-off point 0.6 m further out, a robot and kRegripRoom beyond), but not
  /// nearer than kRegripMinOut. (A structure facing a wall 4.2 m away, run s12 seed 9 of the
  /// scattered layout: the block put down 3.3 m out lay with its open side against the wall,
  /// the way there stalled among the idle robots squeezed into that strip, and the block was
  /// taken from the row's end again.)
  Vec2 regripSpot(int cell) const {
    const Vec2 c = destination().cellCentre(cell);
    const Vec2 n = normal();
    const auto& a = env_.settings.arena;
    double room = 1e18;  // from the cell centre along the normal to the arena's edge
    if (n.x > 1e-9) {
      room = std::min(room, (a.max.x - c.x) / n.x);
    } else if (n.x < -1e-9) {
      room = std::min(room, (a.min.x - c.x) / n.x);
    }
    if (n.y > 1e-9) {
      room = std::min(room, (a.max.y - c.y) / n.y);
    } else if (n.y < -1e-9) {
      room = std::min(room, (a.min.y - c.y) / n.y);
    }
    const double need = standOff() + 0.6 + env_.settings.robot_radius + kRegripRoom;
    const double out =
        room - need >= kRegripOut ? kRegripOut : std::max(kRegripMinOut, room - need);
    return c + n * out;
  }
  static constexpr double kRegripOut = 3.3;
  static constexpr double kRegripMinOut = 2.0;
  static constexpr double kRegripRoom = 0.6;

  /// Whether the held block sits straight in front of the robot as seen from the destination's
  /// open side (so the robot can push it into a cell without touching the neighbours).
  bool aligned() const {
    const auto held = env_.caps.prod->heldBlockPosition();
    if (!held) {
      return false;
    }
    const Vec2 o = *held - env_.caps.location->position();
    const Vec2 along = destination().geometry().direction;
    return physics::dot(o, normal()) < -0.4 && std::abs(physics::dot(o, along)) < 0.06;
  }

  /// Whether the held block sits so far to the side of the robot, across the destination's
  /// normal, that docking it would drive the robot's body into a neighbouring cell: more than
  /// kAskew along the row from the robot's centre (a robot radius and half a block leave a cell
  /// of 0.4 m clear of the body up to about that).
  bool askew() const {
    const auto held = env_.caps.prod->heldBlockPosition();
    if (!held) {
      return false;
    }
    const Vec2 o = *held - env_.caps.location->position();
    return std::abs(physics::dot(o, destination().geometry().direction)) > kAskew;
  }
  static constexpr double kAskew = 0.25;
  /// Regrips at the staging point per plan (see carry()); past them the block is docked as held.
  static constexpr int kDockRegrips = 2;

  /// The number of blocks of lower layers (A below B below C) the building holds first.
  int lowerLayers() const {
    int needed = 0;
    for (BlockType t : {BlockType::A, BlockType::B}) {
      if (t < cfg_.type) {
        needed += env_.knowledge->total(t);
      }
    }
    return needed;
  }

  /// The cells this block may go to: on the building its layer (above the lower layers, as
  /// many cells as there are blocks of its type), on a tower every cell.
  std::pair<int, int> layer() const {
    const int count = destination().cellCount();
    if (&destination() != env_.caps.zone(kBuilding)) {
      return {0, count};
    }
    const int first = cfg_.gate ? lowerLayers() : 0;
    const int total = env_.knowledge->total(cfg_.type);
    return {first, total > 0 ? std::min(count, first + total) : count};
  }

  /// The cell of the destination's layer that holds this plan's block, if any.
  std::optional<int> placedCell() const {
    const auto cells = destination().occupancy();
    const auto [first, end] = layer();
    for (int i = first; i < end && i < static_cast<int>(cells.size()); ++i) {
      const auto& c = cells[static_cast<std::size_t>(i)];
      if (c && c->block.value == block_id_ && c->type == cfg_.type) {
        return i;
      }
    }
    return std::nullopt;
  }

  /// Whether this plan's block lies in a cell of the building while the destination is a tower.
  bool onBuilding() const {
    const caps::StructureStatus* building = env_.caps.zone(kBuilding);
    if (building == nullptr || building == &destination()) {
      return false;
    }
    for (const auto& c : building->occupancy()) {
      if (c && c->block.value == block_id_) {
        return true;
      }
    }
    return false;
  }

  /// Raises displacedX(object, x, y) (a Replace-object-X goal: a new task that puts the block
  /// back) for a block the sonar shows near the building and out of its cells that this robot
  /// believes placed (ConstructionKnowledge::placed), once per plan run and time out of the
  /// cells. "Out" is the oracle's judgement: the block's centre in no building cell, which the
  /// building status confirms (a sonar estimate may be 0.3 m off). A block docked next to a
  /// placed one can shove it out behind or beside the row; nothing else would put it back, and
  /// the gate of the next layer would stay shut for good.
  void lookForDisplaced() {
    const auto* knowledge = dynamic_cast<const ConstructionKnowledge*>(env_.knowledge);
    const caps::StructureStatus* building = env_.caps.zone(kBuilding);
    if (knowledge == nullptr || building == nullptr || env_.caps.sonar == nullptr) {
      return;
    }
    std::optional<std::vector<std::optional<caps::Occupant>>> cells;
    const auto inCell = [&](std::uint32_t id) {
      if (!cells) {
        cells = building->occupancy();
      }
      return std::any_of(cells->begin(), cells->end(),
                         [&](const auto& c) { return c && c->block.value == id; });
    };
    // A block reported before that lies in a cell again was put back: out once more, it is
    // reported again.
    std::erase_if(displaced_, inCell);
    const physics::StructureDef& row = building->geometry();
    for (const auto& r : readings()) {
      if (r.kind != HitKind::Block || r.id == block_id_ ||
          std::find(displaced_.begin(), displaced_.end(), r.id) != displaced_.end()) {
        continue;
      }
      const Vec2 dir{std::cos(r.angle), std::sin(r.angle)};
      const Vec2 centre = r.point + dir * (env_.settings.block_size * 0.5);
      if (row.cellOf(centre) || row.distanceToRow(centre) > kDisplacedReach || inCell(r.id)) {
        continue;
      }
      const std::optional<BlockType> type = knowledge->placed(physics::BlockId{r.id});
      if (!type) {
        continue;
      }
      displaced_.push_back(r.id);
      env_.events->raise(std::string("displaced") + letter(*type),
                         {{"object", std::to_string(r.id)},
                          {"x", formatNumber(centre.x)},
                          {"y", formatNumber(centre.y)}});
    }
  }
  /// Only blocks within this distance (m) of the building's row are checked by
  /// lookForDisplaced: a block shoved out of its cell lies behind or beside the row, and blocks
  /// farther out (carried, waiting in a tower, in the field) are not placed ones.
  static constexpr double kDisplacedReach = 2.0;

  /// Raises the drop event (adjacentB/C) for the block in cell_.
  void raiseDrop() {
    if (cfg_.drop_event != nullptr) {
      const Vec2 target = destination().cellCentre(*cell_);
      env_.events->raise(cfg_.drop_event, {{"object", std::to_string(block_id_)},
                                           {"x", formatNumber(target.x)},
                                           {"y", formatNumber(target.y)},
                                           {"cell", std::to_string(*cell_)}});
    }
  }

  /// The lowest free cell of the destination's layer for this block.
  void choose() {
    cell_.reset();
    const auto cells = destination().occupancy();
    const auto [first, end] = layer();
    for (int i = first; i < end && i < static_cast<int>(cells.size()); ++i) {
      if (!cells[static_cast<std::size_t>(i)]) {
        cell_ = i;
        return;
      }
    }
  }

  /// The lowest free cell of the layer, other than the chosen one, whose staging point no robot
  /// stands near; nullopt when there is none.
  std::optional<int> clearCell() const {
    const auto cells = destination().occupancy();
    const auto [first, end] = layer();
    for (int i = first; i < end && i < static_cast<int>(cells.size()); ++i) {
      if (i != cell_ && !cells[static_cast<std::size_t>(i)] &&
          !robotNear(stagingOf(i), kLaneClear) && !blockInLane(i)) {
        return i;
      }
    }
    return std::nullopt;
  }

  Vec2 stagingOf(int cell) const { return destination().cellCentre(cell) + normal() * 1.3; }

  /// Where a carrier waits for the gate in front of `cell`: 3 m out from the cell (1.7 m
  /// behind its staging point), and kGateRowSpacing further out for each row behind.
  Vec2 gateSpotOf(int cell, int row) const {
    return stagingOf(cell) + normal() * (1.7 + kGateRowSpacing * row);
  }

  /// Waits for the gate at a spot of its own. All carriers of a layer chose its lowest free cell
  /// when they took their block, and so waited on one spot, 3 m in front of that cell; when the
  /// gate opened they docked one after the other, each forcing its way out of the crowd (60
  /// robots, generated seed 1: the 20 B blocks went on in 790 turns after the A layer was
  /// complete). Choosing a spot by sonar did not help (the rays miss a robot a few metres away,
  /// and the carriers crowded as before), nor did the tower cell the block came from (Push tasks
  /// fill the lowest free tower cell, which an Add task has just emptied, so several blocks
  /// share one). The block's id does: a carrier waits in front of the layer's cell at the id's
  /// offset (the id modulo the layer's size: distinct for the blocks of a type when their ids
  /// run on, as in every generated scenario and the default one), the even offsets in a first
  /// row and the odd ones in a second row behind it, so that neighbours stand a metre apart.
  /// The cell is taken once per carry: when carry() then switches lanes (a dead robot or a loose
  /// block in front of that cell), the carrier waits in front of the new cell, instead of being
  /// sent back to the blocked one the next turn and switching again, turn after turn.
  void waitAtGate() {
    waiting_ = true;
    const auto [first, end] = layer();
    if (end <= first) {
      nav_.drive(staging() + normal() * 1.7, env_.settings.cruise_speed, true);
      return;
    }
    if (!gate_cell_taken_ || *cell_ < first || *cell_ >= end) {
      cell_ = first + static_cast<int>(block_id_ % static_cast<std::uint32_t>(end - first));
      gate_cell_taken_ = true;
    }
    nav_.drive(gateSpotOf(*cell_, (*cell_ - first) % 2), env_.settings.cruise_speed, true);
  }
  /// The spacing (m) of the rows of gate spots: a robot holding its block is about a metre deep.
  static constexpr double kGateRowSpacing = 1.2;
  Vec2 staging() const { return stagingOf(*cell_); }

  PlanStatus carry() {
    if (!env_.caps.prod->held()) {
      estimate_ = last_held_;  // lost it (knocked away): fetch it again from where it was
      to(Phase::kSeek);
      return PlanStatus::kRunning;
    }
    last_held_ = *env_.caps.prod->heldBlockPosition();
    if (!cell_) {
      choose();
      if (!cell_) {
        nav_.stop();  // structure full: wait for a free cell
        waiting_ = true;
        return PlanStatus::kRunning;
      }
    }
    // One robot at a time in front of neighbouring cells: while another robot stands near this
    // cell's staging point, wait further out (and a random while longer, so two robots that
    // arrive together do not wait for each other forever).
    if (wait_turns_ > 0) {
      --wait_turns_;
      nav_.drive(staging() + normal() * 1.5, env_.settings.cruise_speed, true);
      return PlanStatus::kRunning;
    }
    // Once found taken, the lane counts as taken until clear by the wider margin.
    if (blockInLane(*cell_)) {
      // A loose block lies in the lane (one a robot dropped when it died docking it, seed 14
      // of the seed's design): it would be pushed into the cell's neighbours. Another free
      // cell of the layer whose lane is clear will do; with none, the carrier goes on as
      // before (waiting, two loose blocks in each other's lanes held two carriers for good:
      // run r12 seed 4).
      if (const auto other = clearCell()) {
        cell_ = *other;
        nav_.reset();
        return PlanStatus::kRunning;
      }
    }
    if (robotNear(staging(), blocked_ ? kLaneClear : kLaneTaken)) {
      // Lanes: another free cell of the layer whose staging point is clear will do as well.
      if (const auto other = clearCell()) {
        cell_ = *other;
        nav_.reset();
        return PlanStatus::kRunning;
      }
      // Every free lane is taken. When they have been for kPushAsideTurns since this carry
      // first found them so (a single clear reading, sensing noise, does not restart the
      // count), the robot standing there is dead or stuck: push it along the row.
      const core::Turn now = env_.caps.clock->turns();
      if (!blocked_) {
        blocked_ = true;
        blocked_from_ = now;
      } else if (now - blocked_from_ >= kPushAsideTurns) {
        // Not one that touches the row: pushed along it, it would sweep the placed blocks.
        const auto b = robotCentreNear(staging(), kLaneClear);
        if (b && physics::dot(*b - destination().cellCentre(0), normal()) >= 0.6) {
          startPushAside(*b);
          return PlanStatus::kRunning;
        }
      }
      wait_turns_ = 10 + static_cast<int>(env_.rng->below(20));
      return PlanStatus::kRunning;
    }
    // Wait for the gate out of the lanes, not on the staging point, each carrier in front of a
    // cell of its own (see waitAtGate()).
    if (!gateOpen()) {
      waitAtGate();
      return PlanStatus::kRunning;
    }
    const double d = nav_.drive(staging(), env_.settings.cruise_speed, true);
    if (d < 0.1) {
      nav_.stop();
      blocked_ = false;
      if (askew() && dock_regrips_ < kDockRegrips) {
        // Held by its side (the regrips after the lift ran out where the block lay beside a
        // structure's end, against the wall): docked so, the robot's body sweeps the
        // neighbouring cell and shoves its block out of the row (r12 seed 2 of the scale
        // sweep, CBBA, b1@1006 searcher3@1254: a B block pushed behind the building). Here,
        // in the open in front of the cell, the regrip can take it straight.
        ++dock_regrips_;
        regrip_spot_ = regripSpot(*cell_);
        to(Phase::kRegrip);
        return PlanStatus::kRunning;
      }
      to(Phase::kDock);
    }
    return PlanStatus::kRunning;
  }

  /// Starts pushing the robot at `b` along the row, away from the side with more free cells of
  /// the layer (the side of the chosen cell on a tie): first the block is put down out of the
  /// lanes, 3.3 m in front of the cell, then the robot goes to a point beside the blocker and
  /// drives straight through where it stands.
  void startPushAside(Vec2 b) {
    const Vec2 along = destination().geometry().direction;
    const auto cells = destination().occupancy();
    const auto [first, end] = layer();
    const Vec2 origin = destination().cellCentre(0);
    const double b_along = physics::dot(b - origin, along);
    int before = 0;
    int after = 0;
    for (int i = first; i < end && i < static_cast<int>(cells.size()); ++i) {
      if (!cells[static_cast<std::size_t>(i)]) {
        (physics::dot(destination().cellCentre(i) - origin, along) <= b_along ? before : after)++;
      }
    }
    const double sign = after < before ? 1.0 : -1.0;
    push_dir_ = along * sign;
    // A little nearer the row than the blocker's centre, so that it is deflected away from the
    // row, not into it; at least 0.55 m out, clear of the placed blocks (see carry()).
    const double out = std::max(physics::dot(b - origin, normal()) - 0.15, 0.55);
    const Vec2 line = origin + along * b_along + normal() * out;
    push_from_ = line - push_dir_ * 0.62;
    push_to_ = line + push_dir_ * 2.0;
    ++pushes_;
    // Behind the push's start (against the push direction) and 2.2 m further out than the
    // push line: clear of the way to the start point and of the push itself. (Put down in
    // front of the cell, the block lay on the point beside the blocker the robot had to reach,
    // and the push never started: seed 10 of the seed's design, CBBA, ac2@841.)
    // Where no robot the sonar sees stands within kPutDownClear of it: a block put down beside
    // a dead robot makes a wall with it, and the robot, stuck behind that wall, never reaches
    // the push's start (r06 seed 7 of the scale sweep, DEMiR-CF, b2@870 ac1@1294: the point lay
    // 0.4 m from the dead ac1, and the carrier put the block down and took it up again five
    // times). Failing that: further out, further back, then beyond the push's end.
    const std::array<Vec2, 5> candidates{push_from_ - push_dir_ * 1.0 + normal() * 2.2,
                                         push_from_ - push_dir_ * 1.0 + normal() * 3.4,
                                         push_from_ - push_dir_ * 2.2 + normal() * 2.2,
                                         push_to_ + push_dir_ * 1.0 + normal() * 2.2,
                                         push_to_ + push_dir_ * 1.0 + normal() * 3.4};
    const double margin = env_.settings.robot_radius + 0.6;
    put_down_at_ = detail::clampInto(candidates[0], env_.settings.arena, margin);
    for (const Vec2 c : candidates) {
      const Vec2 p = detail::clampInto(c, env_.settings.arena, margin);
      if (!robotNear(p, kPutDownClear)) {
        put_down_at_ = p;
        break;
      }
    }
    push_step_ = 0;
    blocked_ = false;
    to(Phase::kPushAside);
  }

  /// A block put down for a push-aside lies this far (m) from every robot: room for a robot
  /// (0.5 m) between the block (half of 0.4 m) and the other robot (a radius), and a margin.
  static constexpr double kPutDownClear = 1.3;

  /// Pushes a dead robot out of the lanes (see startPushAside), then fetches the block again.
  /// Steps: 0 put the block down, 5 back away from it, 1 beside the blocker a metre out, 2 in
  /// to the start point, 3 push, 4 done. The block put down lies between the robot and the
  /// row, so the robot first backs off it (else it drives into it on the way to the blocker),
  /// and a stall on the way is met with a fresh start of the navigator, up to kPushTries
  /// times (run r06 seed 4 gave up at the first).
  PlanStatus pushAside() {
    // A failed robot hardly yields (its wheels are locked): one push moves it a few decimetres,
    // and the lanes may take several. The first kMaxPushes pushes of a plan do not count as a
    // lack of progress; later ones do, so that the plan still gives up in bounded time.
    waiting_ = pushes_ <= kMaxPushes;
    switch (push_step_) {
      case 0: {
        const double d = nav_.drive(put_down_at_, env_.settings.cruise_speed, true);
        if (d < 0.2 || nav_.stalled()) {
          nav_.stop();
          if (const auto held = env_.caps.prod->heldBlockPosition()) {
            estimate_ = *held;
          }
          env_.caps.prod->drop();
          const Vec2 pos = env_.caps.location->position();
          back_to_ = pos + normalized(pos - estimate_) * 0.5;
          push_step_ = 5;
          push_tries_ = 0;
          nav_.reset();
        }
        return PlanStatus::kRunning;
      }
      case 5: {
        const double d = nav_.drive(back_to_, env_.settings.dock_speed * 2.0, false);
        if (d < 0.08 || nav_.stalled()) {
          push_step_ = 1;
          nav_.reset();
        }
        return PlanStatus::kRunning;
      }
      case 1: {
        // Beside the blocker, a metre further out, so as not to run into it on the way.
        const double d = nav_.drive(push_from_ + normal() * 1.0, env_.settings.cruise_speed, true);
        if (d < 0.15) {
          push_step_ = 2;
          nav_.reset();
        } else if (nav_.stalled()) {
          push_step_ = ++push_tries_ < kPushTries ? 1 : 4;
          nav_.reset();
        }
        return PlanStatus::kRunning;
      }
      case 2: {
        const double d = nav_.drive(push_from_, env_.settings.dock_speed, false);
        if (d < 0.05 || nav_.stalled()) {
          push_step_ = 3;
          nav_.reset();
        }
        return PlanStatus::kRunning;
      }
      case 3: {
        const double d = nav_.drive(push_to_, env_.settings.dock_speed, false);
        if (d < 0.08 || nav_.stalled() || pushIntoRow()) {
          push_step_ = 4;
        }
        return PlanStatus::kRunning;
      }
      default:
        break;
    }
    nav_.stop();
    cell_.reset();
    gate_cell_taken_ = false;  // a new carry once it takes the block again
    side_ = 0;
    to(Phase::kSeek);  // the block where it was put down
    return PlanStatus::kRunning;
  }

  /// Whether the push is driving the blocker, or the pusher itself, towards the row of cells:
  /// the robot ahead, or the pusher itself, within kPushRowNear of the row. Pushed on, it would
  /// sweep the placed blocks along (central seed 28 of the seed's design, searcher1@543 b1@618: two
  /// carriers pushed the dead b1 from both sides at once, squeezed it into the row, and it shoved
  /// both B blocks 0.2 m out of their cells).
  bool pushIntoRow() const {
    const Vec2 origin = destination().cellCentre(0);
    const Vec2 pos = env_.caps.location->position();
    if (physics::dot(pos - origin, normal()) < kPushRowNear) {
      return true;
    }
    const auto b = robotCentreNear(pos + push_dir_ * (env_.settings.robot_radius * 2.0), 0.3);
    return b && physics::dot(*b - origin, normal()) < kPushRowNear;
  }

  /// A robot whose centre is this near the row (m) touches its blocks: a robot radius and half
  /// a block, and a little margin.
  static constexpr double kPushRowNear = 0.5;

  /// The centre of the robot the sonar sees nearest `point`, within `radius`.
  std::optional<Vec2> robotCentreNear(Vec2 point, double radius) const {
    std::optional<Vec2> best;
    double best_d = radius;
    for (const auto& r : readings()) {
      if (r.kind != HitKind::Robot) {
        continue;
      }
      const Vec2 dir{std::cos(r.angle), std::sin(r.angle)};
      const Vec2 c = r.point + dir * env_.settings.robot_radius;
      if (dist(c, point) < best_d) {
        best_d = dist(c, point);
        best = c;
      }
    }
    return best;
  }

  /// Whether the sonar sees a loose block other than this plan's in the lane of `cell`: its
  /// centre between kLaneBlockOut.. out from the cell and the staging point plus a block, less
  /// than a block and a margin across, and no robot within kHolderNear of it (one held by a
  /// carrier, or one a robot lies dead behind, is left to the robot rules). (A block in its
  /// cell lies 0 out.)
  bool blockInLane(int cell) const {
    const Vec2 c = destination().cellCentre(cell);
    const Vec2 along = destination().geometry().direction;
    const double half = env_.settings.block_size * 0.5;
    for (const auto& r : readings()) {
      if (r.kind != HitKind::Block || r.id == block_id_) {
        continue;
      }
      const Vec2 dir{std::cos(r.angle), std::sin(r.angle)};
      const Vec2 centre = r.point + dir * half;
      const double out = physics::dot(centre - c, normal());
      // Loose: no robot beside it (a carrier holds its block half a metre in front of it).
      if (out > kLaneBlockOut && out < 1.3 + 2.0 * half &&
          std::abs(physics::dot(centre - c, along)) < 2.0 * half + 0.05 &&
          !robotNear(centre, kHolderNear)) {
        return true;
      }
    }
    return false;
  }
  static constexpr double kLaneBlockOut = 0.3;
  static constexpr double kHolderNear = 0.75;

  /// Whether the sonar sees another robot whose centre is within `radius` of `point`.
  bool robotNear(Vec2 point, double radius) const {
    for (const auto& r : readings()) {
      if (r.kind != HitKind::Robot) {
        continue;
      }
      // The ray meets the other robot's near side: its centre is a radius further on.
      const Vec2 dir{std::cos(r.angle), std::sin(r.angle)};
      if (dist(r.point + dir * env_.settings.robot_radius, point) < radius) {
        return true;
      }
    }
    return false;
  }

  /// Whether every layer below this block's is complete on the building.
  bool gateOpen() const {
    if (!cfg_.gate) {
      return true;
    }
    const int needed = lowerLayers();
    const auto cells = env_.caps.zone(kBuilding)->occupancy();
    for (int i = 0; i < needed; ++i) {
      if (i >= static_cast<int>(cells.size()) || !cells[static_cast<std::size_t>(i)] ||
          cells[static_cast<std::size_t>(i)]->type >= cfg_.type) {
        return false;
      }
    }
    return true;
  }

  /// Docks the held block: first line it up with the cell (moving along the row only), then
  /// push it straight in along the approach normal.
  PlanStatus dock() {
    const auto held = env_.caps.prod->heldBlockPosition();
    if (!held) {
      estimate_ = last_held_;
      to(Phase::kSeek);
      return PlanStatus::kRunning;
    }
    last_held_ = *held;
    if (destination().occupant(*cell_)) {
      cell_.reset();  // taken meanwhile: back to staging for the next free cell
      gate_cell_taken_ = false;
      to(Phase::kCarry);
      return PlanStatus::kRunning;
    }
    if (!gateOpen()) {
      nav_.stop();
      waiting_ = true;
      return PlanStatus::kRunning;
    }
    const Vec2 target = destination().cellCentre(*cell_);
    const Vec2 along = destination().geometry().direction;
    const Vec2 e = *held - target;
    const double lat = physics::dot(e, along);
    const double out = physics::dot(e, normal());
    // Progress: the held block must get closer to the cell centre within stall_turns.
    const double err = physics::length(e);
    if (err < dock_best_ - 0.01) {
      dock_best_ = err;
      dock_since_ = 0;
    }
    const bool stuck = ++dock_since_ > env_.settings.stall_turns;
    if ((std::abs(lat) < 0.04 && std::abs(out) < 0.03) || (stuck && out < 0.12)) {
      nav_.stop();
      env_.caps.prod->drop();
      raiseDrop();
      to(Phase::kBackOff);
      return PlanStatus::kRunning;
    }
    if (stuck) {
      to(Phase::kCarry);  // blocked on the way in: back to staging and try again
      return PlanStatus::kRunning;
    }
    const double dt = env_.settings.turn_seconds;
    const double v_max = env_.settings.dock_speed;
    // Lateral correction always; inward motion only once lined up.
    const double v_lat = std::clamp(-lat / dt, -v_max, v_max);
    const double v_in = std::abs(lat) < 0.03 ? std::clamp(out / dt, 0.0, v_max) : 0.0;
    env_.caps.movement->setVelocity(along * v_lat - normal() * v_in);
    return PlanStatus::kRunning;
  }

  /// Leaves the delivery lane: back out well past the staging point, so that the next robot
  /// delivering to this structure finds the way clear.
  PlanStatus backOff() {
    const Vec2 clear = destination().cellCentre(*cell_) + normal() * 2.4;
    const double d = nav_.drive(clear, env_.settings.cruise_speed, false);
    if (d < 0.15 || nav_.stalled()) {
      nav_.stop();
      return PlanStatus::kAchieved;
    }
    return PlanStatus::kRunning;
  }

  const PlanEnv& env_;
  Config cfg_;
  Navigator nav_;
  Phase phase_ = Phase::kSeek;
  core::Turn started_ = 0;
  std::uint32_t block_id_ = ~0u;
  Vec2 estimate_;
  Vec2 known_;  ///< Where the task says the block is (the finder's estimate or a cell centre).
  bool side_chosen_ = false;
  bool valid_ = false;
  bool seen_ = false;
  int grab_attempts_ = 0;
  std::optional<int> cell_;
  bool gate_cell_taken_ = false;  ///< waitAtGate() chose cell_ in this carry (see there).
  Vec2 lift_from_;
  Vec2 lift_dir_;
  Vec2 regrip_spot_;
  int side_ = 0;
  int regrips_ = 0;
  int dock_regrips_ = 0;
  bool regripped_ = false;  ///< Put down by a regrip and not taken again yet (see seek()).
  double dock_best_ = 1e18;
  int dock_since_ = 0;
  int wait_turns_ = 0;
  // Recovery: the progress watchdog and the search for a lost block.
  core::Turn progress_turn_ = 0;
  int best_stage_ = -1;
  double best_remaining_ = 1e18;
  bool waiting_ = false;
  bool estimate_moved_ = false;
  bool give_up_ = false;
  core::Turn search_started_ = 0;
  Vec2 lost_at_;
  Vec2 last_held_;  ///< Where the held block was last seen on the prod.
  mutable std::vector<caps::SonarReading> scan_;  ///< readings() of turn scan_turn_.
  mutable core::Turn scan_turn_ = -1;
  bool blocked_ = false;  ///< Every free lane found taken by a robot, first at blocked_from_.
  core::Turn blocked_from_ = 0;
  Vec2 push_dir_;
  Vec2 push_from_;
  Vec2 push_to_;
  Vec2 put_down_at_;
  int push_step_ = 0;
  int push_tries_ = 0;
  int pushes_ = 0;  ///< Pushes of a blocker started by this plan.
  Vec2 back_to_;    ///< Where the robot backs to after putting its block down to push.
  int search_ring_ = 0;
  int search_point_ = 0;
  std::vector<Vec2> front_;      ///< Points along the destination's front still to search.
  bool front_searched_ = false;  ///< The front was searched once in this plan.
  double seek_best_ = 1e18;      ///< Best distance to the stand-off point on this side (seekStuck).
  int seek_since_ = 0;
  /// Blocks lookForDisplaced raised displacedX for since the building last showed them in a cell.
  std::vector<std::uint32_t> displaced_;
};

std::unique_ptr<Plan> makeLoadScenarioPlan(const PlanEnv& env) {
  return std::make_unique<LoadScenarioPlan>(env);
}

std::unique_ptr<Plan> makeFindPlan(const PlanEnv& env, BlockType type) {
  return std::make_unique<FindObjectPlan>(env, type);
}

/// Push-object-X (to `destination`) and Add-object-X (to the building, `gate` true: once the
/// layers below are complete). Reads object (integer), x and y (numbers).
std::unique_ptr<Plan> makeDeliverPlan(const PlanEnv& env, BlockType type, caps::ZoneId destination,
                                      bool gate) {
  const char* event = nullptr;
  if (destination == kBTower) {
    event = "adjacentB";
  } else if (destination == kCTower) {
    event = "adjacentC";
  }
  return std::make_unique<DeliverPlan>(env, DeliverPlan::Config{type, destination, event, gate});
}

template <BlockType T>
std::unique_ptr<Plan> findObject(const PlanEnv& env) {
  return makeFindPlan(env, T);
}

template <BlockType T, caps::ZoneId Dest, bool Gate>
std::unique_ptr<Plan> deliver(const PlanEnv& env) {
  return makeDeliverPlan(env, T, Dest, Gate);
}

/// Replace-object-X: the block back onto the building, once the layers below are complete (for
/// an A there are none), into the free cell of its layer it was knocked out of.
template <BlockType T>
std::unique_ptr<Plan> replace(const PlanEnv& env) {
  return std::make_unique<DeliverPlan>(env, DeliverPlan::Config{T, kBuilding, nullptr, true, true});
}

/// What every delivery plan reads: the block's id and where it was when the task was made.
std::vector<ParamDecl> blockAt() {
  return {{"object", ParamType::kInteger, true, "the block's id"},
          {"x", ParamType::kNumber, true, "where the block was seen, m"},
          {"y", ParamType::kNumber, true, "where the block was seen, m"}};
}

/// Find reads which of the objects of its type it stands for (its sector of the search area).
std::vector<ParamDecl> findParams() {
  return {{"n", ParamType::kInteger, false, "which object of its type, 1.., picks the sector"}};
}

}  // namespace

const plans::PlanRegistry& planRegistry() {
  static const plans::PlanRegistry r = [] {
    plans::PlanRegistry reg;
    reg.add({"Load-scenario",
             "raises loadA/B/C(n) once per object of each type",
             {},
             &makeLoadScenarioPlan});
    reg.add(
        {"Find-object-A",
         "sweeps its sector of the search area, then the rest, until it identifies an unclaimed A",
         findParams(), &findObject<BlockType::A>});
    reg.add(
        {"Find-object-B",
         "sweeps its sector of the search area, then the rest, until it identifies an unclaimed B",
         findParams(), &findObject<BlockType::B>});
    reg.add(
        {"Find-object-C",
         "sweeps its sector of the search area, then the rest, until it identifies an unclaimed C",
         findParams(), &findObject<BlockType::C>});
    reg.add({"Push-object-A", "pushes an A to the next free building cell", blockAt(),
             &deliver<BlockType::A, kBuilding, false>});
    reg.add({"Push-object-B", "pushes a B to the B tower; raises adjacentB", blockAt(),
             &deliver<BlockType::B, kBTower, false>});
    reg.add({"Push-object-C", "pushes a C to the C tower; raises adjacentC", blockAt(),
             &deliver<BlockType::C, kCTower, false>});
    reg.add({"Add-object-B", "moves a B from its tower onto the building once every A is placed",
             blockAt(), &deliver<BlockType::B, kBuilding, true>});
    reg.add({"Add-object-C",
             "moves a C from its tower onto the building once every A and B is placed", blockAt(),
             &deliver<BlockType::C, kBuilding, true>});
    reg.add({"Replace-object-A",
             "puts an A knocked out of its building cell back (raised by displacedA)", blockAt(),
             &replace<BlockType::A>});
    reg.add({"Replace-object-B",
             "puts a B knocked out of its building cell back once every A is placed", blockAt(),
             &replace<BlockType::B>});
    reg.add({"Replace-object-C",
             "puts a C knocked out of its building cell back once every A and B is placed",
             blockAt(), &replace<BlockType::C>});
    return reg;
  }();
  return r;
}

}  // namespace collbing::construction
