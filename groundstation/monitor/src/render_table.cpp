#include <cstdio>
#include <string>

#include "swarm/monitor/render.hpp"

namespace swarm::monitor {
namespace {

// ANSI: cursor home, then clear the screen (ECMA-48 CUP and ED).
constexpr const char* kClearScreen = "\033[H\033[2J";

std::string fixed(const std::optional<double>& v, int decimals) {
  if (!v) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, *v);
  return buf;
}

template <class T>
std::string integer(const std::optional<T>& v) {
  return v ? std::to_string(*v) : "-";
}

std::string line(const char* format, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, format, args...);
  return buf;
}

}  // namespace

std::string render_table(const Snapshot& snap, bool clear_screen) {
  std::string out = clear_screen ? kClearScreen : "";
  const SwarmSnapshot& sw = snap.swarm;
  out += line(
      "swarm-monitor  domain %u  t=%.1f s  sim %s s (tick %s)  mission %s  central %s (dispatched "
      "%s)\n",
      snap.dds.domain_id, snap.monitor_time_s, fixed(sw.sim_time, 1).c_str(),
      integer(sw.tick).c_str(), integer(sw.mission_id).c_str(), integer(sw.central_id).c_str(),
      integer(sw.mission_central_id).c_str());
  out += line(
      "command %s  mission time %s s  POIs %d/%d (in window %d, next %s)%s  prize n/a  formation "
      "f=%s over %d\n",
      sw.last_command.value_or("-").c_str(), fixed(sw.mission_time, 1).c_str(), sw.pois_passed,
      sw.pois_total, sw.pois_in_window, integer(sw.next_poi).c_str(),
      sw.progress_joined_late ? " (joined late)" : "", fixed(sw.formation_laplacian, 4).c_str(),
      sw.formation_members);
  out += line("%4s %-6s %-7s %-16s %6s %6s %6s %6s %6s %6s %6s %7s %22s %5s %6s %7s\n", "id",
              "status", "role", "state", "hb s", "hb Hz", "odomHz", "odom s", "trajHz", "traj s",
              "mapHz", "map B/s", "position m", "m/s", "form m", "left s");
  for (const UavSnapshot& u : snap.uavs) {
    const std::string pos =
        u.position ? line("%6.2f %6.2f %6.2f", u.position->x(), u.position->y(), u.position->z())
                   : std::string("-");
    out +=
        line("%4u %-6s %-7s %-16s %6s %6.1f %6.1f %6s %6.1f %6s %6.1f %7.0f %22s %5s %6s %7s\n",
             static_cast<unsigned>(u.id), to_string(u.status), u.is_central ? "central" : "member",
             u.state.c_str(), fixed(u.heartbeat_age_s, 2).c_str(), u.heartbeat_rate_hz,
             u.odometry_rate_hz, fixed(u.odometry_age_s, 2).c_str(), u.trajectory_rate_hz,
             fixed(u.trajectory_age_s, 2).c_str(), u.map_update_rate_hz, u.map_update_bytes_per_s,
             pos.c_str(), fixed(u.speed_mps, 2).c_str(), fixed(u.formation_deviation_m, 2).c_str(),
             fixed(u.flight_time_left_s, 0).c_str());
  }
  out += line("DDS: %zu participants, %d endpoints, %zu QoS mismatches, %llu rejected samples\n",
              snap.dds.participants.size(), snap.dds.endpoints, snap.dds.qos_mismatches.size(),
              static_cast<unsigned long long>(snap.dds.rejected_samples));
  for (const ParticipantSnapshot& p : snap.dds.participants) {
    out += line("  %-14s pid %-8s host %-12s writes %zu reads %zu%s\n", p.info.process.c_str(),
                integer(p.info.pid).c_str(), p.info.host.c_str(), p.writes.size(), p.reads.size(),
                p.info.is_self ? "  (this monitor)" : "");
  }
  if (snap.alerts.empty()) {
    out += "alerts: none\n";
  } else {
    out += line("alerts (%zu):\n", snap.alerts.size());
    for (const Alert& a : snap.alerts) {
      out += line("  %-17s uav %-3s %-16s %s%s\n", a.kind.c_str(), integer(a.uav_id).c_str(),
                  a.topic.c_str(), a.detail.c_str(),
                  a.value ? (" (value " + fixed(a.value, 2) +
                             (a.threshold ? ", threshold " + fixed(a.threshold, 2) : "") + ")")
                                .c_str()
                          : "");
    }
  }
  return out;
}

}  // namespace swarm::monitor
