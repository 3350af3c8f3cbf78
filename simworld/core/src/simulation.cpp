#include "swarm/simworld/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace swarm::simworld {
namespace {

using vehicle::kGravity_m_s2;

// Random stream identifiers: one per purpose (and UAV), all from params.seed.
constexpr std::uint64_t kGustStream = 1;
constexpr std::uint64_t kStateNoiseStream = 2;
constexpr std::uint64_t kDepthNoiseStream = 3;
constexpr int kStreamShift = 16;  // room for the 16-bit UAV id
// Camera schedules compare accumulated periods with the tick time.
constexpr double kScheduleTolerance_s = 1e-9;

std::uint64_t uav_stream(std::uint64_t purpose, uint16_t id) {
  return (purpose << kStreamShift) | id;
}

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

Eigen::Quaterniond yaw_only(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.toRotationMatrix();
  return Eigen::Quaterniond(
      Eigen::AngleAxisd(std::atan2(r(1, 0), r(0, 0)), Eigen::Vector3d::UnitZ()));
}

std::string format_detail(const char* label, double value, const char* unit) {
  std::ostringstream s;
  s << label << " " << value << " " << unit;
  return s.str();
}

}  // namespace

Simulation::Simulation(SimulationParams params, world::WorldSpec world, VehicleParams vehicle,
                       std::vector<Spawn> spawns)
    : params_((params.validate(), std::move(params))),
      world_((world.validate(), std::move(world))),
      model_((vehicle.validate(), vehicle)),
      failsafe_(params_.failsafe, model_),
      obstacles_(world_, vehicle.body_radius_m + params_.collisions.release_margin_m),
      renderer_(params_.camera, world_),
      gust_random_(params_.seed, kGustStream) {
  std::sort(spawns.begin(), spawns.end(),
            [](const Spawn& a, const Spawn& b) { return a.uav_id < b.uav_id; });
  for (const Spawn& spawn : spawns) {
    if (index_.count(spawn.uav_id)) {
      throw ConfigError("spawns: UAV id " + std::to_string(spawn.uav_id) + " appears twice");
    }
    if (!finite(spawn.position) || !std::isfinite(spawn.yaw)) {
      throw ConfigError("spawns: UAV " + std::to_string(spawn.uav_id) + " has a non-finite pose");
    }
    Uav u{.id = spawn.uav_id,
          .flight = {},
          .command = RotorVector::Zero(vehicle.rotor_count()),
          .obstacle_contacts = {},
          .truth = {},
          .state_noise = SeededRandom(params_.seed, uav_stream(kStateNoiseStream, spawn.uav_id)),
          .depth_noise = SeededRandom(params_.seed, uav_stream(kDepthNoiseStream, spawn.uav_id))};
    u.flight.position = spawn.position;
    u.flight.orientation = Eigen::AngleAxisd(spawn.yaw, Eigen::Vector3d::UnitZ());
    u.flight.rotor_speeds = RotorVector::Zero(vehicle.rotor_count());
    if (spawn.position.z() <= contact_height()) {
      u.flight.position.z() = contact_height();
      u.landed = true;
    }
    index_[spawn.uav_id] = uavs_.size();
    uavs_.push_back(std::move(u));
  }
  uav_contacts_.assign(uavs_.size() * uavs_.size(), 0);
  if (params_.gusts.enabled) {
    // Start the gust process in its stationary distribution.
    for (int axis = 0; axis < 3; ++axis)
      gust_[axis] = params_.gusts.gust_std_m_s * gust_random_.gaussian();
    wind_ = params_.gusts.mean_wind_m_s + gust_;
  }
  for (Uav& u : uavs_) {
    refresh_truth(u);
    pending_events_.push_back(make_event(SimEvent::Kind::kSpawned, u));
  }
}

double Simulation::contact_height() const {
  return world_.ground_height_m + model_.vehicle().landed_height_m;
}

std::vector<uint16_t> Simulation::uav_ids() const {
  std::vector<uint16_t> ids;
  for (const Uav& u : uavs_) ids.push_back(u.id);
  return ids;
}

