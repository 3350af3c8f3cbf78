// swarm-monitor: a passive DDS observer of the swarm. It joins the domain,
// reads heartbeats, odometry and simworld events, and prints one line per
// agent (refreshed), or one JSON snapshot with --once --json.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <iostream>
#include <map>
#include <set>

#include "swarm/common/shutdown.hpp"
#include "swarm/dds/entities.hpp"

namespace {

using Clock = std::chrono::steady_clock;


struct AgentView {
  int state = -1;
  bool is_central = false;
  uint32_t mission_id = 0;
  uint32_t heartbeat_seq = 0;
  uint64_t last_tick = 0;
  double flight_time_left = 0.0;
  Clock::time_point last_heartbeat{};
  bool have_heartbeat = false;
  std::deque<Clock::time_point> odometry_times;  // within the rate window
  swarm_msgs_Vec3 position{};
  double speed = 0.0;
  bool failed_by_sim = false;
};

class Monitor {
 public:
  Monitor(uint32_t domain, uint16_t max_id, double rate_window_s, swarm::ShutdownSignal& shutdown)
      : participant_(domain),
        heartbeat_topic_(participant_),
        odometry_topic_(participant_),
        events_topic_(participant_),
        heartbeat_reader_(participant_, heartbeat_topic_, limits(max_id)),
        odometry_reader_(participant_, odometry_topic_, limits(max_id)),
        events_reader_(participant_, events_topic_, limits(max_id)),
        wake_(participant_),
        waitset_(participant_),
        window_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(rate_window_s))),
        shutdown_(shutdown) {
    waitset_.attach(heartbeat_reader_);
    waitset_.attach(odometry_reader_);
    waitset_.attach(events_reader_);
    waitset_.attach(wake_);
    shutdown_.on_signal([this] { wake_.trigger(); });
  }

  // Collects samples until `until` or shutdown.
  void collect_until(Clock::time_point until) {
    while (!shutdown_.requested() && Clock::now() < until) {
      const auto left = until - Clock::now();
      waitset_.wait(std::min<std::chrono::nanoseconds>(left, std::chrono::milliseconds(100)));
      take();
    }
  }

  nlohmann::json snapshot() const {
    const auto now = Clock::now();
    nlohmann::json agents = nlohmann::json::array();
    for (const auto& [id, a] : agents_) {
      // Only samples inside the window count towards the rate.
      std::size_t recent = 0;
      for (auto t : a.odometry_times) recent += (now - t) <= window_ ? 1 : 0;
      const double window_s = std::chrono::duration<double>(window_).count();
      nlohmann::json j;
      j["id"] = id;
      j["state"] = a.have_heartbeat ? swarm::dds::agent_state_name(a.state) : "UNKNOWN";
      j["role"] = a.is_central ? "central" : "member";
      j["mission_id"] = a.mission_id;
      j["last_tick"] = a.last_tick;
      j["heartbeat_age_s"] = nullptr;
      if (a.have_heartbeat) j["heartbeat_age_s"] = std::chrono::duration<double>(now - a.last_heartbeat).count();
      j["odom_rate_hz"] = static_cast<double>(recent) / window_s;
      j["position"] = {a.position.x, a.position.y, a.position.z};
      j["speed_mps"] = a.speed;
      j["flight_time_left_s"] = a.flight_time_left;
      j["failed"] = a.failed_by_sim;
      agents.push_back(j);
    }
    nlohmann::json out;
    out["agents"] = agents;
    out["rejected_samples"] = heartbeat_reader_.rejects().total() + odometry_reader_.rejects().total() +
                              events_reader_.rejects().total();
    out["domain_id"] = participant_.domain_id();
    return out;
  }

 private:
  static swarm::dds::SampleLimits limits(uint16_t max_id) {
    swarm::dds::SampleLimits l;
    l.max_uav_id = max_id;
    return l;
  }

  void take() {
    const auto now = Clock::now();
    heartbeat_reader_.take([&](const swarm_msgs_Heartbeat& hb, const dds_sample_info_t&) {
      AgentView& a = agents_[hb.uav_id];
      a.state = hb.state;
      a.is_central = hb.is_central;
      a.mission_id = hb.mission_id;
      a.heartbeat_seq = hb.seq;
      a.last_tick = hb.last_tick;
      a.flight_time_left = hb.flight_time_left;
      a.last_heartbeat = now;
      a.have_heartbeat = true;
    });
    odometry_reader_.take([&](const swarm_msgs_Odometry& o, const dds_sample_info_t&) {
      AgentView& a = agents_[o.uav_id];
      a.odometry_times.push_back(now);
      a.position = o.position;
      a.speed = std::sqrt(o.velocity.x * o.velocity.x + o.velocity.y * o.velocity.y +
                          o.velocity.z * o.velocity.z);
    });
    events_reader_.take([&](const swarm_msgs_SimEvent& e, const dds_sample_info_t&) {
      if (e.kind == swarm_msgs_EVENT_FAILED && agents_.count(e.uav_id)) agents_[e.uav_id].failed_by_sim = true;
    });
    for (auto& [id, a] : agents_) {
      while (!a.odometry_times.empty() && now - a.odometry_times.front() > window_) {
        a.odometry_times.pop_front();
      }
    }
  }

  swarm::dds::Participant participant_;
  swarm::dds::Topic<swarm_msgs_Heartbeat> heartbeat_topic_;
  swarm::dds::Topic<swarm_msgs_Odometry> odometry_topic_;
  swarm::dds::Topic<swarm_msgs_SimEvent> events_topic_;
  swarm::dds::Reader<swarm_msgs_Heartbeat> heartbeat_reader_;
  swarm::dds::Reader<swarm_msgs_Odometry> odometry_reader_;
  swarm::dds::Reader<swarm_msgs_SimEvent> events_reader_;
  swarm::dds::GuardCondition wake_;
  swarm::dds::WaitSet waitset_;
  Clock::duration window_;
  swarm::ShutdownSignal& shutdown_;
  std::map<uint16_t, AgentView> agents_;
};

