// The ground station's dispatch node in-process against synthetic agents on
// domain 177 (the ABORT test on 178: ctest runs each test as its own
// process, in parallel): a command another writer sent for the mission
// before EXECUTE (the operator console's RETURN_HOME) leaves the EXECUTE
// above its seq, which the agents then take; an ABORT before EXECUTE ends
// the mission unflown, with no EXECUTE sent and the abort in the report. A
// node (re)started after the swarm flew its mission and landed follows it
// to completion (domain 179); a node no agent answers sends no EXECUTE and
// ends (domain 174).
// Label integration: it waits on real DDS discovery (a few seconds).
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "dispatch_node.hpp"
#include "swarm/dds/convert/command.hpp"
#include "swarm/dds/entities.hpp"

namespace swarm::groundstation {
namespace {

uint32_t test_domain() {
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  if (name.rfind("Abort", 0) == 0) return 178;
  if (name.rfind("Landed", 0) == 0) return 179;
  if (name.rfind("NoAgent", 0) == 0) return 174;
  return 177;
}

// The console test's scenario: 5 agents, mission 7, an empty world.
const std::string kScenario =
    std::string(SWARM_SOURCE_DIR) + "/tests/groundstation/console/data/console_mission.yaml";
// s (wall): the longest any step below waits for DDS.
constexpr double kWaitS = 10.0;
// The seq the console gives its first command (console/command_request.hpp).
constexpr uint32_t kConsoleSeq = 1000;
// s (wall): the ready timeout of the test in which no agent answers.
constexpr double kShortReadyTimeoutS = 1.0;

// One POI 4 m east of home, at cruise altitude, no window.
TimedRoute one_poi_route(const Scenario& scenario) {
  TimedRoute r;
  RouteWaypoint w;
  w.poi_id = 1;
  w.name = "east";
  w.position = scenario.home() + Eigen::Vector3d(4.0, 0.0, 2.0);
  w.planned_arrival_s = 10.0;
  w.prize = 5.0;
  r.waypoints.push_back(w);
  r.planned_return_s = 20.0;
  return r;
}

class DispatchDds : public ::testing::Test {
 protected:
  DispatchDds()
      : scenario_(Scenario::load(kScenario, std::nullopt)),
        mission_(load_mission_config(scenario_)),
        params_(fast_params(load_dispatch_params(scenario_))),
        node_(scenario_, mission_, params_, test_domain(), shutdown_, one_poi_route(scenario_),
              /*wake_on_signal=*/false),
        agents_(test_domain()),
        heartbeat_topic_(agents_),
        mission_topic_(agents_),
        command_topic_(agents_),
        mission_reader_(agents_, mission_topic_, dds::swarm_limits(5)),
        command_reader_(agents_, command_topic_, dds::swarm_limits(5)),
        console_writer_(agents_, command_topic_) {
    for (uint16_t id : mission_members(mission_, scenario_))
      heartbeat_writers_.emplace_back(id, std::make_unique<dds::Writer<swarm_msgs_Heartbeat>>(
                                              agents_, heartbeat_topic_, dds::ForUav{id}));
  }
  ~DispatchDds() override {
    node_.request_stop();
    if (run_.valid()) run_.wait();
  }

  static DispatchParams fast_params(DispatchParams p) {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    // EXECUTE only once every agent holds the mission; the test without
    // agents waits out a short timeout.
    p.ready_timeout_s = name.rfind("NoAgent", 0) == 0 ? kShortReadyTimeoutS : 2.0 * kWaitS;
    p.end_wait_s = 0.5;
    return p;
  }

  void start(const std::string& report) {
    run_ = std::async(std::launch::async, [this, report] { return node_.run(report); });
  }