Simulation::Uav& Simulation::uav(uint16_t uav_id) {
  auto it = index_.find(uav_id);
  if (it == index_.end())
    throw std::out_of_range("simworld: unknown UAV id " + std::to_string(uav_id));
  return uavs_[it->second];
}

const Simulation::Uav& Simulation::uav(uint16_t uav_id) const {
  auto it = index_.find(uav_id);
  if (it == index_.end())
    throw std::out_of_range("simworld: unknown UAV id " + std::to_string(uav_id));
  return uavs_[it->second];
}

bool Simulation::set_rotor_speed_command(uint16_t uav_id, std::span<const double> rad_per_s) {
  auto it = index_.find(uav_id);
  if (it == index_.end()) return false;
  Uav& u = uavs_[it->second];
  if (static_cast<int>(rad_per_s.size()) != u.command.size()) return false;
  for (double w : rad_per_s) {
    if (!std::isfinite(w)) return false;
  }
  for (std::size_t i = 0; i < rad_per_s.size(); ++i) u.command[static_cast<int>(i)] = rad_per_s[i];
  return true;
}

void Simulation::declare_failed(uint16_t uav_id) {
  auto it = index_.find(uav_id);
  if (it == index_.end()) return;
  Uav& u = uavs_[it->second];
  if (u.failsafe) return;
  u.failsafe = true;
  u.truth.failsafe = true;
  pending_events_.push_back(make_event(SimEvent::Kind::kFailed, u));
}

bool Simulation::readmit(uint16_t uav_id) {
  auto it = index_.find(uav_id);
  if (it == index_.end()) return false;
  Uav& u = uavs_[it->second];
  if (!u.failsafe || !u.landed || u.crashed) return false;
  u.failsafe = false;
  u.truth.failsafe = false;
  u.command.setZero();
  return true;
}

SimEvent Simulation::make_event(SimEvent::Kind kind, const Uav& u) const {
  SimEvent e;
  e.kind = kind;
  e.time = time_;
  e.uav_id = u.id;
  e.position = u.flight.position;
  return e;
}

void Simulation::update_wind() {
  if (!params_.gusts.enabled) return;
  // Exact discretisation of the Ornstein-Uhlenbeck process over one tick.
  const double decay = std::exp(-control_dt() / params_.gusts.correlation_time_s);
  const double innovation = params_.gusts.gust_std_m_s * std::sqrt(1.0 - decay * decay);
  for (int axis = 0; axis < 3; ++axis)
    gust_[axis] = decay * gust_[axis] + innovation * gust_random_.gaussian();
  wind_ = params_.gusts.mean_wind_m_s + gust_;
}

std::vector<SimEvent> Simulation::step() {
  std::vector<SimEvent> events = std::move(pending_events_);
  pending_events_.clear();
  update_wind();
  const int substeps = params_.substeps_per_tick();
  const double dt = physics_dt();
  for (int s = 0; s < substeps; ++s) {
    // Time from the substep count, not by accumulation, so it never drifts;
    // events of a substep carry its end time.
    time_ = static_cast<double>(tick_ * static_cast<uint64_t>(substeps) + static_cast<uint64_t>(s) +
                                1) /
            params_.physics_rate_hz;
    for (Uav& u : uavs_) integrate(u, dt, events);
    for (Uav& u : uavs_) detect_obstacle_contacts(u, events);
    detect_uav_contacts(events);
  }
  ++tick_;
  for (Uav& u : uavs_) refresh_truth(u);
  return events;
}

void Simulation::integrate(Uav& u, double dt, std::vector<SimEvent>& events) {
  const int rotors = static_cast<int>(u.command.size());
  RotorVector command = u.command;
  if (u.crashed) {
    command = RotorVector::Zero(rotors);
  } else if (u.failsafe) {
    command = failsafe_.command(u.flight, u.landed);
  }
  if (u.landed) {
    model_.motor_step(u.flight.rotor_speeds, command, dt);
    // The ground holds the body until the rotors out-lift its weight.
    if (!u.crashed && model_.collective_thrust(u.flight.rotor_speeds) >
                          model_.vehicle().mass_kg * kGravity_m_s2) {
      u.landed = false;
    }
    return;
  }
  model_.rk4_step(u.flight, command, wind_, dt);
  resolve_ground(u, events);
}

