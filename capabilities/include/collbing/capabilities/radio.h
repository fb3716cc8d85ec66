// CBCommunication: a simulated broadcast radio, generic over the payload type (it knows nothing
// about DEMiR-CF's messages).
//
// A message broadcast during turn t is delivered by the first deliver() call made in a later
// turn (normally at the start of turn t + 1). Every other robot that is not failed when that
// deliver() starts and lies within range() of where the sender was when it sent (range 0 =
// unlimited) gets a copy, unless that copy is lost: each (message, receiver) pair is lost with
// probability loss(), drawn from the radio's own seeded Rng. The order is fixed: messages in
// send order, receivers in increasing id order, so the same seed gives the same deliveries and
// the same losses.
//
// deliver() reads every robot's position and failed flag once, and with a range it finds each
// message's receivers in a uniform grid of those positions (cells of one range), so a bounded
// range costs per message what the robots near the sender cost, not what all robots do.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "collbing/core/random.h"
#include "collbing/core/types.h"
#include "collbing/physics/world.h"

namespace collbing::caps {

template <class Payload>
class Radio {
 public:
  struct Options {
    double range = 0.0;  ///< m; 0 = unlimited.
    double loss = 0.0;   ///< Probability in [0, 1] that one receiver's copy is lost.
  };
  struct Message {
    physics::RobotId sender;
    physics::RobotId receiver;
    Payload payload;
  };
  /// Called for every in-range, non-failed receiver of every message, whether lost or not.
  using Observer = std::function<void(physics::RobotId sender, physics::RobotId receiver,
                                      const Payload& payload, bool lost)>;

  /// REQUIRES: `world` outlives the radio; options.range >= 0; options.loss in [0, 1].
  Radio(const physics::World& world, Options options, std::uint64_t seed)
      : world_(&world), options_(options), rng_(core::Rng::deriveSeed(seed, "radio")) {}

  /// Queues `payload` from `sender`. A failed sender sends nothing: returns false.
  bool broadcast(physics::RobotId sender, Payload payload) {
    if (world_->failed(sender)) {
      return false;
    }
    queue_.push_back({sender, world_->robotPosition(sender), world_->turn(), std::move(payload)});
    ++sent_;
    return true;
  }

  /// Delivers every message queued in an earlier turn: calls
  /// receive(receiver, sender, payload) for each copy that arrives, in the order above. Every
  /// copy of one message gets the same `payload` object (the queued one).
  template <class Receive>
  void deliver(Receive&& receive) {
    const core::Turn now = world_->turn();
    const bool any_due =
        std::any_of(queue_.begin(), queue_.end(), [&](const Pending& m) { return m.turn < now; });
    if (!any_due) {
      return;
    }
    snapshot();
    std::vector<Pending> later;
    for (Pending& m : queue_) {
      if (m.turn >= now) {
        later.push_back(std::move(m));
        continue;
      }
      if (options_.range > 0.0) {
        deliverInRange(m, receive);
        continue;
      }
      const auto robots = static_cast<std::uint32_t>(positions_.size());
      for (std::uint32_t i = 0; i < robots; ++i) {
        const physics::RobotId receiver{i};
        if (receiver == m.sender || failed_[i]) {
          continue;
        }
        copy(m, receiver, receive);
      }
    }
    queue_ = std::move(later);
  }

  /// deliver() collecting the copies.
  std::vector<Message> deliver() {
    std::vector<Message> out;
    deliver([&](physics::RobotId receiver, physics::RobotId sender, const Payload& p) {
      out.push_back({sender, receiver, p});
    });
    return out;
  }

  void setObserver(Observer observer) { observer_ = std::move(observer); }
  const Options& options() const { return options_; }
  /// Messages accepted by broadcast().
  std::uint64_t sent() const { return sent_; }
  /// Copies handed to receivers.
  std::uint64_t delivered() const { return delivered_; }
  /// Copies dropped by the loss draw.
  std::uint64_t lost() const { return lost_; }
  /// Copies not sent to a robot because it was out of range.
  std::uint64_t outOfRange() const { return out_of_range_; }
  /// Messages waiting for a later turn.
  std::size_t pending() const { return queue_.size(); }

 private:
  struct Pending {
    physics::RobotId sender;
    physics::Vec2 from;
    core::Turn turn = 0;
    Payload payload;
  };

