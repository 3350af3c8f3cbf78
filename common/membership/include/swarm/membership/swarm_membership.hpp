// Who is still in the swarm, and who is the central UAV, without
// DDS. The node feeds it what it hears; every agent that is fed the same
// inputs reaches the same view.
//
// Two sources of truth, by clock mode:
//   lockstep   the simulator's sim/clock(k).live list is authoritative: a
//              member that is not in it at tick k is lost at tick k. Every
//              agent runs tick k on the same sample, so all of them drop the
//              same peer at the same tick (deterministic view). A member
//              that was never listed is lost from the first view on.
//   real time  a peer is lost when its newest heartbeat is older than
//              lost_after_s, when DDS reports its heartbeat writer's
//              liveliness lost, or when its heartbeat deadline is missed;
//              it rejoins when a heartbeat arrives after the loss while
//              its writer is alive (a restarted or continued agent).
//
// Rejoin (lockstep): simworld lists a failed agent again once it has
// readmitted it (a restarted or continued process, its body down). A member
// listed again after its loss rejoins at that tick; the agent itself
// rejoins when it is listed after a view that did not list it (it was
// dropped, or it is a restarted late joiner). A rejoined member is live (it
// is avoided) but catching up: it stays out of the formation term until
// the node reports its announced plan within rejoin_slot_radius_m of its
// slot reference (on_slot_distance), the same inputs on every agent at the
// same tick, so all of them take it back into the formation together.
//
// Central election: the mission names the first central. When the current
// central is lost, the live member with the highest capability becomes
// central; ties go to the lowest id (elect_central). The central does not
// change while it is live, so a rejoining former central does not take the
// role back.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "swarm/common/config.hpp"
#include "swarm/common/mission.hpp"

namespace swarm {

struct MembershipParams {
  // s (wall), real time: a peer whose newest heartbeat is older is lost.
  // Issue 9: lost within 1 s. Above the heartbeat period (0.2 s) with room
  // for a few missed samples.
  double lost_after_s = 1.0;
  // Real time: DDS liveliness lost / heartbeat deadline missed also declare a
  // peer lost at once (both are on the heartbeat QoS).
  bool use_liveliness = true;
  bool use_deadline = true;
  // The lost UAV's body (predict_lost_body): the simulator's failsafe (and
  // a real autopilot's "land" failsafe) brakes the horizontal speed with
  // about this time constant and descends at about this speed. The descent
  // speed is taken a little below the failsafe's (simworld 0.5 m/s), so the
  // predicted body stays above the real one while survivors fly over it.
  double body_brake_time_s = 1.0;       // s
  double body_descent_speed_mps = 0.4;  // m/s
  // m: survivors land at least this far (horizontally, centre to centre)
  // from where a lost body comes to rest: two radii (0.6 m) plus margin for
  // the error of the predicted resting spot (up to about 0.2 m).
  double body_landing_clearance_m = 1.2;
  // m: a rejoined member counts in the formation term again from the first
  // tick at which its announced plan is this close to its slot reference
  // (the fault suite's "back in the slot" bound).
  double rejoin_slot_radius_m = 0.5;

  void load(const ConfigNode& node);
};

// Where a lost UAV's body is `elapsed_s` after it was lost, from its
// position and velocity then (its last announced plan): the horizontal
// velocity decays with body_brake_time_s, the body descends at
// body_descent_speed_mps down to ground_z_m and stays there.
Eigen::Vector3d predict_lost_body(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                                  double elapsed_s, double ground_z_m,
                                  const MembershipParams& params);

// `slot` moved horizontally, as little as it takes, to at least clearance_m
// from every spot (a survivor's home slot clear of lost bodies; the height
// is kept). Repeated passes over the spots (at most 50): with spots so
// close together that no clear point is near, it may stay within
// clearance_m of one.
Eigen::Vector3d landing_spot_clear_of(Eigen::Vector3d slot, std::span<const Eigen::Vector3d> spots,
                                      double clearance_m);

// A formation member as the mission lists it.
struct Member {
  uint16_t id = 0;
  // Higher is better suited to be central (the node derives it from the
  // mission, see docs/resilience.md); equal capabilities fall back to the
  // lowest id.
  int64_t capability = 0;
};

// Every slot of the mission as a member. Capability to be central: the
// closeness of the slot to the formation's centre (the reference every slot
// is offset from), the offset's length in whole millimetres, negated so
// that closer is higher (docs/resilience.md). Only mission data, so every
// agent and the ground station derive the same list.
std::vector<Member> mission_members(const MissionPlan& plan);

struct ElectionCandidate {
  uint16_t id = 0;
  bool live = false;
  int64_t capability = 0;
};

// The live candidate with the highest capability, ties to the lowest id;
// nullopt when none is live.
std::optional<uint16_t> elect_central(std::span<const ElectionCandidate> candidates);

enum class LossReason { kLockstepView, kHeartbeatTimeout, kLivelinessLost, kDeadlineMissed };
const char* to_string(LossReason r);

// One change of the view, in the order it happened.
struct MembershipChange {
  // kRejoined: live again, catching up; kInFormation: back near its slot,
  // in the formation term again.
  enum class Kind { kLost, kRejoined, kInFormation, kCentralChanged } kind = Kind::kLost;
  uint16_t id = 0;        // the member lost / rejoined / back in formation, or the new central
  uint16_t previous = 0;  // kCentralChanged: the former central
  LossReason reason = LossReason::kLockstepView;  // kLost
};

class SwarmMembership {
 public:
  SwarmMembership(uint16_t own_id, MembershipParams params);