void Simulation::resolve_ground(Uav& u, std::vector<SimEvent>& events) {
  const double ground = contact_height();
  if (u.flight.position.z() >= ground) return;
  // The substep crossed the ground plane: put the body on it (no tunnelling,
  // whatever the speed) and classify the touch-down.
  const Eigen::Vector3d v = u.flight.velocity;
  const double tilt =
      std::acos(std::clamp(u.flight.orientation.toRotationMatrix()(2, 2), -1.0, 1.0));
  u.flight.position.z() = ground;
  const CollisionParams& limits = params_.collisions;
  const bool gentle = -v.z() <= limits.max_landing_vertical_speed_m_s &&
                      v.head<2>().norm() <= limits.max_landing_horizontal_speed_m_s &&
                      tilt <= limits.max_landing_tilt_rad;
  if (!u.crashed) {
    if (gentle) {
      events.push_back(make_event(SimEvent::Kind::kLanded, u));
    } else {
      SimEvent e = make_event(SimEvent::Kind::kCollisionGround, u);
      std::ostringstream s;
      s << "impact speed " << v.norm() << " m/s, tilt " << tilt << " rad";
      e.detail = s.str();
      events.push_back(e);
      ++collision_count_;
      if (params_.collisions.policy == CollisionPolicy::kCrash)
        crash(u, "ground collision", events);
    }
  }
  u.landed = true;
  u.flight.velocity.setZero();
  u.flight.angular_velocity_body.setZero();
  u.flight.orientation = yaw_only(u.flight.orientation);
}

void Simulation::crash(Uav& u, const char* cause, std::vector<SimEvent>& events) {
  if (u.crashed) return;
  u.crashed = true;
  SimEvent e = make_event(SimEvent::Kind::kCrashed, u);
  e.detail = cause;
  events.push_back(e);
}

void Simulation::detect_obstacle_contacts(Uav& u, std::vector<SimEvent>& events) {
  // Debris is not reported again: the crash already was.
  if (u.crashed) {
    u.obstacle_contacts.clear();
    return;
  }
  const double radius = model_.vehicle().body_radius_m;
  const double release = radius + params_.collisions.release_margin_m;
  const Eigen::Vector3d& p = u.flight.position;
  std::vector<int> previous;
  previous.swap(u.obstacle_contacts);
  bool collided = false;
  for (int index : obstacles_.candidates(p.x(), p.y())) {
    const double d = obstacles_.distance(index, p);
    const bool was = std::find(previous.begin(), previous.end(), index) != previous.end();
    if (d < radius || (was && d < release)) u.obstacle_contacts.push_back(index);
    if (!was && d < radius) {
      SimEvent e = make_event(SimEvent::Kind::kCollisionObstacle, u);
      e.obstacle_index = index;
      e.detail = format_detail("surface distance", d, "m");
      events.push_back(e);
      ++collision_count_;
      collided = true;
    }
  }
  if (collided && params_.collisions.policy == CollisionPolicy::kCrash)
    crash(u, "obstacle collision", events);
}

void Simulation::detect_uav_contacts(std::vector<SimEvent>& events) {
  const double contact = 2.0 * model_.vehicle().body_radius_m;
  const double release = contact + params_.collisions.release_margin_m;
  const std::size_t n = uavs_.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      Uav& a = uavs_[i];
      Uav& b = uavs_[j];
      uint8_t& in_contact = uav_contacts_[i * n + j];
      if (a.crashed && b.crashed) {
        in_contact = 0;
        continue;
      }
      const double d = (a.flight.position - b.flight.position).norm();
      const bool was = in_contact != 0;
      in_contact = (d < contact || (was && d < release)) ? 1 : 0;
      if (was || d >= contact) continue;
      SimEvent e = make_event(SimEvent::Kind::kCollisionUav, a);
      e.other_uav_id = b.id;
      e.detail = format_detail("centre distance", d, "m");
      events.push_back(e);
      ++collision_count_;
      if (params_.collisions.policy == CollisionPolicy::kCrash) {
        crash(a, "UAV collision", events);
        crash(b, "UAV collision", events);
      }
    }
  }
}

