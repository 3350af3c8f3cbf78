#include "swarm/mission/mission_state.hpp"

namespace swarm::agent {

bool MissionStateMachine::go(MissionState next, std::string reason) {
  if (next == state_) return false;
  state_ = next;
  reason_ = std::move(reason);
  return true;
}

bool MissionStateMachine::airborne_state() const {
  switch (state_) {
    case MissionState::kTakeoff:
    case MissionState::kExecuting:
    case MissionState::kReturnHome:
    case MissionState::kLanding:
    case MissionState::kFailsafe:
    case MissionState::kAborted:
      return true;
    default:
      return false;
  }
}

namespace {

// The ground states in which a mission may be offered.
bool takes_missions(MissionState s) {
  return s == MissionState::kReady || s == MissionState::kMissionReceived ||
         s == MissionState::kStandby || s == MissionState::kRejected;
}

}  // namespace

bool MissionStateMachine::on_standby(uint32_t mission_id) {
  if (!takes_missions(state_)) return false;
  if (mission_id == mission_id_ && state_ == MissionState::kStandby) return false;
  mission_id_ = mission_id;
  return go(MissionState::kStandby,
            "mission " + std::to_string(mission_id) + ": not selected, standing by");
}

bool MissionStateMachine::on_rejected(uint32_t mission_id, std::string reason) {
  if (state_ != MissionState::kReady && state_ != MissionState::kMissionReceived) return false;
  mission_id_ = mission_id;
  return go(MissionState::kRejected, std::move(reason));
}

bool MissionStateMachine::on_mission(uint32_t mission_id) {
  if (!takes_missions(state_)) return false;
  if (mission_id == mission_id_ && state_ == MissionState::kMissionReceived) return false;
  mission_id_ = mission_id;
  reason_ = "mission " + std::to_string(mission_id) + " received";
  state_ = MissionState::kMissionReceived;
  return true;
}

bool MissionStateMachine::on_command(uint32_t mission_id, MissionCommand command) {
  if (mission_id != mission_id_ || mission_id_ == 0) return false;
  const std::string why = std::string(to_string(command)) + " command";
  switch (command) {
    case MissionCommand::kExecute:
      if (state_ == MissionState::kMissionReceived) return go(MissionState::kTakeoff, why);
      return false;
    case MissionCommand::kAbort:
      if (airborne_state() && state_ != MissionState::kLanding)
        return go(MissionState::kAborted, why);
      if (state_ == MissionState::kMissionReceived) return go(MissionState::kReady, why);
      return false;
    case MissionCommand::kReturnHome:
      if (state_ == MissionState::kTakeoff || state_ == MissionState::kExecuting ||
          state_ == MissionState::kAborted) {
        return go(MissionState::kReturnHome, why);
      }
      return false;
    case MissionCommand::kLand:
      if (airborne_state()) return go(MissionState::kLanding, why);
      return false;
  }
  return false;
}

bool MissionStateMachine::on_dropped() {
  if (mission_id_ == 0 || !airborne_state()) return false;
  return go(MissionState::kMissionReceived, "dropped by simworld; standing by to rejoin");
}

bool MissionStateMachine::on_tick(const FlightProgress& p) {
  if (state_ == MissionState::kBoot) {
    return p.have_state ? go(MissionState::kReady, "own state received") : false;
  }
  if (p.inputs_lost && airborne_state() && state_ != MissionState::kFailsafe &&
      state_ != MissionState::kLanding) {
    return go(MissionState::kFailsafe, "clock or state lost");
  }
  switch (state_) {
    case MissionState::kTakeoff:
      return p.takeoff_done ? go(MissionState::kExecuting, "take-off altitude reached") : false;
    case MissionState::kExecuting:
      return p.route_done ? go(MissionState::kReturnHome, "route complete") : false;
    case MissionState::kReturnHome:
      return p.at_home ? go(MissionState::kLanding, "above home") : false;
    case MissionState::kFailsafe:
    case MissionState::kAborted:
      return p.hover_settled ? go(MissionState::kLanding, "hover settled, landing") : false;
    case MissionState::kLanding:
      return p.landed ? go(MissionState::kLanded, "touched down") : false;
    default:
      return false;
  }
}

}  // namespace swarm::agent
