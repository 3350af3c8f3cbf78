#include "swarm/vehicle/vehicle_params.hpp"

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <sstream>

namespace swarm::vehicle {
namespace {

// Pivots below this make the allocation matrix rank deficient (RotorS uses
// the same threshold in calculateAllocationMatrix).
constexpr double kAllocationRankThreshold = 1e-9;

}  // namespace

Eigen::Vector3d Rotor::position_body() const {
  return {arm_length_m * std::cos(angle_rad), arm_length_m * std::sin(angle_rad), 0.0};
}

void Rotor::load(const ConfigNode& node) {
  node.require("angle_rad", angle_rad,
               Bounds<double>{-2.0 * std::numbers::pi, 2.0 * std::numbers::pi});
  node.require("arm_length_m", arm_length_m, Bounds<double>{0.01, 5.0});
  node.require("direction", direction, Bounds<int>{-1, 1});
  if (direction == 0) node.fail("direction", "must be +1 (counter-clockwise) or -1 (clockwise)");
  node.reject_unknown_keys();
}

std::vector<Rotor> VehicleParams::default_quad_x_plus() {
  constexpr double kArm = 0.17;  // m, RotorS hummingbird.xacro arm_length
  const double half_pi = std::numbers::pi / 2.0;
  return {{0.0, kArm, -1}, {half_pi, kArm, 1}, {std::numbers::pi, kArm, -1}, {-half_pi, kArm, 1}};
}

Eigen::MatrixXd VehicleParams::allocation_matrix() const {
  Eigen::MatrixXd a(4, rotor_count());
  for (int i = 0; i < rotor_count(); ++i) {
    const Rotor& r = rotors[static_cast<std::size_t>(i)];
    a(kRollTorque, i) = std::sin(r.angle_rad) * r.arm_length_m * motor_constant_n_s2;
    a(kPitchTorque, i) = -std::cos(r.angle_rad) * r.arm_length_m * motor_constant_n_s2;
    a(kYawTorque, i) = -r.direction * motor_constant_n_s2 * moment_constant_m;
    a(kThrust, i) = motor_constant_n_s2;
  }
  return a;
}

double VehicleParams::hover_rotor_speed_rad_s() const {
  return std::sqrt(mass_kg * kGravity_m_s2 / (rotor_count() * motor_constant_n_s2));
}

void VehicleParams::load(const ConfigNode& node) {
  node.read("name", name);
  node.read("mass_kg", mass_kg, Bounds<double>{0.01, 100.0});
  node.read("inertia_diag_kg_m2", inertia_diag_kg_m2, Bounds<double>{1e-6, 100.0});
  node.read("motor_constant_n_s2", motor_constant_n_s2, Bounds<double>{1e-9, 1e-2});
  node.read("moment_constant_m", moment_constant_m, Bounds<double>{0.0, 1.0});
  node.read("time_constant_up_s", time_constant_up_s, Bounds<double>{1e-4, 1.0});
  node.read("time_constant_down_s", time_constant_down_s, Bounds<double>{1e-4, 1.0});
  node.read("max_rotor_speed_rad_s", max_rotor_speed_rad_s, Bounds<double>{1.0, 1e5});
  node.read("rotor_drag_coefficient_n_s_m", rotor_drag_coefficient_n_s_m, Bounds<double>{0.0, 1.0});
  node.read("rolling_moment_coefficient_n_s", rolling_moment_coefficient_n_s,
            Bounds<double>{0.0, 1.0});
  node.read("body_drag_coefficient_kg_m", body_drag_coefficient_kg_m, Bounds<double>{0.0, 10.0});
  node.read("body_radius_m", body_radius_m, Bounds<double>{0.01, 5.0});
  node.read("landed_height_m", landed_height_m, Bounds<double>{0.0, 2.0});
  if (node.has("rotors")) {
    rotors.clear();
    for (const ConfigNode& item : node.child_list("rotors")) {
      Rotor r;
      r.load(item);
      rotors.push_back(r);
    }
  }
  node.reject_unknown_keys();
}

void VehicleParams::validate() const {
  if (rotor_count() < 4) {
    throw ConfigError("vehicle '" + name + "': needs at least 4 rotors, has " +
                      std::to_string(rotor_count()));
  }
  Eigen::FullPivLU<Eigen::MatrixXd> lu(allocation_matrix());
  lu.setThreshold(kAllocationRankThreshold);
  if (lu.rank() < 4) {
    throw ConfigError("vehicle '" + name +
                      "': rotor layout cannot produce independent roll, pitch, yaw and thrust "
                      "(allocation matrix rank " +
                      std::to_string(lu.rank()) + " < 4)");
  }
  if (hover_rotor_speed_rad_s() >= max_rotor_speed_rad_s) {
    std::ostringstream s;
    s << "vehicle '" << name << "': hover rotor speed " << hover_rotor_speed_rad_s()
      << " rad/s is not below max_rotor_speed_rad_s " << max_rotor_speed_rad_s;
    throw ConfigError(s.str());
  }
}

VehicleParams VehicleParams::load_file(const std::string& path) {
  VehicleParams params;
  params.load(ConfigNode::load_file(path));
  try {
    params.validate();
  } catch (const ConfigError& e) {
    throw ConfigError(path + ": " + e.what());
  }
  return params;
}

}  // namespace swarm::vehicle
