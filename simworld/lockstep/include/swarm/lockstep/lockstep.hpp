// The lockstep clock protocol (DESIGN.md "Clocks"), without DDS.
//
// simworld publishes tick k, then waits until every live agent has answered
// tick k before it integrates physics to k+1. A silent agent is declared
// failed, and the others go on, by the rule of docs/resilience.md:
//   - no answer for answer_timeout_s since its last answer, with the
//     current tick unanswered, while DDS reports its heartbeat writer not
//     alive (liveliness lease expired: killed, stopped, cut off), or
//   - silent for stall_timeout_s whatever DDS reports (hung process).
// A slow but running agent (a heavy replan on a loaded machine) keeps its
// writer's liveliness, which DDS asserts from its own threads, so it is only
// failed after stall_timeout_s: load does not fail healthy agents. The
// coordinator only keeps the books; the node feeds it answers, liveliness and
// wall time.
//
// Readmission (docs/resilience.md, "Rejoin"): a failed agent that is running
// again (its heartbeat writer alive, a heartbeat after the failure that asks
// to rejoin: it holds the mission and stands by on the ground) becomes live
// again at a tick boundary, once the node reports its body safely down
// (landed under the simulator's failsafe). readmit() is called before tick k
// is published, so sim/clock(k).live lists it and every agent sees the
// rejoin at the same tick k.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "swarm/common/config.hpp"

namespace swarm::simworld {

struct LockstepParams {
  // s (wall): a live agent that has not answered the current tick, has not
  // answered at all for this long and whose heartbeat writer has lost DDS
  // liveliness is declared failed. Detection of a killed agent takes about
  // max(this, the 1 s liveliness lease).
  double answer_timeout_s = 0.5;
  // s (wall): a live agent silent this long is declared failed even though
  // DDS reports it alive (a hung process). Far above any replan on a loaded
  // 2-core machine; >= answer_timeout_s.
  double stall_timeout_s = 20.0;
  // s (wall): while it waits for answers simworld republishes the current
  // tick's sim/clock sample this often, so that an agent's input timeout
  // measures simworld's silence, not the length of a lockstep wait. At most
  // 0.25 s, below the agents' smallest allowed input timeout (0.5 s).
  double keepalive_period_s = 0.1;
  // s (wall): how long simworld waits at start-up for every expected agent
  // to announce itself (heartbeat) before it starts without the missing ones.
  double startup_timeout_s = 60.0;
  // Readmit a failed agent that asks to rejoin (a restarted or continued
  // process) once its body is down; false: a failed agent stays out.
  bool readmit_failed = true;
  // Simulated seconds per wall second at most (0: no limit, as fast as the
  // agents answer). A limit does not change what is simulated, only how
  // fast: each tick is published no sooner than one tick period / limit
  // after the previous one. It keeps wall-time events (a process restart,
  // an operator watching) at their real length in simulated time.
  double max_real_time_factor = 0.0;

  void load(const ConfigNode& node);
  // Cross-field checks; throws ConfigError naming the keys.
  void validate() const;
};

enum class AnswerStatus {
  kAccepted,     // first answer of a live agent to the current tick
  kDuplicate,    // already answered this tick
  kStale,        // answer to an earlier tick (arrived late)
  kFuture,       // answer to a tick not yet published: a protocol violation
  kFailedAgent,  // from an agent already declared failed
  kUnknownAgent  // not in the expected set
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
  // wall_now: when the answer arrived (negative: when the tick opened).
  AnswerStatus record_answer(uint16_t id, uint64_t tick, uint32_t trajectory_seq,
                             double wall_now = -1.0);
  bool all_answered() const;
  // DDS liveliness of an agent's heartbeat writer (default: alive).
  void set_writer_alive(uint16_t id, bool alive);
  bool writer_alive(uint16_t id) const { return !writer_dead_.count(id); }
  // Wall time at which tick k was opened.
  double tick_opened() const { return tick_opened_; }
  // Declares failed, and returns, every live agent that has not answered the
  // current tick and is past its timeout (answer_timeout_s with its writer
  // not alive, stall_timeout_s otherwise).
  std::vector<uint16_t> expire(double wall_now);
  // Declares an agent failed for another reason (e.g. its UAV crashed).
  void declare_failed(uint16_t id);

  // A new heartbeat writer appeared for an agent that already had one: a
  // new process with its id (a restart) replaced the one simworld waits
  // for, which cannot answer any more. A live agent is declared failed at
  // once (true); the new process rejoins by the readmission rule. (Without
  // this, the new writer's liveliness would keep the dead process from the
  // liveliness rule and only the stall timeout would fail it.)
  bool writer_replaced(uint16_t id);
  // A heartbeat of a failed agent asking to rejoin, with the last tick the
  // agent ran (heartbeat.last_tick). It counts only if that tick came after
  // the failure: the agent has then seen a clock that does not list it, so
  // the next listing is its readmission, not a tick of its predecessor's.
  // Ignored for live agents.
  void request_rejoin(uint16_t id, uint64_t last_tick);
  // Failed agents whose request stands and whose writer is alive, ascending;
  // empty when readmit_failed is off.
  std::vector<uint16_t> rejoin_candidates() const;
  // Makes a candidate live again from the next tick opened (call between
  // ticks, before publishing the clock). Its books start afresh except the
  // trajectory seq, which the agent continues above. False for an agent that
  // is not a candidate.
  bool readmit(uint16_t id);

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
  std::map<uint16_t, double> last_answer_wall_;
  std::optional<double> startup_began_;
  std::set<uint16_t> writer_dead_;
  std::set<uint16_t> rejoin_requested_;
  std::map<uint16_t, uint64_t> failed_at_tick_;  // the tick open when it failed
  uint64_t tick_ = 0;
  double tick_opened_ = 0.0;
};

}  // namespace swarm::simworld
