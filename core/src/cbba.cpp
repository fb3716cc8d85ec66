#include "collbing/core/cbba.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace collbing::core {

namespace {

constexpr double kEpsilon = 1e-9;
constexpr Turn kNever = std::numeric_limits<Turn>::min() / 2;

}  // namespace

Cbba::Cbba(AgentId self, CapabilitySet capabilities, CbbaConfig config, Dependencies deps)
    : self_(std::move(self)),
      capabilities_(std::move(capabilities)),
      config_(config),
      deps_(std::move(deps)) {}

void Cbba::addTask(const Task& task) {
  if (tasks_.count(task.id) != 0 || achieved_.count(task.id) != 0) {
    return;
  }
  tasks_.emplace(task.id, Row{task, {}, 0.0});
  changed_ = true;
}

void Cbba::removeTask(const TaskId& task) {
  dropFrom(task);
  changed_ = tasks_.erase(task) != 0 || changed_;
}

void Cbba::dropFrom(const TaskId& task) {
  const auto at = std::find(bundle_.begin(), bundle_.end(), task);
  if (at != bundle_.end()) {
    for (auto it = at; it != bundle_.end(); ++it) {
      auto row = tasks_.find(*it);
      if (row != tasks_.end() && row->second.winner == self_) {
        resetRow(row->second);
      }
    }
    if (committed_ && std::find(at, bundle_.end(), *committed_) != bundle_.end()) {
      committed_.reset();
    }
    bundle_.erase(at, bundle_.end());
    changed_ = true;
  }
}

void Cbba::achieved(const TaskId& task) {
  auto it = tasks_.find(task);
  if (it == tasks_.end()) {
    return;
  }
  const Task t = it->second.task;
  removeTask(task);
  achieved_.emplace(task, t);
  changed_ = true;
}

void Cbba::retry(const TaskId& task) {
  if (refused_.erase(task) != 0) {
    changed_ = true;
  }
}

void Cbba::refuse(const TaskId& task) {
  refused_.insert(task);
  dropFrom(task);
  auto row = tasks_.find(task);
  if (row != tasks_.end() && row->second.winner == self_) {
    resetRow(row->second);
  }
}

void Cbba::commit(const TaskId& task) {
  if (bundle_.empty() || bundle_.front() != task) {
    return;
  }
  Row& row = tasks_.at(task);
  const double committed = kCommittedFactor * config_.reward;
  if (row.bid != committed) {
    row.bid = committed;
    changed_ = true;
  }
  committed_ = task;
}

std::optional<TaskId> Cbba::head() const {
  if (bundle_.empty() || failed_) {
    return std::nullopt;
  }
  return bundle_.front();
}

AgentId Cbba::winner(const TaskId& task) const {
  auto it = tasks_.find(task);
  return it == tasks_.end() ? AgentId{} : it->second.winner;
}

double Cbba::bid(const TaskId& task) const {
  auto it = tasks_.find(task);
  return it == tasks_.end() ? 0.0 : it->second.bid;
}

double Cbba::score(const Task& task, const Task* previous) const {
  CostContext c;
  c.agent = self_;
  c.location = location_;
  c.current_task = previous;
  c.now = deps_.clock.now();
  const double cost = std::max(0.0, deps_.costs.getCost(task, c));
  return config_.reward * std::pow(config_.discount, cost);
}

bool Cbba::outbids(double bid, const AgentId& who, const Row& row) const {
  if (row.winner.empty()) {
    return bid > kEpsilon;
  }
  if (bid > row.bid + kEpsilon) {
    return true;
  }
  return std::abs(bid - row.bid) <= kEpsilon && who < row.winner;
}

void Cbba::buildBundle() {
  while (static_cast<int>(bundle_.size()) < config_.bundle_size) {
    const Task* previous = bundle_.empty() ? nullptr : &tasks_.at(bundle_.back()).task;
    const double cap =
        bundle_.empty() ? std::numeric_limits<double>::infinity() : tasks_.at(bundle_.back()).bid;
    Row* best = nullptr;
    double best_score = 0.0;
    for (auto& [id, row] : tasks_) {
      if (refused_.count(id) != 0 || row.winner == self_ ||
          !capabilities_.containsAll(row.task.required) || !deps_.listener.mayBid(row.task)) {
        continue;
      }
      const double s = std::min(score(row.task, previous), cap);
      if (outbids(s, self_, row) && s > best_score + kEpsilon) {
        best = &row;
        best_score = s;
      }
    }
    if (best == nullptr) {
      return;
    }
    best->winner = self_;
    best->bid = best_score;
    bundle_.push_back(best->task.id);
    changed_ = true;
  }
}

void Cbba::resetRow(Row& row) {
  if (!row.winner.empty() || row.bid != 0.0) {
    row.winner = {};
    row.bid = 0.0;
    changed_ = true;
  }
}

void Cbba::releaseLost() {
  std::size_t n = 0;
  while (n < bundle_.size()) {
    auto it = tasks_.find(bundle_[n]);
    if (it == tasks_.end() || it->second.winner != self_) {
      break;
    }
    ++n;
  }
  if (n == bundle_.size()) {
    return;
  }
  // Tasks after the first lost one were bid for assuming it: they are released (reset).
  for (std::size_t k = n + 1; k < bundle_.size(); ++k) {
    auto it = tasks_.find(bundle_[k]);
    if (it != tasks_.end() && it->second.winner == self_) {
      resetRow(it->second);
    }
  }
  if (committed_ && std::find(bundle_.begin() + static_cast<std::ptrdiff_t>(n), bundle_.end(),
                              *committed_) != bundle_.end()) {
    committed_.reset();
  }
  bundle_.resize(n);
  changed_ = true;
}

