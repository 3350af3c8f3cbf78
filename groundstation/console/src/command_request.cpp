#include "swarm/console/command_request.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>

namespace swarm::console {
namespace {

CommandRefusal refuse(int status, std::string reason) { return {status, std::move(reason)}; }

}  // namespace

std::variant<CommandRequest, CommandRefusal> parse_command_request(
    std::string_view body, std::optional<uint32_t> observed_mission_id) {
  if (body.size() > kMaxCommandBodyBytes) {
    return refuse(413, "request body over " + std::to_string(kMaxCommandBodyBytes) + " bytes");
  }
  const nlohmann::json j = nlohmann::json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return refuse(400, "request body is not valid JSON");
  if (!j.is_object()) return refuse(400, "request body must be a JSON object");
  const std::set<std::string> known = {"command", "mission_id", "confirm"};
  for (const auto& [key, value] : j.items()) {
    if (!known.count(key)) return refuse(400, "unknown field '" + key + "'");
  }
  if (!j.contains("command") || !j["command"].is_string()) {
    return refuse(400, "field 'command' (string) is missing");
  }
  const std::string kind = j["command"].get<std::string>();
  CommandRequest r;
  if (kind == "ABORT") {
    r.command = MissionCommand::kAbort;
  } else if (kind == "RETURN_HOME") {
    r.command = MissionCommand::kReturnHome;
  } else if (kind == "LAND") {
    r.command = MissionCommand::kLand;
  } else if (kind == "EXECUTE") {
    return refuse(400,
                  "field 'command': EXECUTE is sent by the ground station once every agent "
                  "holds the mission");
  } else {
    return refuse(400, "field 'command': '" + kind + "' is not ABORT, RETURN_HOME or LAND");
  }
  if (!j.contains("confirm") || !j["confirm"].is_boolean() || !j["confirm"].get<bool>()) {
    return refuse(400, "field 'confirm' must be true (the operator confirms every command)");
  }
  if (!j.contains("mission_id") || !j["mission_id"].is_number_unsigned()) {
    return refuse(400, "field 'mission_id' (unsigned integer) is missing");
  }
  const uint64_t id = j["mission_id"].get<uint64_t>();
  if (!observed_mission_id) return refuse(409, "no mission observed on gs/mission yet");
  if (id != *observed_mission_id) {
    return refuse(409, "field 'mission_id': " + std::to_string(id) +
                           " is not the observed mission " + std::to_string(*observed_mission_id));
  }
  r.mission_id = static_cast<uint32_t>(id);
  return r;
}

uint32_t next_command_seq(std::optional<uint32_t> newest_seen, std::optional<uint32_t> own_last) {
  uint32_t next = kFirstConsoleSeq;
  if (newest_seen) next = std::max(next, *newest_seen + 1);
  if (own_last) next = std::max(next, *own_last + 1);
  return next;
}

std::variant<DispatchRequest, CommandRefusal> parse_dispatch_request(
    std::string_view body, uint64_t current_plan_version) {
  if (body.size() > kMaxCommandBodyBytes) {
    return refuse(413, "request body over " + std::to_string(kMaxCommandBodyBytes) + " bytes");
  }
  const nlohmann::json j = nlohmann::json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return refuse(400, "request body is not valid JSON");
  if (!j.is_object()) return refuse(400, "request body must be a JSON object");
  for (const auto& [key, value] : j.items()) {
    if (key != "plan_version" && key != "confirm")
      return refuse(400, "unknown field '" + key + "'");
  }
  if (!j.contains("confirm") || !j["confirm"].is_boolean() || !j["confirm"].get<bool>()) {
    return refuse(400, "field 'confirm' must be true (the operator confirms the dispatch)");
  }
  if (!j.contains("plan_version") || !j["plan_version"].is_number_unsigned()) {
    return refuse(400, "field 'plan_version' (unsigned integer) is missing");
  }
  const uint64_t version = j["plan_version"].get<uint64_t>();
  if (current_plan_version == 0) return refuse(409, "there is no plan to dispatch");
  if (version != current_plan_version) {
    return refuse(409, "field 'plan_version': " + std::to_string(version) +
                           " is not the current plan " + std::to_string(current_plan_version) +
                           " (it changed since the page showed it)");
  }
  return DispatchRequest{version};
}

uint32_t dispatch_mission_id(uint32_t scenario_mission_id, std::optional<uint32_t> observed) {
  if (!observed) return scenario_mission_id;
  return std::max(scenario_mission_id, *observed + 1);
}

}  // namespace swarm::console