void Simulation::refresh_truth(Uav& u) {
  UavState& t = u.truth;
  t.time = time_;
  t.position = u.flight.position;
  t.velocity = u.flight.velocity;
  t.orientation = u.flight.orientation;
  t.angular_velocity_body = u.flight.angular_velocity_body;
  // On the ground the normal force balances gravity.
  t.specific_force_body = u.landed ? Eigen::Vector3d(0.0, 0.0, kGravity_m_s2)
                                   : model_.specific_force_body(u.flight, wind_);
  t.rotor_speeds.assign(u.flight.rotor_speeds.data(),
                        u.flight.rotor_speeds.data() + u.flight.rotor_speeds.size());
  t.landed = u.landed;
  t.crashed = u.crashed;
  t.failsafe = u.failsafe;
}

const UavState& Simulation::truth(uint16_t uav_id) const { return uav(uav_id).truth; }

UavState Simulation::measured(uint16_t uav_id) {
  Uav& u = uav(uav_id);
  UavState m = u.truth;
  const StateNoiseParams& n = params_.state_noise;
  if (!n.enabled) return m;
  SeededRandom& r = u.state_noise;
  auto noise3 = [&r](double std) {
    return Eigen::Vector3d(std * r.gaussian(), std * r.gaussian(), std * r.gaussian());
  };
  m.position += noise3(n.position_std_m);
  m.velocity += noise3(n.velocity_std_m_s);
  const Eigen::Vector3d tilt = noise3(n.attitude_std_rad);
  if (tilt.norm() > 0.0)
    m.orientation =
        (m.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(tilt.norm(), tilt.normalized())))
            .normalized();
  m.angular_velocity_body += noise3(n.gyro_std_rad_s);
  m.specific_force_body += noise3(n.accelerometer_std_m_s2);
  return m;
}

bool Simulation::depth_due(uint16_t uav_id) const {
  return time_ + kScheduleTolerance_s >= uav(uav_id).next_depth_time;
}

DepthImage Simulation::render_depth(uint16_t uav_id) {
  Uav& u = uav(uav_id);
  std::vector<Sphere> others;
  for (const Uav& other : uavs_) {
    if (other.id != u.id) others.push_back({other.flight.position, model_.vehicle().body_radius_m});
  }
  const Eigen::Quaterniond& q = u.flight.orientation;
  const Eigen::Vector3d camera_position = u.flight.position + q * params_.camera.offset_body_m;
  const Eigen::Quaterniond camera_orientation =
      q * DepthRenderer::optical_to_body(params_.camera.pitch_rad);
  DepthImage frame;
  frame.stamp_s = time_;
  renderer_.render(camera_position, camera_orientation, others, u.depth_noise, frame);
  const double period = 1.0 / params_.camera.rate_hz;
  while (u.next_depth_time <= time_ + kScheduleTolerance_s) u.next_depth_time += period;
  return frame;
}

bool Simulation::set_state(uint16_t uav_id, const UavState& s) {
  auto it = index_.find(uav_id);
  if (it == index_.end()) return false;
  Uav& u = uavs_[it->second];
  if (static_cast<int>(s.rotor_speeds.size()) != u.flight.rotor_speeds.size()) return false;
  if (!finite(s.position) || !finite(s.velocity) || !finite(s.angular_velocity_body) ||
      !s.orientation.coeffs().allFinite() || s.orientation.norm() == 0.0) {
    return false;
  }
  for (double w : s.rotor_speeds) {
    if (!std::isfinite(w)) return false;
  }
  u.flight.position = s.position;
  u.flight.velocity = s.velocity;
  u.flight.orientation = s.orientation.normalized();
  u.flight.angular_velocity_body = s.angular_velocity_body;
  for (std::size_t i = 0; i < s.rotor_speeds.size(); ++i) {
    u.flight.rotor_speeds[static_cast<int>(i)] =
        std::clamp(s.rotor_speeds[i], 0.0, model_.vehicle().max_rotor_speed_rad_s);
  }
  u.landed = s.landed;
  u.crashed = s.crashed;
  u.failsafe = s.failsafe;
  refresh_truth(u);
  return true;
}

}  // namespace swarm::simworld
