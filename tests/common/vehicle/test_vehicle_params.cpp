#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "swarm/vehicle/vehicle_params.hpp"

namespace swarm::vehicle {
namespace {

// Wrench from first principles: sum of r_i x (0, 0, T_i) and the rotors'
// reaction torques, independent of allocation_matrix().
Eigen::Vector4d brute_force_wrench(const VehicleParams& v, const Eigen::VectorXd& speeds) {
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  double thrust = 0.0;
  for (int i = 0; i < v.rotor_count(); ++i) {
    const Rotor& r = v.rotors[static_cast<std::size_t>(i)];
    const double t = v.motor_constant_n_s2 * speeds[i] * speeds[i];
    torque += r.position_body().cross(Eigen::Vector3d(0.0, 0.0, t));
    // A rotor spinning counter-clockwise (seen from above) pushes the body clockwise.
    torque.z() += -r.direction * v.moment_constant_m * t;
    thrust += t;
  }
  return {torque.x(), torque.y(), torque.z(), thrust};
}

TEST(VehicleParams, AllocationMatchesCrossProductsForRandomSpeeds) {
  const VehicleParams v;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> speed(0.0, v.max_rotor_speed_rad_s);
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::VectorXd w(v.rotor_count());
    for (int i = 0; i < w.size(); ++i) w[i] = speed(rng);
    const Eigen::Vector4d expected = brute_force_wrench(v, w);
    const Eigen::Vector4d actual = v.allocation_matrix() * w.cwiseAbs2();
    EXPECT_LT((expected - actual).norm(), 1e-12 * (1.0 + expected.norm()));
  }
}

TEST(VehicleParams, HoverSpeedCarriesTheWeight) {
  const VehicleParams v;
  const double w = v.hover_rotor_speed_rad_s();
  EXPECT_NEAR(v.rotor_count() * v.motor_constant_n_s2 * w * w, v.mass_kg * kGravity_m_s2, 1e-12);
  // Hummingbird: sqrt(0.68 * 9.81 / (4 * 8.54858e-6)) = 441.684 rad/s.
  EXPECT_NEAR(w, 441.684, 0.001);
}

TEST(VehicleParams, ShippedHummingbirdFileEqualsTheDefaults) {
  const VehicleParams file =
      VehicleParams::load_file(std::string(SWARM_SOURCE_DIR) + "/config/vehicles/hummingbird.yaml");
  const VehicleParams defaults;
  EXPECT_EQ(file.name, "hummingbird");
  EXPECT_DOUBLE_EQ(file.mass_kg, defaults.mass_kg);
  EXPECT_EQ(file.inertia_diag_kg_m2, defaults.inertia_diag_kg_m2);
  EXPECT_DOUBLE_EQ(file.motor_constant_n_s2, defaults.motor_constant_n_s2);
  EXPECT_DOUBLE_EQ(file.time_constant_down_s, 0.025);
  ASSERT_EQ(file.rotor_count(), 4);
  EXPECT_LT((file.allocation_matrix() - defaults.allocation_matrix()).norm(), 1e-15);
}

TEST(VehicleParams, RejectsUnknownKeysAndDegenerateLayouts) {
  VehicleParams v;
  EXPECT_THROW(v.load(ConfigNode::from_string("mass_kgg: 1.0\n", "t.yaml")), ConfigError);
  EXPECT_THROW(v.load(ConfigNode::from_string("mass_kg: -1.0\n", "t.yaml")), ConfigError);
  // All rotors on one side and spinning the same way: no yaw authority.
  VehicleParams bad;
  bad.load(
      ConfigNode::from_string("rotors:\n"
                              "  - {angle_rad: 0.0, arm_length_m: 0.17, direction: 1}\n"
                              "  - {angle_rad: 0.0, arm_length_m: 0.17, direction: 1}\n"
                              "  - {angle_rad: 0.0, arm_length_m: 0.17, direction: 1}\n"
                              "  - {angle_rad: 0.0, arm_length_m: 0.17, direction: 1}\n",
                              "t.yaml"));
  EXPECT_THROW(bad.validate(), ConfigError);
  // Too heavy to hover.
  VehicleParams heavy;
  heavy.mass_kg = 50.0;
  EXPECT_THROW(heavy.validate(), ConfigError);
  EXPECT_NO_THROW(VehicleParams().validate());
}

}  // namespace
}  // namespace swarm::vehicle
