// The lockstep clock protocol (DESIGN.md "Clocks"), without DDS.
//
// simworld publishes tick k, then waits until every live agent has answered
// tick k before it integrates physics to k+1. An agent that does not answer
// within a wall-clock timeout is declared failed and the others go on. The
// coordinator only keeps the books; the node feeds it answers and wall time.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "swarm/common/config.hpp"

namespace swarm::simworld {

struct LockstepParams {
  // s (wall): how long simworld waits for one tick's answers before it
  // declares the silent agents failed. Long enough for a replan on a loaded
  // 2-core machine, short enough to notice a killed agent quickly.
  double answer_timeout_s = 2.0;
  // s (wall): how long simworld waits at start-up for every expected agent
  // to announce itself (heartbeat) before it starts without the missing ones.
  double startup_timeout_s = 60.0;

  void load(const ConfigNode& node);
};

enum class AnswerStatus {
  kAccepted,    // first answer of a live agent to the current tick
  kDuplicate,   // already answered this tick
  kStale,       // answer to an earlier tick (arrived late)
  kFuture,      // answer to a tick not yet published: a protocol violation
  kFailedAgent, // from an agent already declared failed
  kUnknownAgent // not in the expected set
};

const char* to_string(AnswerStatus status);

class LockstepCoordinator {
 public:
  LockstepCoordinator(std::vector<uint16_t> expected_ids, LockstepParams params);

  // Start-up: agents announce themselves before tick 1; the start-up timeout
  // runs from begin_startup.
  void begin_startup(double wall_now);
  void mark_joined(uint16_t id);
  bool all_joined() const;
  bool startup_expired(double wall_now) const;
  // Ends start-up: agents that never joined are declared failed and returned.
  std::vector<uint16_t> finish_startup();

  // Opens tick k (k increases by one each call) at wall time `wall_now`.
  void begin_tick(uint64_t tick, double wall_now);
  AnswerStatus record_answer(uint16_t id, uint64_t tick, uint32_t trajectory_seq);
  bool all_answered() const;
  // Wall time at which unanswered agents of the current tick fail.
  double deadline() const { return deadline_; }
  // If the deadline has passed, declares every live agent that has not
  // answered the current tick failed and returns them (else returns none).
  std::vector<uint16_t> expire(double wall_now);
  // Declares an agent failed for another reason (e.g. its UAV crashed).
  void declare_failed(uint16_t id);

  uint64_t tick() const { return tick_; }
  const std::set<uint16_t>& live() const { return live_; }
  const std::set<uint16_t>& failed() const { return failed_; }
  // Newest trajectory seq an agent reported (0 if none).
  uint32_t trajectory_seq(uint16_t id) const;

 private:
  std::set<uint16_t> expected_;
  LockstepParams params_;
  std::set<uint16_t> joined_;
  std::set<uint16_t> live_;
  std::set<uint16_t> failed_;
  std::set<uint16_t> answered_;
  std::map<uint16_t, uint32_t> trajectory_seq_;
  std::optional<double> startup_began_;
  uint64_t tick_ = 0;
  double deadline_ = 0.0;
};

}  // namespace swarm::simworld
