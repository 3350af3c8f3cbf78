#include "swarm/agent/flight_manager.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::agent {
namespace {

// Peak speed and acceleration of the rest-to-rest quintic
// 10 s^3 - 15 s^4 + 6 s^5 over distance d and duration T.
constexpr double kQuinticPeakSpeed = 1.875;        // x d / T
constexpr double kQuinticPeakAcceleration = 5.7735; // x d / T^2 (10 / sqrt(3))

double yaw_of(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.toRotationMatrix();
  return std::atan2(r(1, 0), r(0, 0));
}

}  // namespace

void FlightManagerParams::load(const ConfigNode& node) {
  node.read("hover_settle_s", hover_settle_s, Bounds<double>{0.0, 60.0});
  node.read("landing_speed_mps", landing_speed_mps, Bounds<double>{0.05, 5.0});
  node.read("transfer_limit_fraction", transfer_limit_fraction, Bounds<double>{0.1, 1.0});
  node.read("min_transfer_time_s", min_transfer_time_s, Bounds<double>{0.1, 600.0});
  node.reject_unknown_keys();
}

std::variant<PreparedMission, std::string> prepare_mission(const MissionPlan& plan, uint16_t uav_id,
                                                           const Eigen::Vector3d& start_position,
                                                           const AgentFlightParams& flight,
                                                           const FlightManagerParams& params) {
  const auto slot = plan.slot_of(uav_id);
  if (!slot) return "mission " + std::to_string(plan.mission_id) + " has no slot for this UAV";
  if (plan.waypoints.size() < 2) return "mission has fewer than two waypoints";
  PreparedMission out;
  out.plan = plan;
  out.slot_offset = slot->offset;
  out.home = plan.waypoints.front().position;
  const Eigen::Vector3d lift(0.0, 0.0, plan.cruise_altitude);

  std::vector<ReferenceWaypoint> wps;
  for (std::size_t i = 0; i < plan.waypoints.size(); ++i) {
    const MissionWaypoint& w = plan.waypoints[i];
    ReferenceWaypoint r;
    const bool end = i == 0 || i + 1 == plan.waypoints.size();
    // The route's ends are home, raised to the cruise altitude; take-off
    // and landing are flown separately.
    r.position = end ? Eigen::Vector3d(w.position + lift) : w.position;
    r.service_time_s = end ? 0.0 : w.service_time;
    if (!end) {
      r.window_open_s = w.window_open;
      r.window_close_s = w.window_close;
    }
    wps.push_back(r);
  }
  TimeAllocationParams timing = flight.time_allocation;
  timing.max_speed_mps = std::min(timing.max_speed_mps, plan.cruise_speed);
  out.central = plan_global_reference(wps, plan.takeoff_duration, timing);
  if (!out.central.ok()) {
    return std::string("global reference: ") + to_string(out.central.status) + ": " +
           out.central.message;
  }
  out.frame = std::make_shared<FormationFrame>(out.central.trajectory, flight.formation_frame);

  // The take-off move must fit in takeoff_duration within the limits.
  const Eigen::Vector3d slot_start =
      out.frame->slot_reference(plan.takeoff_duration, out.slot_offset).position;
  const double d = (slot_start - start_position).norm();
  const double v = params.transfer_limit_fraction * timing.max_speed_mps;
  const double a = params.transfer_limit_fraction * timing.max_acceleration_mps2;
  const double needed = std::max(kQuinticPeakSpeed * d / v, std::sqrt(kQuinticPeakAcceleration * d / a));
  if (needed > plan.takeoff_duration) {
    return "take-off to the slot needs " + std::to_string(needed) + " s but the mission allows " +
           std::to_string(plan.takeoff_duration) + " s";
  }
  return out;
}

FlightManager::FlightManager(const vehicle::VehicleParams& vehicle, const AgentFlightParams& flight,
                             FlightManagerParams params)
    : vehicle_(vehicle), flight_(flight), params_(params), controller_(vehicle, flight.controller) {}

ControlReference FlightManager::Transfer::at(double t, double yaw) const {
  const double s = std::clamp((t - t0) / duration, 0.0, 1.0);
  const double s2 = s * s, s3 = s2 * s;
  const double h = 10 * s3 - 15 * s3 * s + 6 * s3 * s2;
  const double dh = (30 * s2 - 60 * s3 + 30 * s3 * s) / duration;
  const double ddh = (60 * s - 180 * s2 + 120 * s3) / (duration * duration);
  const double dddh = (60 - 360 * s + 360 * s2) / (duration * duration * duration);
  const bool moving = t > t0 && t < t0 + duration;
  const Eigen::Vector3d d = to - from;
  ControlReference r;
  r.position = from + h * d;
  r.velocity = moving ? Eigen::Vector3d(dh * d) : Eigen::Vector3d::Zero();
  r.acceleration = moving ? Eigen::Vector3d(ddh * d) : Eigen::Vector3d::Zero();
  r.jerk = moving ? Eigen::Vector3d(dddh * d) : Eigen::Vector3d::Zero();
  r.yaw_rad = yaw;
  return r;
}