  // Installs the mission's members and its central. Every member starts
  // live; lockstep views and heartbeats refine that from then on.
  void set_mission(std::vector<Member> members, uint16_t central_id);
  bool has_mission() const { return !members_.empty(); }

  // --- lockstep: the simulator's live list of tick k ---------------------
  std::vector<MembershipChange> on_lockstep_view(std::span<const uint16_t> live_ids);

  // A process that found the clock already running (a restarted agent):
  // out of the swarm until simworld readmits it. Views that still list its
  // id before one that does not are the previous process's, not a
  // readmission (simworld fails that one when it hears the new process).
  void begin_as_late_joiner();

  // --- real time (wall seconds) ------------------------------------------
  void on_heartbeat(uint16_t id, double wall_now);
  void on_liveliness(uint16_t id, bool alive, double wall_now);
  void on_deadline_missed(uint16_t id, double wall_now);
  // Applies heartbeat ages and the DDS reports received since the last call.
  std::vector<MembershipChange> update_real_time(double wall_now);

  // --- catching up after a rejoin ----------------------------------------
  // Distance from a catching-up member's announced plan to its slot
  // reference at this tick (the agent itself included). Returns kInFormation
  // the first time it is within rejoin_slot_radius_m; nullopt otherwise.
  std::optional<MembershipChange> on_slot_distance(uint16_t id, double distance_m);
  bool catching_up(uint16_t id) const;
  // Live and not catching up: counts in the formation term.
  bool in_formation(uint16_t id) const { return is_live(id) && !catching_up(id); }
  // Members that are live and catching up, ascending.
  std::vector<uint16_t> catching_up_members() const;

  bool is_member(uint16_t id) const { return members_.count(id) != 0; }
  bool is_live(uint16_t id) const;
  // The agent itself was dropped by the authoritative view (lockstep: not
  // in the live list): it must not act on its stale state.
  bool self_dropped() const { return self_dropped_; }
  // Lockstep: the newest view does not list the agent itself (dropped, or
  // a restarted agent simworld has not readmitted yet). It must not fly.
  bool self_out() const { return self_out_; }
  uint16_t central() const { return central_; }
  bool is_central() const { return central_ == own_id_ && !self_out_; }
  std::vector<uint16_t> live_members() const;
  std::vector<uint16_t> lost_members() const;

 private:
  struct PeerRecord {
    int64_t capability = 0;
    bool live = true;
    double last_heartbeat_wall = -1.0;  // -1: none yet
    bool heard_since_loss = false;
    bool liveliness_lost = false;
    bool deadline_missed = false;
    bool catching_up = false;  // rejoined, not yet back near its slot
  };
  void lose(uint16_t id, LossReason reason, std::vector<MembershipChange>& out);
  void reelect(std::vector<MembershipChange>& out);

  uint16_t own_id_;
  MembershipParams params_;
  std::map<uint16_t, PeerRecord> members_;  // includes the agent itself
  uint16_t central_ = 0;
  bool self_dropped_ = false;
  bool self_out_ = false;
  bool awaiting_unlisted_ = false;  // begin_as_late_joiner
  bool seen_self_in_view_ = false;
};

}  // namespace swarm
