#include "swarm/groundstation/mission_tracker.hpp"

#include <limits>
#include <optional>

namespace swarm::groundstation {
namespace {

// The ground station is no member of the swarm: it watches under an id no
// UAV has (UAV ids start at 1, idl/sim.idl uses 0 for "no UAV").
constexpr uint16_t kObserverId = 0;
// s: an arrival on a window's bound counts as inside it despite the
// rounding of the simulated clock (sums of the tick period).
constexpr double kWindowSlack_s = 1e-6;

}  // namespace

bool TrackedPoi::in_window() const {
  return arrival_s >= 0 && arrival_s >= waypoint.window_open - kWindowSlack_s &&
         arrival_s <= waypoint.window_close + kWindowSlack_s;
}

MissionTracker::MissionTracker(const MissionPlan& plan, MissionTrackerParams params)
    : plan_(plan), params_(params), membership_(kObserverId, params.membership) {
  for (std::size_t i = 1; i + 1 < plan_.waypoints.size(); ++i) {
    pois_.push_back({plan_.waypoints[i], -1.0, -1.0});
  }
  arrivals_ = metrics::PoiArrivals(targets(/*judge_windows=*/true));
  membership_.set_mission(mission_members(plan_), plan_.central_uav_id);
}

std::vector<metrics::PoiTarget> MissionTracker::targets(bool judge_windows) const {
  constexpr double kAlways = std::numeric_limits<double>::infinity();
  std::vector<metrics::PoiTarget> out;
  for (const TrackedPoi& p : pois_) {
    out.push_back({p.waypoint.position, judge_windows ? p.waypoint.window_open : -kAlways,
                   judge_windows ? p.waypoint.window_close : kAlways});
  }
  return out;
}

void MissionTracker::on_execute(double effective_sim_time_s) {
  executed_ = true;
  execute_sim_time_s_ = effective_sim_time_s;
}

std::optional<CommandSample> execute_to_republish(uint32_t mission_id,
                                                  std::span<const Heartbeat> heartbeats) {
  std::optional<CommandSample> best;
  for (const Heartbeat& hb : heartbeats) {
    if (hb.mission_id != mission_id || hb.execute_seq == 0 || hb.execute_time < 0) continue;
    if (best && hb.execute_seq <= best->seq) continue;
    CommandSample c;
    c.mission_id = mission_id;
    c.command = MissionCommand::kExecute;
    c.effective_time = hb.execute_time;
    c.issue_time = hb.execute_time;
    c.seq = hb.execute_seq;
    best = c;
  }
  return best;
}

void MissionTracker::on_restart(double wall_now, std::optional<double> execute_sim_time_s) {
  restarted_ = true;
  if (execute_sim_time_s) {
    on_execute(*execute_sim_time_s);
  } else {
    arrivals_ = metrics::PoiArrivals(targets(/*judge_windows=*/false));
  }
  for (const MissionSlot& s : plan_.slots) {
    if (!heard_.count(s.uav_id)) membership_.on_heartbeat(s.uav_id, wall_now);
  }
}

void MissionTracker::on_heartbeat(uint16_t id, double wall_now) {
  heard_.insert(id);
  membership_.on_heartbeat(id, wall_now);
}

std::vector<MembershipChange> MissionTracker::on_clock(uint64_t tick, bool lockstep,
                                                       std::span<const uint16_t> live) {
  if (!lockstep || tick < newest_tick_) return {};
  newest_tick_ = tick;
  lockstep_seen_ = true;
  return membership_.on_lockstep_view(live);
}

std::vector<MembershipChange> MissionTracker::update(double wall_now) {
  if (lockstep_seen_) return {};
  return membership_.update_real_time(wall_now);
}

std::vector<std::size_t> MissionTracker::on_odometry(uint16_t id, double stamp_s,
                                                     const Eigen::Vector3d& position) {
  if (id != central() || !following()) return {};
  const std::optional<MissionSlot> slot = plan_.slot_of(id);
  const double radius = params_.arrival_radius_m + (slot ? slot->offset.norm() : 0.0);
  const double t = executed_ ? stamp_s - execute_sim_time_s_ : stamp_s;
  const std::vector<std::size_t> reached = arrivals_.observe(position, radius, t);
  for (const std::size_t i : reached) {
    if (!executed_) {
      pois_[i].arrival_sim_s = t;
    } else {
      pois_[i].arrival_s = t;
    }
  }
  return reached;
}

}  // namespace swarm::groundstation