double FlightManager::transfer_time(double distance) const {
  const double v = params_.transfer_limit_fraction * flight_.time_allocation.max_speed_mps;
  const double a = params_.transfer_limit_fraction * flight_.time_allocation.max_acceleration_mps2;
  return std::max({params_.min_transfer_time_s, kQuinticPeakSpeed * distance / v,
                   std::sqrt(kQuinticPeakAcceleration * distance / a)});
}

void FlightManager::enter(MissionState state, double t, const ControllerState& estimate) {
  current_ = state;
  entered_at_ = t;
  entry_position_ = estimate.position;
  entry_yaw_ = yaw_of(estimate.orientation);
  controller_.reset();
  if (!mission_) return;
  const PreparedMission& m = *mission_;
  if (state == MissionState::kTakeoff) {
    const double start = m.plan.takeoff_duration;
    transfer_ = {estimate.position, m.frame->slot_reference(start, m.slot_offset).position,
                 execute_time_, start};
  } else if (state == MissionState::kReturnHome) {
    const double end = m.central.trajectory.end_time();
    const Eigen::Vector3d home_slot = m.frame->slot_reference(end, m.slot_offset).position;
    transfer_ = {estimate.position, home_slot, t, transfer_time((home_slot - estimate.position).norm())};
  }
}

std::optional<Eigen::Vector3d> FlightManager::global_reference(double t) const {
  if (!mission_) return std::nullopt;
  const double tau = mission_time(t);
  const PiecewisePolynomial& c = mission_->central.trajectory;
  if (tau < c.start_time() || tau > c.end_time()) return std::nullopt;
  return mission_->frame->slot_reference(tau, mission_->slot_offset).position;
}

FlightOutput FlightManager::step(MissionState state, double t, double dt, const ControllerState& s,
                                 bool landed, FlightProgress& progress) {
  const bool needs_route = state == MissionState::kTakeoff || state == MissionState::kExecuting ||
                           state == MissionState::kReturnHome;
  // Without a prepared mission a route state can only hold position (the
  // state machine does not allow it; this keeps the UAV safe regardless).
  if (needs_route && !mission_) state = MissionState::kAborted;
  if (state != current_) enter(state, t, s);
  FlightOutput out;
  out.rotor_speeds.assign(static_cast<std::size_t>(vehicle_.rotor_count()), 0.0);
  const double tau = mission_time(t);
  ControlReference ref;
  bool fly = true;
  switch (state) {
    case MissionState::kTakeoff:
      ref = transfer_.at(t, mission_->frame->heading(mission_->plan.takeoff_duration));
      progress.takeoff_done = tau >= mission_->plan.takeoff_duration;
      break;
    case MissionState::kExecuting: {
      const SlotReference r = mission_->frame->slot_reference(tau, mission_->slot_offset);
      ref.position = r.position;
      ref.velocity = r.velocity;
      ref.acceleration = r.acceleration;
      ref.jerk = r.jerk;
      ref.yaw_rad = r.yaw_rad;
      ref.yaw_rate_radps = r.yaw_rate_radps;
      // The route ends above home, so RETURN_HOME then only settles there.
      progress.route_done = tau >= mission_->central.trajectory.end_time();
      break;
    }
    case MissionState::kReturnHome:
      ref = transfer_.at(t, entry_yaw_);
      // After the route the UAV already stands at its home slot.
      progress.at_home = t >= transfer_.t0 + transfer_.duration;
      break;
    case MissionState::kAborted:
    case MissionState::kFailsafe:
      ref.position = entry_position_;
      ref.yaw_rad = entry_yaw_;
      progress.hover_settled = t - entered_at_ >= params_.hover_settle_s;
      break;
    case MissionState::kLanding:
      ref.position = entry_position_ - Eigen::Vector3d(0, 0, params_.landing_speed_mps * (t - entered_at_));
      ref.velocity = Eigen::Vector3d(0, 0, -params_.landing_speed_mps);
      ref.yaw_rad = entry_yaw_;
      fly = !landed;
      break;
    default:
      fly = false;
      break;
  }
  if (!fly) return out;
  ControlOutput c = controller_.compute(s, ref, dt);
  out.rotor_speeds.assign(c.rotor_speeds.data(), c.rotor_speeds.data() + c.rotor_speeds.size());
  out.reference = ref;
  out.motors_on = true;
  return out;
}

}  // namespace swarm::agent
