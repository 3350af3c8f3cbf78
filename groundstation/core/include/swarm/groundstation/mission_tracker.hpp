// What the ground station knows of a mission in flight, without DDS: which
// POIs the swarm has reached and which members are lost, and who is
// central. The node feeds it heartbeats, clock samples and the central's
// odometry and acts on what it returns.
//
// POI arrivals: the UAV the tracker holds for central reaches a POI when it
// is within the arrival radius of it, widened by the length of its own slot
// offset (a central elected after a loss keeps its slot, docs/resilience.md,
// so it passes the POIs at that offset from the formation's reference);
// swarm/metrics/poi_arrivals.hpp keeps the arrivals. POI windows are in
// mission time, zero at EXECUTE's effective time (on_execute). A ground
// station restarted during the mission learns that zero from the members'
// heartbeats (execute_to_republish); when none reported it, arrivals after
// on_restart are kept in simulated time and no window is judged.
//
// Members: the agents' own rules (swarm/membership/swarm_membership.hpp),
// with the ground station watching as no member. With a lockstep clock the
// clock's live list is authoritative; otherwise (real time, and before the
// first clock sample) a member whose newest heartbeat is older than
// lost_after_s is lost and one heard again rejoins. When the central is
// lost the same election as on the agents names the next one.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <set>
#include <span>
#include <vector>

#include "swarm/common/mission.hpp"
#include "swarm/common/swarm_link.hpp"
#include "swarm/membership/swarm_membership.hpp"
#include "swarm/metrics/poi_arrivals.hpp"

namespace swarm::groundstation {

struct MissionTrackerParams {
  // m: the central has reached a POI when it comes this close to it (plus
  // its slot offset).
  double arrival_radius_m = 1.0;
  MembershipParams membership;
};

// One POI of the route and what the tracker saw of it.
struct TrackedPoi {
  MissionWaypoint waypoint;
  double arrival_s = -1.0;  // mission time of the arrival kept, -1: none
  // s (sim) of an arrival seen after on_restart, when mission time zero is
  // unknown (-1: none).
  double arrival_sim_s = -1.0;
  bool in_window() const;
};

// The EXECUTE of mission `mission_id` that a ground station restarted
// during the mission republishes (transient-local) for the members that
// join after it, a restarted agent above all: the EXECUTE is gone with the
// first ground station's writer, and without it such an agent never takes
// off. It is the command the members report on their heartbeats (effective
// time, seq) for that mission; of several, the one with the highest seq.
// Members that hold it drop the copy by its seq. nullopt when no heartbeat
// reports one.
std::optional<CommandSample> execute_to_republish(uint32_t mission_id,
                                                  std::span<const Heartbeat> heartbeats);

class MissionTracker {
 public:
  // The route's POIs are the plan's waypoints between the first and the
  // last (home); the members are its slots.
  MissionTracker(const MissionPlan& plan, MissionTrackerParams params);

  // Mission time zero is simulated time `effective_sim_time_s`.
  void on_execute(double effective_sim_time_s);
  // Restarted during the mission, found flying: follows it from now on;
  // members not heard yet are counted as heard at `wall_now`, so that the
  // heartbeat rule finds the ones that stay silent. With the EXECUTE's
  // effective time the members report, arrivals are in mission time and
  // their windows judged; without it, in simulated time, not judged.
  void on_restart(double wall_now, std::optional<double> execute_sim_time_s);
  // Arrivals are judged once the mission is executing or found flying.
  bool following() const { return executed_ || restarted_; }
  bool restarted() const { return restarted_; }
  // Whether arrivals are in mission time (false after a restart that did
  // not learn the EXECUTE's effective time).
  bool mission_time_known() const { return executed_; }

  // --- members ---------------------------------------------------------
  void on_heartbeat(uint16_t id, double wall_now);
  // One sim/clock sample of tick `tick`: with `lockstep`, `live` is the
  // authoritative view. A tick older than the newest one taken is a replay
  // or a late duplicate and changes nothing (its view is out of date).
  // Returns the changes it caused.
  std::vector<MembershipChange> on_clock(uint64_t tick, bool lockstep,
                                         std::span<const uint16_t> live);
  // Applies the heartbeat rule unless a lockstep clock has been seen.
  std::vector<MembershipChange> update(double wall_now);
  bool is_lost(uint16_t id) const { return membership_.is_member(id) && !membership_.is_live(id); }
  uint16_t central() const { return membership_.central(); }

  // --- POIs --------------------------------------------------------------
  // Odometry of UAV `id` at simulated time `stamp_s`: only the central's
  // counts, and only while following. Returns the indices (into pois()) of
  // the POIs whose arrival this sample set, ascending.
  std::vector<std::size_t> on_odometry(uint16_t id, double stamp_s,
                                       const Eigen::Vector3d& position);
  const std::vector<TrackedPoi>& pois() const { return pois_; }
  std::size_t reached_count() const { return arrivals_.reached_count(); }

 private:
  std::vector<metrics::PoiTarget> targets(bool judge_windows) const;

  MissionPlan plan_;
  MissionTrackerParams params_;
  SwarmMembership membership_;
  std::vector<TrackedPoi> pois_;
  metrics::PoiArrivals arrivals_{{}};
  bool executed_ = false;
  double execute_sim_time_s_ = 0.0;
  bool restarted_ = false;
  bool lockstep_seen_ = false;
  uint64_t newest_tick_ = 0;  // of the lockstep views taken
  std::set<uint16_t> heard_;  // members with a heartbeat so far
};

}  // namespace swarm::groundstation
