// The agent's mission state machine:
//
//   BOOT -> READY -> MISSION_RECEIVED -> TAKEOFF -> EXECUTING -> RETURN_HOME
//        -> LANDING -> LANDED
//
// ABORT (hover, then land), RETURN_HOME and LAND commands are honoured in any
// airborne state; FAILSAFE (clock or state lost) hovers, then lands. An agent
// that simworld dropped goes back to MISSION_RECEIVED to rejoin (on_dropped). The
// machine only decides states; the node and the flight code act on them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "swarm/common/swarm_link.hpp"

namespace swarm::agent {

// MissionState and MissionCommand are swarm/common/swarm_link.hpp's: the
// heartbeat and gs/command carry them to the other processes.

// What the flight code reports back each tick.
struct FlightProgress {
  bool have_state = false;     // a valid own state was received
  bool landed = false;         // on the ground (simulator flag or estimate)
  bool takeoff_done = false;   // reached the take-off altitude
  bool route_done = false;     // the mission route (incl. last service) is complete
  bool at_home = false;        // above home, ready to descend
  bool hover_settled = false;  // hovering after an abort or failsafe hold
  bool inputs_lost = false;    // clock or state silent beyond the timeout
};

class MissionStateMachine {
 public:
  MissionState state() const { return state_; }
  uint32_t mission_id() const { return mission_id_; }
  // Reason of the last transition, for the log.
  const std::string& last_reason() const { return reason_; }

  // A validated mission that includes this UAV arrived. Accepted in READY
  // and MISSION_RECEIVED (a newer mission replaces the old one before
  // take-off), and in STANDBY and REJECTED; returns false otherwise.
  bool on_mission(uint32_t mission_id);
  // A validated mission that does not give this UAV a slot but lists it as
  // standing by: READY, MISSION_RECEIVED or REJECTED -> STANDBY (on the
  // ground, no formation member). Returns whether the state changed.
  bool on_standby(uint32_t mission_id);
  // The mission cannot be flown by this UAV (its reference misses a
  // window, ...): READY or MISSION_RECEIVED -> REJECTED with `reason`, which
  // the heartbeat carries to the ground station. A newer mission may still
  // be taken. Returns whether the state changed.
  bool on_rejected(uint32_t mission_id, std::string reason);
  // A command for the current mission took effect. Returns whether the
  // state changed.
  bool on_command(uint32_t mission_id, MissionCommand command);
  // simworld dropped this agent (lockstep, docs/resilience.md "Rejoin"):
  // from a flying state it goes back to MISSION_RECEIVED, where it stands by
  // (motors off, simworld's failsafe owns the body) until it is readmitted
  // and EXECUTE takes effect again. Returns whether the state changed; not
  // from BOOT, READY, LANDED (nothing to rejoin).
  bool on_dropped();
  // Called every tick with the flight code's report. Returns whether the
  // state changed.
  bool on_tick(const FlightProgress& progress);

  // True in states in which the UAV should be flying.
  bool airborne_state() const;

 private:
  bool go(MissionState next, std::string reason);
  MissionState state_ = MissionState::kBoot;
  uint32_t mission_id_ = 0;
  std::string reason_;
};

}  // namespace swarm::agent
