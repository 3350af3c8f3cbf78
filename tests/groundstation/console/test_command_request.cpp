#include <gtest/gtest.h>

#include "swarm/console/command_request.hpp"

namespace swarm::console {
namespace {

constexpr uint32_t kMission = 7;

CommandRefusal refusal(const std::string& body, std::optional<uint32_t> mission = kMission) {
  const auto r = parse_command_request(body, mission);
  if (const auto* c = std::get_if<CommandRefusal>(&r)) return *c;
  ADD_FAILURE() << "accepted: " << body;
  return {};
}

TEST(ConsoleCommandRequest, AcceptsTheThreeSwarmCommands) {
  const std::pair<const char*, MissionCommand> cases[] = {
      {"ABORT", MissionCommand::kAbort},
      {"RETURN_HOME", MissionCommand::kReturnHome},
      {"LAND", MissionCommand::kLand}};
  for (const auto& [name, kind] : cases) {
    const std::string body =
        std::string(R"({"command": ")") + name + R"(", "mission_id": 7, "confirm": true})";
    const auto r = parse_command_request(body, kMission);
    ASSERT_TRUE(std::holds_alternative<CommandRequest>(r)) << name;
    EXPECT_EQ(std::get<CommandRequest>(r).command, kind);
    EXPECT_EQ(std::get<CommandRequest>(r).mission_id, kMission);
  }
}

TEST(ConsoleCommandRequest, RefusesWithTheReason) {
  struct Case {
    std::string body;
    int status;
    std::string reason_part;
  };
  const Case cases[] = {
      {"not json", 400, "not valid JSON"},
      {"[1, 2]", 400, "JSON object"},
      {R"({"mission_id": 7, "confirm": true})", 400, "'command'"},
      {R"({"command": 3, "mission_id": 7, "confirm": true})", 400, "'command'"},
      {R"({"command": "FLY", "mission_id": 7, "confirm": true})", 400, "'FLY' is not"},
      {R"({"command": "EXECUTE", "mission_id": 7, "confirm": true})", 400, "ground station"},
      {R"({"command": "LAND", "mission_id": 7})", 400, "'confirm'"},
      {R"({"command": "LAND", "mission_id": 7, "confirm": false})", 400, "'confirm'"},
      {R"({"command": "LAND", "mission_id": 7, "confirm": "yes"})", 400, "'confirm'"},
      {R"({"command": "LAND", "confirm": true})", 400, "'mission_id'"},
      {R"({"command": "LAND", "mission_id": -7, "confirm": true})", 400, "'mission_id'"},
      {R"({"command": "LAND", "mission_id": "7", "confirm": true})", 400, "'mission_id'"},
      {R"({"command": "LAND", "mission_id": 8, "confirm": true})", 409, "not the observed"},
      {R"({"command": "LAND", "mission_id": 7, "confirm": true, "seq": 5})", 400, "'seq'"},
      {std::string(kMaxCommandBodyBytes + 1, ' '), 413, "over"},
  };
  for (const Case& c : cases) {
    const CommandRefusal r = refusal(c.body);
    EXPECT_EQ(r.http_status, c.status) << c.body;
    EXPECT_NE(r.reason.find(c.reason_part), std::string::npos) << c.body << " -> " << r.reason;
  }
}

TEST(ConsoleCommandRequest, RefusedBeforeAnyMissionIsSeen) {
  const CommandRefusal r =
      refusal(R"({"command": "LAND", "mission_id": 7, "confirm": true})", std::nullopt);
  EXPECT_EQ(r.http_status, 409);
  EXPECT_NE(r.reason.find("no mission"), std::string::npos) << r.reason;
}

TEST(ConsoleCommandRequest, SequenceExceedsEverythingSeenAndSent) {
  EXPECT_EQ(next_command_seq(std::nullopt, std::nullopt), kFirstConsoleSeq);
  EXPECT_EQ(next_command_seq(3, std::nullopt), kFirstConsoleSeq);  // the dispatcher's EXECUTE
  EXPECT_EQ(next_command_seq(1500, std::nullopt), 1501u);          // groundstation command --seq
  EXPECT_EQ(next_command_seq(3, 1000), 1001u);                     // before our own is seen back
  EXPECT_EQ(next_command_seq(1200, 1001), 1201u);
}

TEST(ConsoleDispatchRequest, AcceptsTheConfirmedCurrentPlan) {
  const auto r = parse_dispatch_request(R"({"plan_version": 3, "confirm": true})", 3);
  ASSERT_TRUE(std::holds_alternative<DispatchRequest>(r));
  EXPECT_EQ(std::get<DispatchRequest>(r).plan_version, 3u);
}

TEST(ConsoleDispatchRequest, RefusesWithTheReason) {
  struct Case {
    std::string body;
    uint64_t current;
    int status;
    std::string reason_part;
  };
  const Case cases[] = {
      {"{", 3, 400, "not valid JSON"},
      {R"({"plan_version": 3})", 3, 400, "'confirm' must be true"},
      {R"({"plan_version": 3, "confirm": false})", 3, 400, "'confirm' must be true"},
      {R"({"confirm": true})", 3, 400, "'plan_version'"},
      {R"({"plan_version": -1, "confirm": true})", 3, 400, "'plan_version'"},
      {R"({"plan_version": 2, "confirm": true})", 3, 409, "not the current plan 3"},
      {R"({"plan_version": 0, "confirm": true})", 0, 409, "no plan"},
      {R"({"plan_version": 3, "confirm": true, "now": 1})", 3, 400, "unknown field 'now'"},
  };
  for (const Case& c : cases) {
    const auto r = parse_dispatch_request(c.body, c.current);
    ASSERT_TRUE(std::holds_alternative<CommandRefusal>(r)) << c.body;
    const CommandRefusal& refusal = std::get<CommandRefusal>(r);
    EXPECT_EQ(refusal.http_status, c.status) << c.body;
    EXPECT_NE(refusal.reason.find(c.reason_part), std::string::npos)
        << c.body << ": " << refusal.reason;
  }
}

TEST(ConsoleDispatchRequest, MissionIdIsNewToTheSwarm) {
  EXPECT_EQ(dispatch_mission_id(7, std::nullopt), 7u);
  EXPECT_EQ(dispatch_mission_id(7, 7), 8u);
  EXPECT_EQ(dispatch_mission_id(7, 2), 7u);
  EXPECT_EQ(dispatch_mission_id(7, 12), 13u);
}

}  // namespace
}  // namespace swarm::console