void print_table(const nlohmann::json& snap) {
  std::printf("\033[H\033[2J");  // clear the terminal
  std::printf("swarm-monitor  domain %d  rejected samples %llu\n", snap["domain_id"].get<int>(),
              static_cast<unsigned long long>(snap["rejected_samples"].get<uint64_t>()));
  std::printf("%4s %-8s %-17s %9s %9s %24s %7s\n", "id", "role", "state", "hb age s", "odom Hz",
              "position m", "speed");
  for (const auto& a : snap["agents"]) {
    const auto& p = a["position"];
    std::printf("%4d %-8s %-17s %9s %9.1f %8.2f %7.2f %7.2f %7.2f%s\n", a["id"].get<int>(),
                a["role"].get<std::string>().c_str(), a["state"].get<std::string>().c_str(),
                a["heartbeat_age_s"].is_null()
                    ? "-"
                    : std::to_string(a["heartbeat_age_s"].get<double>()).substr(0, 6).c_str(),
                a["odom_rate_hz"].get<double>(), p[0].get<double>(), p[1].get<double>(),
                p[2].get<double>(), a["speed_mps"].get<double>(), a["failed"].get<bool>() ? "  FAILED" : "");
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  swarm::ShutdownSignal shutdown;
  CLI::App app{
      "swarm-monitor: passive DDS observer. Prints each agent seen on the domain (id, role, FSM "
      "state, heartbeat age, odometry rate, position, speed), refreshed; with --once --json one "
      "JSON snapshot {\"agents\": [{\"id\", \"state\", \"heartbeat_age_s\", \"odom_rate_hz\", ...}]}."};
  unsigned domain_id = 0;
  bool once = false;
  bool json = false;
  double window_s = 2.0;
  double period_s = 1.0;
  double duration_s = 0.0;
  int max_id = 64;
  app.add_option("--domain-id", domain_id, "DDS domain id")->check(CLI::Range(0, 230))->capture_default_str();
  app.add_flag("--once", once, "Observe for --window seconds, print one snapshot and exit");
  app.add_flag("--json", json, "Print JSON (one object per snapshot, one per line) instead of a table");
  app.add_option("--window", window_s, "Observation window for rates, s")
      ->check(CLI::Range(0.1, 60.0))->capture_default_str();
  app.add_option("--period", period_s, "Refresh period, s")->check(CLI::Range(0.1, 60.0))->capture_default_str();
  app.add_option("--duration", duration_s, "Stop after this many seconds (0: until Ctrl-C)")
      ->check(CLI::Range(0.0, 1.0e6))->capture_default_str();
  app.add_option("--max-id", max_id, "Largest UAV id accepted; samples with other ids are rejected")
      ->check(CLI::Range(1, 64))->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    Monitor monitor(domain_id, static_cast<uint16_t>(max_id), window_s, shutdown);
    const auto start = Clock::now();
    if (once) {
      monitor.collect_until(start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(window_s)));
      const auto snap = monitor.snapshot();
      if (json) {
        std::cout << snap.dump() << std::endl;
      } else {
        print_table(snap);
      }
      return 0;
    }
    auto next = start;
    while (!shutdown.requested()) {
      next += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s));
      monitor.collect_until(next);
      const auto snap = monitor.snapshot();
      if (json) {
        std::cout << snap.dump() << std::endl;
      } else {
        print_table(snap);
      }
      if (duration_s > 0 && Clock::now() - start >= std::chrono::duration<double>(duration_s)) break;
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "swarm-monitor: " << e.what() << std::endl;
    return 2;
  }
}
