#include "swarm/metrics/mission_events.hpp"

#include <algorithm>
#include <optional>
#include <set>

#include "swarm/common/sim_event.hpp"

namespace swarm::metrics {

MissionEvents mission_events(const truthlog::TruthLog& truth) {
  MissionEvents m;
  std::map<uint16_t, double> last_airborne;  // time of the last state with landed = 0
  std::set<uint16_t> uavs;
  for (const truthlog::StateRecord& s : truth.states) {
    uavs.insert(s.uav_id);
    m.sim_end_s = std::max(m.sim_end_s, s.time);
    if (!s.landed) last_airborne[s.uav_id] = s.time;
  }
  std::map<uint16_t, double> last_landed;
  std::set<uint16_t> failed, crashed;
  for (const truthlog::EventRecord& e : truth.events) {
    const std::optional<SimEventKind> kind = sim_event_kind(e.kind);
    if (!kind) continue;
    switch (*kind) {
      case SimEventKind::kCollisionObstacle:
        ++m.collisions_obstacle;
        break;
      case SimEventKind::kCollisionUav:
        ++m.collisions_uav;
        break;
      case SimEventKind::kCollisionGround:
        ++m.collisions_ground;
        break;
      case SimEventKind::kFailed:
        failed.insert(e.uav_id);
        break;
      case SimEventKind::kCrashed:
        crashed.insert(e.uav_id);
        break;
      case SimEventKind::kLanded:
        last_landed[e.uav_id] = std::max(last_landed[e.uav_id], e.time);
        break;
      case SimEventKind::kSpawned:
      case SimEventKind::kSimEnd:
        break;
    }
  }
  m.failed_uavs = static_cast<int>(failed.size());
  m.crashed_uavs = static_cast<int>(crashed.size());
  double done = 0.0;
  bool all = !uavs.empty() && failed.empty() && crashed.empty();
  for (uint16_t id : uavs) {
    auto landed = last_landed.find(id);
    auto flew = last_airborne.find(id);
    if (flew == last_airborne.end() || landed == last_landed.end() ||
        landed->second < flew->second) {
      all = false;
      break;
    }
    done = std::max(done, landed->second);
  }
  if (all) m.completion_time_s = done;
  return m;
}

}  // namespace swarm::metrics
