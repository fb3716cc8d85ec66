// CBCommunication: a simulated broadcast radio, generic over the payload type (it knows nothing
// about DEMiR-CF's messages).
//
// A message broadcast during turn t is delivered by the first deliver() call made in a later
// turn (normally at the start of turn t + 1). Every other robot that is not failed at delivery
// and lies within range() of where the sender was when it sent (range 0 = unlimited) gets a
// copy, unless that copy is lost: each (message, receiver) pair is lost with probability loss(),
// drawn from the radio's own seeded Rng. The order is fixed: messages in send order, receivers
// in increasing id order, so the same seed gives the same deliveries and the same losses.
#pragma once

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "collbing/core/random.h"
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
  /// receive(receiver, sender, payload) for each copy that arrives, in the order above.
  template <class Receive>
  void deliver(Receive&& receive) {
    const core::Turn now = world_->turn();
    std::vector<Pending> later;
    const std::size_t robots = world_->robotCount();
    for (Pending& m : queue_) {
      if (m.turn >= now) {
        later.push_back(std::move(m));
        continue;
      }
      for (std::uint32_t i = 0; i < robots; ++i) {
        const physics::RobotId receiver{i};
        if (receiver == m.sender || world_->failed(receiver)) {
          continue;
        }
        if (options_.range > 0.0 &&
            physics::dist(world_->robotPosition(receiver), m.from) > options_.range) {
          ++out_of_range_;
          continue;
        }
        const bool lost = options_.loss > 0.0 && rng_.chance(options_.loss);
        if (observer_) {
          observer_(m.sender, receiver, m.payload, lost);
        }
        if (lost) {
          ++lost_;
          continue;
        }
        ++delivered_;
        receive(receiver, m.sender, std::as_const(m.payload));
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

  const physics::World* world_;
  Options options_;
  core::Rng rng_;
  std::vector<Pending> queue_;
  Observer observer_;
  std::uint64_t sent_ = 0;
  std::uint64_t delivered_ = 0;
  std::uint64_t lost_ = 0;
  std::uint64_t out_of_range_ = 0;
};

}  // namespace collbing::caps