  /// Reads every robot's position and failed flag, and with a range bins the robots by cell.
  void snapshot() {
    const std::size_t n = world_->robotCount();
    positions_.resize(n);
    failed_.resize(n);
    live_ = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
      positions_[i] = world_->robotPosition(physics::RobotId{i});
      failed_[i] = world_->failed(physics::RobotId{i}) ? 1 : 0;
      live_ += failed_[i] ? 0 : 1;
    }
    if (options_.range <= 0.0 || n == 0) {
      return;
    }
    double lo_x = positions_[0].x, lo_y = positions_[0].y;
    double hi_x = lo_x, hi_y = lo_y;
    for (const physics::Vec2& p : positions_) {
      lo_x = std::min(lo_x, p.x);
      lo_y = std::min(lo_y, p.y);
      hi_x = std::max(hi_x, p.x);
      hi_y = std::max(hi_y, p.y);
    }
    if (!std::isfinite(lo_x) || !std::isfinite(lo_y) || !std::isfinite(hi_x) ||
        !std::isfinite(hi_y)) {
      cells_x_ = 0;  // no grid: deliverInRange tests every robot
      return;
    }
    // Cells of one range, coarser when that would give many more cells than robots.
    double cell = options_.range;
    const double max_cells = 4.0 * static_cast<double>(n) + 16.0;
    const double w = hi_x - lo_x;
    const double h = hi_y - lo_y;
    if ((w / cell + 1.0) * (h / cell + 1.0) > max_cells) {
      cell = std::max(cell, std::sqrt(w * h / max_cells) + 1e-9);
      while ((w / cell + 1.0) * (h / cell + 1.0) > max_cells) {
        cell *= 1.5;
      }
    }
    grid_x0_ = lo_x;
    grid_y0_ = lo_y;
    inv_cell_ = 1.0 / cell;
    cells_x_ = static_cast<int>(w * inv_cell_) + 1;
    cells_y_ = static_cast<int>(h * inv_cell_) + 1;
    cell_start_.assign(static_cast<std::size_t>(cells_x_) * static_cast<std::size_t>(cells_y_) + 1,
                       0);
    robot_cell_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      robot_cell_[i] =
          static_cast<std::uint32_t>(cellY(positions_[i].y) * cells_x_ + cellX(positions_[i].x));
      ++cell_start_[robot_cell_[i] + 1];
    }
    for (std::size_t c = 1; c < cell_start_.size(); ++c) {
      cell_start_[c] += cell_start_[c - 1];
    }
    cell_robots_.resize(n);
    cell_fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
    for (std::uint32_t i = 0; i < n; ++i) {
      cell_robots_[cell_fill_[robot_cell_[i]]++] = i;  // ascending ids within a cell
    }
  }

  int cellX(double x) const { return clampCell((x - grid_x0_) * inv_cell_, cells_x_); }
  int cellY(double y) const { return clampCell((y - grid_y0_) * inv_cell_, cells_y_); }
  static int clampCell(double v, int n) {
    if (!(v >= 0.0)) {
      return 0;
    }
    return v >= n ? n - 1 : static_cast<int>(v);
  }

  /// One message to the robots within range, in increasing id order. The robots of the cells
  /// that a square of side 2 * range (plus a hair for rounding) around the sender overlaps are
  /// the only ones that can be in range; every other live robot is counted out of range.
  template <class Receive>
  void deliverInRange(const Pending& m, Receive& receive) {
    const auto robots = static_cast<std::uint32_t>(positions_.size());
    const bool sender_live = m.sender.value < robots && !failed_[m.sender.value];
    std::uint64_t others = live_ - (sender_live ? 1 : 0);
    auto visit = [&](std::uint32_t i) {
      const physics::RobotId receiver{i};
      if (receiver == m.sender || failed_[i]) {
        return;
      }
      --others;
      if (physics::dist(positions_[i], m.from) > options_.range) {
        ++out_of_range_;
        return;
      }
      copy(m, receiver, receive);
    };
    int x0 = 0, x1 = -1, y0 = 0, y1 = -1;
    if (cells_x_ > 0) {
      const double reach = options_.range * (1.0 + 1e-9) + 1e-9;
      x0 = cellX(m.from.x - reach);
      x1 = cellX(m.from.x + reach);
      y0 = cellY(m.from.y - reach);
      y1 = cellY(m.from.y + reach);
    }
    const long window = static_cast<long>(x1 - x0 + 1) * (y1 - y0 + 1);
    if (cells_x_ == 0 || 4 * window > static_cast<long>(cells_x_) * cells_y_) {
      // No grid, or the range covers much of the floor: every robot, in id order.
      for (std::uint32_t i = 0; i < robots; ++i) {
        visit(i);
      }
    } else {
      near_.clear();
      for (int y = y0; y <= y1; ++y) {
        const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(cells_x_);
        near_.insert(near_.end(),
                     cell_robots_.begin() + cell_start_[row + static_cast<std::size_t>(x0)],
                     cell_robots_.begin() + cell_start_[row + static_cast<std::size_t>(x1) + 1]);
      }
      std::sort(near_.begin(), near_.end());
      for (const std::uint32_t i : near_) {
        visit(i);
      }
    }
    out_of_range_ += others;  // live robots outside the cells looked at
  }

  /// One copy of `m` to `receiver`: the loss draw, the observer, the receiver.
  template <class Receive>
  void copy(const Pending& m, physics::RobotId receiver, Receive& receive) {
    const bool lost = options_.loss > 0.0 && rng_.chance(options_.loss);
    if (observer_) {
      observer_(m.sender, receiver, m.payload, lost);
    }
    if (lost) {
      ++lost_;
      return;
    }
    ++delivered_;
    receive(receiver, m.sender, std::as_const(m.payload));
  }

  const physics::World* world_;
  Options options_;
  core::Rng rng_;
  std::vector<Pending> queue_;
  Observer observer_;
  std::uint64_t sent_ = 0;
  std::uint64_t delivered_ = 0;
  std::uint64_t lost_ = 0;
  std::uint64_t out_of_range_ = 0;
  // deliver()'s view of the robots, and with a range their grid. Kept between calls so that
  // delivery allocates nothing once they have grown.
  std::vector<physics::Vec2> positions_;
  std::vector<unsigned char> failed_;
  std::uint64_t live_ = 0;
  double grid_x0_ = 0.0;
  double grid_y0_ = 0.0;
  double inv_cell_ = 1.0;
  int cells_x_ = 0;
  int cells_y_ = 0;
  std::vector<std::uint32_t> cell_start_;  // robots of cell c: [cell_start_[c], cell_start_[c+1])
  std::vector<std::uint32_t> cell_fill_;
  std::vector<std::uint32_t> robot_cell_;
  std::vector<std::uint32_t> cell_robots_;
  std::vector<std::uint32_t> near_;
};

}  // namespace collbing::caps
