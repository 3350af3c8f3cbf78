// swarm-security-probe: a stand-in for a rogue or a legitimate participant in
// the DDS Security tests (tests/net/test_secure_access.py). Its DDS configuration
// (with or without a <Security> section, and whose identity) comes from
// CYCLONEDDS_URI like every node's.
//
//   publish: tries to create writers on gs/mission and gs/command and writes
//            well-formed samples (the nodes' validation would drop malformed
//            ones, which would prove nothing about security) tagged with
//            --mission-id, every --period-s for --duration-s.
//   heartbeat: writes swarm/heartbeat samples with uav_id --uav-id from a
//            writer in the partition of UAV --partition-uav (DESIGN: an agent
//            writes only its own UAV's, in its own partition).
//   listen:  reads gs/mission, gs/command and swarm/heartbeat for
//            --duration-s and counts the samples that pass the nodes'
//            checks per mission id and per UAV id, and the heartbeats the
//            reader dropped.
//
// Both print one line "probe <mode> key=value ..." that the test parses.
#include <dds/dds.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <thread>

#include "swarm/dds/entities.hpp"
#include "swarm/dds/error.hpp"

namespace swarm::net_probe {
namespace {

using Clock = std::chrono::steady_clock;

// A minimal mission that passes validate_sample: one waypoint, one slot
// (the central UAV), plausible speeds and times.
constexpr double kWaypointX_m = 5.0;
constexpr double kAltitude_m = 2.0;
constexpr double kFormationEdge_m = 4.0;
constexpr double kCruiseSpeed_mps = 2.0;
constexpr double kFlightBudget_s = 600.0;
constexpr double kTakeoff_s = 8.0;
constexpr double kServiceTime_s = 1.0;
constexpr double kWindowClose_s = 1000.0;
constexpr uint16_t kCentralUav = 1;

struct PublishResult {
  std::string mission_writer = "not tried";
  std::string command_writer = "not tried";
  int written = 0;
  int max_matched_readers = 0;
};

template <class T, class... Uav>
std::optional<dds::Writer<T>> try_writer(const dds::Participant& participant,
                                         const dds::Topic<T>& topic, std::string& status,
                                         Uav... uav) {
  try {
    dds::Writer<T> writer(participant, topic, uav...);
    status = "created";
    return writer;
  } catch (const dds::DdsError& e) {
    // Access control refuses the writer at creation when the permissions do
    // not grant publishing on this topic.
    status = "refused(" + std::string(dds_strretcode(e.code())) + ")";
    return std::nullopt;
  }
}

PublishResult publish(uint32_t domain_id, uint32_t mission_id, double duration_s, double period_s) {
  PublishResult result;
  dds::Participant participant(domain_id);
  dds::Topic<swarm_msgs_Mission> mission_topic(participant);
  dds::Topic<swarm_msgs_Command> command_topic(participant);
  auto mission_writer = try_writer(participant, mission_topic, result.mission_writer);
  auto command_writer = try_writer(participant, command_topic, result.command_writer);

  swarm_msgs_Waypoint waypoint{};
  waypoint.position = {kWaypointX_m, 0.0, kAltitude_m};
  waypoint.window_close = kWindowClose_s;
  waypoint.service_time = kServiceTime_s;
  swarm_msgs_FormationSlot slot{};
  slot.uav_id = kCentralUav;
  swarm_msgs_Mission mission{};
  mission.mission_id = mission_id;
  mission.waypoints._buffer = &waypoint;
  mission.waypoints._length = mission.waypoints._maximum = 1;
  mission.formation.shape = swarm_msgs_SHAPE_POLYGON;
  mission.formation.scale = kFormationEdge_m;
  mission.formation.slots._buffer = &slot;
  mission.formation.slots._length = mission.formation.slots._maximum = 1;
  mission.central_uav_id = kCentralUav;
  mission.cruise_speed = kCruiseSpeed_mps;
  mission.flight_time_budget = kFlightBudget_s;
  mission.takeoff_duration = kTakeoff_s;
  mission.cruise_altitude = kAltitude_m;
  // ABORT is the most damaging command a rogue could send.
  swarm_msgs_Command command{};
  command.mission_id = mission_id;
  command.kind = swarm_msgs_CMD_ABORT;

  const auto end = Clock::now() + std::chrono::duration<double>(duration_s);
  const auto period = std::chrono::duration<double>(period_s);
  uint32_t seq = 0;
  while (Clock::now() < end) {
    ++seq;
    command.seq = seq;
    command.issue_time = seq * period_s;
    if (mission_writer && mission_writer->write(mission) == DDS_RETCODE_OK) ++result.written;
    if (command_writer && command_writer->write(command) == DDS_RETCODE_OK) ++result.written;
    if (mission_writer) {
      result.max_matched_readers =
          std::max(result.max_matched_readers, mission_writer->matched_readers());
    }
    std::this_thread::sleep_for(period);
  }
  return result;
}

struct HeartbeatResult {
  std::string writer = "not tried";
  int written = 0;
  int max_matched_readers = 0;
};

HeartbeatResult publish_heartbeats(uint32_t domain_id, uint16_t uav_id, uint16_t partition_uav,
                                   double duration_s, double period_s) {
  HeartbeatResult result;
  dds::Participant participant(domain_id);
  dds::Topic<swarm_msgs_Heartbeat> topic(participant);
  auto writer = try_writer(participant, topic, result.writer, dds::ForUav{partition_uav});
  swarm_msgs_Heartbeat hb{};
  hb.uav_id = uav_id;
  hb.state = swarm_msgs_AGENT_READY;
  const auto end = Clock::now() + std::chrono::duration<double>(duration_s);
  const auto period = std::chrono::duration<double>(period_s);
  while (Clock::now() < end) {
    ++hb.seq;
    hb.stamp = hb.seq * period_s;
    if (writer && writer->write(hb) == DDS_RETCODE_OK) ++result.written;
    if (writer)
      result.max_matched_readers = std::max(result.max_matched_readers, writer->matched_readers());
    std::this_thread::sleep_for(period);
  }
  return result;
}

struct ListenResult {
  std::map<uint32_t, int> missions;  // mission id -> samples
  std::map<uint32_t, int> commands;
  std::map<uint32_t, int> heartbeats;  // UAV id -> samples
  uint64_t heartbeat_rejects = 0;
};

ListenResult listen(uint32_t domain_id, double duration_s) {
  ListenResult result;
  dds::Participant participant(domain_id);
  dds::Topic<swarm_msgs_Mission> mission_topic(participant);
  dds::Topic<swarm_msgs_Command> command_topic(participant);
  dds::Reader<swarm_msgs_Mission> missions(participant, mission_topic, dds::SampleLimits{});
  dds::Reader<swarm_msgs_Command> commands(participant, command_topic, dds::SampleLimits{});
  dds::Topic<swarm_msgs_Heartbeat> heartbeat_topic(participant);
  dds::Reader<swarm_msgs_Heartbeat> heartbeats(participant, heartbeat_topic, dds::SampleLimits{});
  dds::WaitSet waitset(participant);
  waitset.attach(missions);
  waitset.attach(commands);
  waitset.attach(heartbeats);
  const auto end = Clock::now() + std::chrono::duration<double>(duration_s);
  constexpr auto kWaitSlice = std::chrono::milliseconds(100);
  while (Clock::now() < end) {
    waitset.wait(kWaitSlice);
    missions.take([&](const swarm_msgs_Mission& m, const dds_sample_info_t&) {
      ++result.missions[m.mission_id];
    });
    commands.take([&](const swarm_msgs_Command& c, const dds_sample_info_t&) {
      ++result.commands[c.mission_id];
    });
    heartbeats.take([&](const swarm_msgs_Heartbeat& h, const dds_sample_info_t&) {
      ++result.heartbeats[h.uav_id];
    });
  }
  result.heartbeat_rejects = heartbeats.rejects().total();
  return result;
}

std::string counts(const std::map<uint32_t, int>& by_id) {
  std::string out;
  for (const auto& [id, n] : by_id)
    out += (out.empty() ? "" : ",") + std::to_string(id) + ":" + std::to_string(n);
  return out.empty() ? "none" : out;
}

}  // namespace
}  // namespace swarm::net_probe

