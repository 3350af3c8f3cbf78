#include "swarm/common/swarm_link.hpp"

namespace swarm {

const char* to_string(MissionState s) {
  switch (s) {
    case MissionState::kBoot:
      return "BOOT";
    case MissionState::kReady:
      return "READY";
    case MissionState::kMissionReceived:
      return "MISSION_RECEIVED";
    case MissionState::kTakeoff:
      return "TAKEOFF";
    case MissionState::kExecuting:
      return "EXECUTING";
    case MissionState::kReturnHome:
      return "RETURN_HOME";
    case MissionState::kLanding:
      return "LANDING";
    case MissionState::kLanded:
      return "LANDED";
    case MissionState::kFailsafe:
      return "FAILSAFE";
    case MissionState::kAborted:
      return "ABORTED";
    case MissionState::kStandby:
      return "STANDBY";
    case MissionState::kRejected:
      return "REJECTED";
  }
  return "UNKNOWN";
}

const char* to_string(MissionCommand c) {
  switch (c) {
    case MissionCommand::kExecute:
      return "EXECUTE";
    case MissionCommand::kAbort:
      return "ABORT";
    case MissionCommand::kReturnHome:
      return "RETURN_HOME";
    case MissionCommand::kLand:
      return "LAND";
  }
  return "UNKNOWN";
}

}  // namespace swarm
