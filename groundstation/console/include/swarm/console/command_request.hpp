// The console's command API: POST /api/command with a JSON body
//   {"command": "RETURN_HOME", "mission_id": 7, "confirm": true}
// is checked here before anything goes to DDS. The page sends "confirm" only
// after the operator confirmed the dialog; the mission id must be the one the
// console observes, so a page left open on an older mission cannot command
// the next one.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "swarm/common/swarm_link.hpp"

namespace swarm::console {

struct CommandRequest {
  MissionCommand command = MissionCommand::kReturnHome;
  uint32_t mission_id = 0;
};

struct CommandRefusal {
  int http_status = 400;
  std::string reason;  // names the field and what is wrong with it
};

// Longest request body read, bytes: a command is a few dozen.
inline constexpr size_t kMaxCommandBodyBytes = 4096;

// `observed_mission_id`: the mission on gs/mission, nullopt before any.
// EXECUTE is refused: the ground station sends it once every agent holds the
// mission.
std::variant<CommandRequest, CommandRefusal> parse_command_request(
    std::string_view body, std::optional<uint32_t> observed_mission_id);

// Sequence numbers: the agents act only on a command whose seq exceeds the
// last they took for the mission, whoever wrote it
// (swarm/groundstation/command_sequence.hpp). The console's first is
// kFirstConsoleSeq, so that an operator's commands stand out in the logs;
// each next one exceeds both the newest seen on gs/command and the
// console's previous. The dispatch node's EXECUTE continues above them.
inline constexpr uint32_t kFirstConsoleSeq = 1000;
uint32_t next_command_seq(std::optional<uint32_t> newest_seen, std::optional<uint32_t> own_last);

// POST /api/dispatch {"plan_version": 3, "confirm": true}: fly the editor's
// plan (mission_editor.hpp). The version must be the editor's current one,
// so that what flies is the plan the operator saw when confirming.
struct DispatchRequest {
  uint64_t plan_version = 0;
};
std::variant<DispatchRequest, CommandRefusal> parse_dispatch_request(std::string_view body,
                                                                     uint64_t current_plan_version);

// The id of a dispatched mission: the scenario's, or one above the mission
// observed on gs/mission (agents that hold a mission take a new one only
// under a new id).
uint32_t dispatch_mission_id(uint32_t scenario_mission_id, std::optional<uint32_t> observed);

}  // namespace swarm::console