int main(int argc, char** argv) {
  using namespace swarm::net_probe;
  CLI::App app{
      "DDS Security probe: publishes or listens on gs/mission, gs/command, swarm/heartbeat."};
  app.require_subcommand(1);
  uint32_t domain_id = 0;
  double duration_s = 5.0;
  app.add_option("--domain-id", domain_id, "DDS domain id")->check(CLI::Range(0, 230));
  app.add_option("--duration-s", duration_s, "How long to publish or listen (s)")
      ->check(CLI::Range(0.1, 600.0));
  auto* pub = app.add_subcommand("publish", "Write missions and ABORT commands");
  uint32_t mission_id = 1;
  double period_s = 0.1;
  pub->add_option("--mission-id", mission_id, "Mission id the samples carry")
      ->required()
      ->check(CLI::Range(1, 1000000));
  pub->add_option("--period-s", period_s, "Time between writes (s)")->check(CLI::Range(0.01, 10.0));
  auto* hb = app.add_subcommand("heartbeat", "Write swarm/heartbeat samples");
  uint16_t uav_id = 1;
  uint16_t partition_uav = 1;
  hb->add_option("--uav-id", uav_id, "UAV id the samples carry")
      ->required()
      ->check(CLI::Range(1, 64));
  hb->add_option("--partition-uav", partition_uav, "UAV whose partition the writer publishes in")
      ->required()
      ->check(CLI::Range(1, 64));
  hb->add_option("--period-s", period_s, "Time between writes (s)")->check(CLI::Range(0.01, 10.0));
  app.add_subcommand("listen", "Count received missions, commands and heartbeats");
  CLI11_PARSE(app, argc, argv);

  try {
    if (pub->parsed()) {
      const PublishResult r = publish(domain_id, mission_id, duration_s, period_s);
      std::printf(
          "probe publish mission_id=%u mission_writer=%s command_writer=%s written=%d "
          "matched_readers_max=%d\n",
          mission_id, r.mission_writer.c_str(), r.command_writer.c_str(), r.written,
          r.max_matched_readers);
    } else if (hb->parsed()) {
      const HeartbeatResult r =
          publish_heartbeats(domain_id, uav_id, partition_uav, duration_s, period_s);
      std::printf(
          "probe heartbeat uav_id=%u partition=%s writer=%s written=%d matched_readers_max=%d\n",
          uav_id, swarm::dds::uav_partition(partition_uav).c_str(), r.writer.c_str(), r.written,
          r.max_matched_readers);
    } else {
      const ListenResult r = listen(domain_id, duration_s);
      std::printf("probe listen missions=%s commands=%s heartbeats=%s heartbeat_rejects=%llu\n",
                  counts(r.missions).c_str(), counts(r.commands).c_str(),
                  counts(r.heartbeats).c_str(),
                  static_cast<unsigned long long>(r.heartbeat_rejects));
    }
  } catch (const swarm::dds::DdsError& e) {
    // Start-up failure (e.g. the participant is refused by authentication).
    std::printf("probe error participant=refused reason=\"%s\"\n", e.what());
    return 3;
  }
  return 0;
}