  // Until the node's mission reaches the synthetic agents.
  void wait_for_mission() {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(kWaitS);
    bool seen = false;
    while (!seen && std::chrono::steady_clock::now() < until) {
      mission_reader_.take([&](const swarm_msgs_Mission& m, const dds_sample_info_t&) {
        seen = seen || m.mission_id == mission_.mission_id;
      });
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ASSERT_TRUE(seen) << "mission " << mission_.mission_id << " not received";
  }

  // Another writer's command of the mission, delivered (acknowledged by
  // every matched reader, the node's among them) before it returns.
  void send_console_command(MissionCommand kind, uint32_t seq) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(kWaitS);
    // The node's reader and this fixture's own.
    while (console_writer_.matched_readers() < 2 && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_GE(console_writer_.matched_readers(), 2);
    CommandSample c;
    c.mission_id = mission_.mission_id;
    c.command = kind;
    c.seq = seq;
    c.effective_time = 0.5;
    ASSERT_EQ(console_writer_.write(dds::to_msg(c)), DDS_RETCODE_OK);
    ASSERT_EQ(console_writer_.wait_for_acks(kWaitS), DDS_RETCODE_OK);
  }

  // One heartbeat of every member in `state`; `execute_seq` 0: no EXECUTE
  // taken yet.
  void report(swarm_msgs_AgentState state, uint32_t execute_seq, double execute_time,
              double flight_time_left) {
    for (auto& [id, writer] : heartbeat_writers_) {
      swarm_msgs_Heartbeat hb{};
      hb.uav_id = id;
      hb.seq = ++heartbeat_seq_;
      hb.state = state;
      hb.is_central = id == scenario_.swarm().central_id;
      hb.mission_id = mission_.mission_id;
      hb.flight_time_left = flight_time_left;
      hb.execute_time = execute_time;
      hb.execute_seq = execute_seq;
      ASSERT_EQ(writer->write(hb), DDS_RETCODE_OK);
    }
  }
  // Every member reports itself LANDED after flying the mission, whose
  // EXECUTE (seq `execute_seq`, effective at 1 s) it took.
  void report_landed_after(uint32_t execute_seq) {
    report(swarm_msgs_AGENT_LANDED, execute_seq, 1.0, 500.0);
  }
  // Every member reports the mission, ready for EXECUTE.
  void report_mission_received() { report(swarm_msgs_AGENT_MISSION_RECEIVED, 0, -1.0, 600.0); }

  // The commands of the mission seen on gs/command within `seconds`, or
  // until an EXECUTE is among them when `until_execute`.
  std::vector<CommandSample> commands_within(double seconds, bool until_execute) {
    std::vector<CommandSample> out;
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    auto has_execute = [&] {
      for (const CommandSample& c : out)
        if (c.command == MissionCommand::kExecute) return true;
      return false;
    };
    while (std::chrono::steady_clock::now() < until && !(until_execute && has_execute())) {
      command_reader_.take([&](const swarm_msgs_Command& m, const dds_sample_info_t&) {
        if (const auto c = dds::from_msg(m); c && c->mission_id == mission_.mission_id)
          out.push_back(*c);
      });
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return out;
  }

  ShutdownSignal shutdown_;
  Scenario scenario_;
  MissionConfig mission_;
  DispatchParams params_;
  DispatchNode node_;
  std::future<MissionOutcome> run_;
  dds::Participant agents_;
  dds::Topic<swarm_msgs_Heartbeat> heartbeat_topic_;
  dds::Topic<swarm_msgs_Mission> mission_topic_;
  dds::Topic<swarm_msgs_Command> command_topic_;
  dds::Reader<swarm_msgs_Mission> mission_reader_;
  dds::Reader<swarm_msgs_Command> command_reader_;
  dds::Writer<swarm_msgs_Command> console_writer_;
  std::vector<std::pair<uint16_t, std::unique_ptr<dds::Writer<swarm_msgs_Heartbeat>>>>
      heartbeat_writers_;
  uint32_t heartbeat_seq_ = 0;
};

TEST_F(DispatchDds, ExecuteContinuesAboveAnEarlierCommandOfTheMission) {
  start("");
  wait_for_mission();
  send_console_command(MissionCommand::kReturnHome, kConsoleSeq);
  report_mission_received();
  std::optional<CommandSample> execute;
  for (const CommandSample& c : commands_within(kWaitS, /*until_execute=*/true)) {
    if (c.command == MissionCommand::kExecute) execute = c;
  }
  ASSERT_TRUE(execute.has_value()) << "no EXECUTE within " << kWaitS << " s";
  // The agents took seq 1000 for this mission and take only a higher one.
  EXPECT_EQ(execute->seq, kConsoleSeq + 1);
}

TEST_F(DispatchDds, AbortBeforeExecuteEndsTheMissionUnflown) {
  const std::string report = (std::filesystem::temp_directory_path() /
                              ("dispatch_dds_abort_" + std::to_string(::getpid()) + ".md"))
                                 .string();
  start(report);
  wait_for_mission();
  send_console_command(MissionCommand::kAbort, kConsoleSeq);
  report_mission_received();  // without the ABORT, EXECUTE would follow at once
  ASSERT_EQ(run_.wait_for(std::chrono::duration<double>(kWaitS)), std::future_status::ready)
      << "the node kept waiting after the ABORT";
  EXPECT_EQ(run_.get(), MissionOutcome::kNotStarted);
  for (const CommandSample& c : commands_within(1.0, /*until_execute=*/false))
    EXPECT_NE(c.command, MissionCommand::kExecute) << "EXECUTE sent after the ABORT";
  std::ifstream in(report);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("- outcome: not started"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("aborted before take-off (ABORT seq 1000"), std::string::npos)
      << text.str();
  std::filesystem::remove(report);
}

TEST_F(DispatchDds, LandedSwarmAfterTheMissionIsFollowedToCompletion) {
  constexpr uint32_t kMembersExecuteSeq = 3;
  start("");
  wait_for_mission();
  // Heartbeats at the agents' rate until the node ends (it counts members
  // it has not heard from for a while as lost).
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(kWaitS);
  while (run_.wait_for(std::chrono::milliseconds(100)) != std::future_status::ready &&
         std::chrono::steady_clock::now() < until) {
    report_landed_after(kMembersExecuteSeq);
  }
  ASSERT_EQ(run_.wait_for(std::chrono::seconds(0)), std::future_status::ready)
      << "the node did not take the landed swarm's mission as flown";
  EXPECT_EQ(run_.get(), MissionOutcome::kCompleted);
  // Nothing new: at most the members' own EXECUTE, republished.
  for (const CommandSample& c : commands_within(1.0, /*until_execute=*/false)) {
    EXPECT_EQ(c.command, MissionCommand::kExecute);
    EXPECT_EQ(c.seq, kMembersExecuteSeq) << "a new command to the landed swarm";
  }
}

TEST_F(DispatchDds, NoAgentAnsweringMeansNoExecute) {
  start("");
  wait_for_mission();  // the mission is out; no heartbeat ever comes
  ASSERT_EQ(run_.wait_for(std::chrono::duration<double>(kShortReadyTimeoutS + kWaitS)),
            std::future_status::ready)
      << "the node went on waiting for agents that never answered";
  EXPECT_EQ(run_.get(), MissionOutcome::kNotStarted);
  for (const CommandSample& c : commands_within(1.0, /*until_execute=*/false))
    EXPECT_NE(c.command, MissionCommand::kExecute) << "EXECUTE sent to nobody";
}

}  // namespace
}  // namespace swarm::groundstation
