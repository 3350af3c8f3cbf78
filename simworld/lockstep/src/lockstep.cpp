#include "swarm/simworld/lockstep.hpp"

namespace swarm::simworld {

void LockstepParams::load(const ConfigNode& node) {
  node.read("answer_timeout_s", answer_timeout_s, Bounds<double>{0.01, 600.0});
  node.read("startup_timeout_s", startup_timeout_s, Bounds<double>{0.1, 3600.0});
  node.reject_unknown_keys();
}

const char* to_string(AnswerStatus status) {
  switch (status) {
    case AnswerStatus::kAccepted: return "accepted";
    case AnswerStatus::kDuplicate: return "duplicate";
    case AnswerStatus::kStale: return "stale";
    case AnswerStatus::kFuture: return "future tick";
    case AnswerStatus::kFailedAgent: return "from a failed agent";
    case AnswerStatus::kUnknownAgent: return "from an unknown agent";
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
  deadline_ = wall_now + params_.answer_timeout_s;
}

AnswerStatus LockstepCoordinator::record_answer(uint16_t id, uint64_t tick,
                                                uint32_t trajectory_seq) {
  if (!expected_.count(id)) return AnswerStatus::kUnknownAgent;
  if (failed_.count(id)) return AnswerStatus::kFailedAgent;
  if (tick > tick_) return AnswerStatus::kFuture;
  if (tick < tick_) return AnswerStatus::kStale;
  if (!answered_.insert(id).second) return AnswerStatus::kDuplicate;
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
  if (wall_now < deadline_) return newly_failed;
  for (uint16_t id : live_) {
    if (!answered_.count(id)) newly_failed.push_back(id);
  }
  for (uint16_t id : newly_failed) declare_failed(id);
  return newly_failed;
}

void LockstepCoordinator::declare_failed(uint16_t id) {
  if (!expected_.count(id)) return;
  live_.erase(id);
  failed_.insert(id);
}

uint32_t LockstepCoordinator::trajectory_seq(uint16_t id) const {
  auto it = trajectory_seq_.find(id);
  return it == trajectory_seq_.end() ? 0 : it->second;
}

}  // namespace swarm::simworld