Turn Cbba::heardOf(const AgentId& agent) const {
  if (agent == self_) {
    return deps_.clock.now();
  }
  auto it = heard_.find(agent);
  return it == heard_.end() ? kNever : it->second;
}

Turn Cbba::theirNewsOf(const CbbaMessage& m, const AgentId& agent) const {
  if (agent == m.sender) {
    return m.sent_at;
  }
  auto it = m.heard.find(agent);
  return it == m.heard.end() ? kNever : it->second;
}

// The paper's Table 1, for one task: k = sender, i = this agent. "Newer(m)": the sender's news
// of agent m is more recent than ours.
void Cbba::resolve(Row& mine, const CbbaRow& theirs, const CbbaMessage& m) {
  const AgentId& k = m.sender;
  const AgentId& i = self_;
  const AgentId& zk = theirs.winner;
  const AgentId zi = mine.winner;
  const double yk = theirs.bid;
  const auto newer = [&](const AgentId& a) { return theirNewsOf(m, a) > heardOf(a); };
  const auto update = [&] {
    if (mine.winner != zk || mine.bid != yk) {
      mine.winner = zk;
      mine.bid = yk;
      changed_ = true;
    }
  };
  const auto reset = [&] { resetRow(mine); };
  const auto higher = [&] { return outbids(yk, zk, mine); };  // (yk, zk) beats (yi, zi)

  if (zk == k) {  // the sender believes it wins
    if (zi == i) {
      if (higher()) {
        update();
      }
    } else if (zi == k || zi.empty()) {
      update();
    } else if (newer(zi) || higher()) {
      update();
    }
  } else if (zk == i) {  // the sender believes we win
    if (zi == k) {
      reset();
    } else if (!zi.empty() && zi != i && newer(zi)) {
      reset();
    }
  } else if (!zk.empty()) {  // the sender believes a third agent m wins
    if (zi == i) {
      if (newer(zk) && higher()) {
        update();
      }
    } else if (zi == k) {
      if (newer(zk)) {
        update();
      } else {
        reset();
      }
    } else if (zi == zk) {
      if (newer(zk)) {
        update();
      }
    } else if (!zi.empty()) {  // a fourth agent n
      if (newer(zi)) {
        if (theirNewsOf(m, zk) >= heardOf(zk)) {
          update();
        } else {
          reset();
        }
      } else if (newer(zk) && higher()) {
        update();
      }
    } else if (newer(zk)) {
      update();
    }
  } else {  // the sender believes nobody wins
    if (zi == k) {
      update();
    } else if (!zi.empty() && zi != i && newer(zi)) {
      update();
    }
  }
}

void Cbba::receive(const CbbaMessage& m) {
  if (failed_ || m.sender == self_) {
    return;
  }
  // Tasks first (so that an achievement never arrives before what it created), then
  // achievements, then the table.
  for (const CbbaRow& r : m.rows) {
    if (tasks_.count(r.task.id) == 0 && achieved_.count(r.task.id) == 0) {
      tasks_.emplace(r.task.id, Row{r.task, {}, 0.0});
      changed_ = true;
      deps_.listener.taskLearned(r.task);
    }
  }
  for (const Task& t : m.achieved) {
    if (achieved_.count(t.id) != 0) {
      continue;
    }
    if (tasks_.count(t.id) == 0) {
      deps_.listener.taskLearned(t);
    }
    removeTask(t.id);
    achieved_.emplace(t.id, t);
    changed_ = true;
    deps_.listener.taskAchievedElsewhere(t);
  }
  for (const CbbaRow& r : m.rows) {
    auto it = tasks_.find(r.task.id);
    if (it != tasks_.end()) {
      resolve(it->second, r, m);
    }
  }
  for (const auto& [agent, turn] : m.heard) {
    if (agent != self_) {
      auto [it, inserted] = heard_.emplace(agent, turn);
      it->second = std::max(it->second, turn);
    }
  }
  auto [it, inserted] = heard_.emplace(m.sender, m.sent_at);
  it->second = std::max(it->second, m.sent_at);
  releaseLost();
}

void Cbba::tick() {
  if (failed_) {
    return;
  }
  const Turn now = deps_.clock.now();
  for (auto& [id, row] : tasks_) {
    if (!row.winner.empty() && row.winner != self_ && now - heardOf(row.winner) > config_.silence) {
      resetRow(row);
    }
  }
  releaseLost();
  buildBundle();
  if (changed_ || last_sent_ < 0 || now - last_sent_ >= config_.heartbeat) {
    broadcast();
  }
}

void Cbba::broadcast() {
  CbbaMessage m;
  m.sender = self_;
  m.sent_at = deps_.clock.now();
  m.rows.reserve(tasks_.size());
  for (const auto& [id, row] : tasks_) {
    m.rows.push_back({row.task, row.winner, row.bid});
  }
  m.heard = heard_;
  m.achieved.reserve(achieved_.size());
  for (const auto& [id, t] : achieved_) {
    m.achieved.push_back(t);
  }
  changed_ = false;
  last_sent_ = m.sent_at;
  ++sent_;
  deps_.send(std::move(m));
}

void Cbba::failed() {
  failed_ = true;
  for (auto& [id, row] : tasks_) {
    if (row.winner == self_) {
      resetRow(row);
    }
  }
  bundle_.clear();
  committed_.reset();
}

void Cbba::recovered() {
  failed_ = false;
  changed_ = true;
}

}  // namespace collbing::core
