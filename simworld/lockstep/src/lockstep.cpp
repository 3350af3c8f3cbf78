#include "swarm/lockstep/lockstep.hpp"

#include <algorithm>

namespace swarm::simworld {

void LockstepParams::load(const ConfigNode& node) {
  node.read("answer_timeout_s", answer_timeout_s, Bounds<double>{0.01, 600.0});
  node.read("stall_timeout_s", stall_timeout_s, Bounds<double>{0.01, 3600.0});
  node.read("keepalive_period_s", keepalive_period_s, Bounds<double>{0.01, 0.25});
  node.read("startup_timeout_s", startup_timeout_s, Bounds<double>{0.1, 3600.0});
  node.read("readmit_failed", readmit_failed);
  node.read("max_real_time_factor", max_real_time_factor, Bounds<double>{0.0, 1000.0});
  node.reject_unknown_keys();
  validate();
}

void LockstepParams::validate() const {
  if (stall_timeout_s < answer_timeout_s) {
    throw ConfigError("lockstep.stall_timeout_s (" + std::to_string(stall_timeout_s) +
                      " s) must be >= lockstep.answer_timeout_s (" +
                      std::to_string(answer_timeout_s) + " s)");
  }
}

const char* to_string(AnswerStatus status) {
  switch (status) {
    case AnswerStatus::kAccepted:
      return "accepted";
    case AnswerStatus::kDuplicate:
      return "duplicate";
    case AnswerStatus::kStale:
      return "stale";
    case AnswerStatus::kFuture:
      return "future tick";
    case AnswerStatus::kFailedAgent:
      return "from a failed agent";
    case AnswerStatus::kUnknownAgent:
      return "from an unknown agent";
  }
  return "unknown";
}

LockstepCoordinator::LockstepCoordinator(std::vector<uint16_t> expected_ids, LockstepParams params)
    : expected_(expected_ids.begin(), expected_ids.end()), params_(params) {}

void LockstepCoordinator::begin_startup(double wall_now) { startup_began_ = wall_now; }

void LockstepCoordinator::mark_joined(uint16_t id) {
  if (expected_.count(id) && !failed_.count(id)) joined_.insert(id);
}

bool LockstepCoordinator::all_joined() const { return joined_.size() == expected_.size(); }

bool LockstepCoordinator::startup_expired(double wall_now) const {
  return startup_began_ && wall_now - *startup_began_ >= params_.startup_timeout_s;
}

std::vector<uint16_t> LockstepCoordinator::finish_startup() {
  std::vector<uint16_t> missing;
  for (uint16_t id : expected_) {
    if (joined_.count(id)) {
      live_.insert(id);
    } else {
      failed_.insert(id);
      missing.push_back(id);
    }
  }
  return missing;
}

void LockstepCoordinator::begin_tick(uint64_t tick, double wall_now) {
  tick_ = tick;
  answered_.clear();
  tick_opened_ = wall_now;
}

void LockstepCoordinator::set_writer_alive(uint16_t id, bool alive) {
  if (alive) {
    writer_dead_.erase(id);
  } else if (expected_.count(id)) {
    writer_dead_.insert(id);
  }
}

AnswerStatus LockstepCoordinator::record_answer(uint16_t id, uint64_t tick, uint32_t trajectory_seq,
                                                double wall_now) {
  if (!expected_.count(id)) return AnswerStatus::kUnknownAgent;
  if (failed_.count(id)) return AnswerStatus::kFailedAgent;
  if (tick > tick_) return AnswerStatus::kFuture;
  if (tick < tick_) return AnswerStatus::kStale;
  if (!answered_.insert(id).second) return AnswerStatus::kDuplicate;
  last_answer_wall_[id] = wall_now < 0.0 ? tick_opened_ : wall_now;
  uint32_t& seq = trajectory_seq_[id];
  if (trajectory_seq > seq) seq = trajectory_seq;
  return AnswerStatus::kAccepted;
}

bool LockstepCoordinator::all_answered() const {
  for (uint16_t id : live_) {
    if (!answered_.count(id)) return false;
  }
  return true;
}

std::vector<uint16_t> LockstepCoordinator::expire(double wall_now) {
  std::vector<uint16_t> newly_failed;
  // The stall rule counts from the tick's opening (a healthy agent has
  // nothing to answer before it); the liveliness rule from the agent's last
  // answer (a dead agent has been silent since then, whenever the tick
  // opened: the second of two agents killed at once is not waited for twice).
  const double open_for = wall_now - tick_opened_;
  for (uint16_t id : live_) {
    if (answered_.count(id)) continue;
    auto last = last_answer_wall_.find(id);
    const double quiet_for = last == last_answer_wall_.end() ? open_for : wall_now - last->second;
    if (open_for >= params_.stall_timeout_s ||
        (!writer_alive(id) && quiet_for >= params_.answer_timeout_s)) {
      newly_failed.push_back(id);
    }
  }
  for (uint16_t id : newly_failed) declare_failed(id);
  return newly_failed;
}

void LockstepCoordinator::declare_failed(uint16_t id) {
  if (!expected_.count(id)) return;
  live_.erase(id);
  failed_.insert(id);
  failed_at_tick_[id] = tick_;
  // A request made before this failure does not count.
  rejoin_requested_.erase(id);
}

bool LockstepCoordinator::writer_replaced(uint16_t id) {
  if (!live_.count(id)) return false;
  declare_failed(id);
  return true;
}

void LockstepCoordinator::request_rejoin(uint16_t id, uint64_t last_tick) {
  if (!failed_.count(id)) return;
  auto at = failed_at_tick_.find(id);
  const uint64_t failed_tick = at == failed_at_tick_.end() ? 0 : at->second;
  if (last_tick > failed_tick) rejoin_requested_.insert(id);
}

std::vector<uint16_t> LockstepCoordinator::rejoin_candidates() const {
  std::vector<uint16_t> out;
  if (!params_.readmit_failed) return out;
  for (uint16_t id : rejoin_requested_) {
    if (failed_.count(id) && writer_alive(id)) out.push_back(id);
  }
  return out;
}

bool LockstepCoordinator::readmit(uint16_t id) {
  const std::vector<uint16_t> candidates = rejoin_candidates();
  if (std::find(candidates.begin(), candidates.end(), id) == candidates.end()) return false;
  failed_.erase(id);
  rejoin_requested_.erase(id);
  live_.insert(id);
  joined_.insert(id);
  // Its silence is measured from the first tick it is asked to answer.
  last_answer_wall_.erase(id);
  answered_.erase(id);
  return true;
}

uint32_t LockstepCoordinator::trajectory_seq(uint16_t id) const {
  auto it = trajectory_seq_.find(id);
  return it == trajectory_seq_.end() ? 0 : it->second;
}

}  // namespace swarm::simworld
