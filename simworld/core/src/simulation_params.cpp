#include "swarm/simworld/simulation_params.hpp"

#include <cmath>
#include <map>

namespace swarm::simworld {
namespace {

// The issue requires RK4 at >= 500 Hz inside each control tick.
constexpr double kMinPhysicsRate_Hz = 500.0;
// Relative tolerance when checking that physics/control is an integer.
constexpr double kRateRatioTolerance = 1e-9;
constexpr int kMaxImageSide_px = 4096;

const Bounds<double> kNonNegative{0.0, 1e6};

}  // namespace

double CameraParams::fx_px() const { return 0.5 * width_px / std::tan(0.5 * horizontal_fov_rad); }

double CameraParams::sigma_m(double depth_m) const {
  return depth_m * depth_m * disparity_noise_px / (stereo_focal_length_px * baseline_m);
}

void CameraParams::load(const ConfigNode& node) {
  node.read("width_px", width_px, Bounds<int>{1, kMaxImageSide_px});
  node.read("height_px", height_px, Bounds<int>{1, kMaxImageSide_px});
  node.read("horizontal_fov_rad", horizontal_fov_rad, Bounds<double>{0.01, 3.0});
  node.read("min_range_m", min_range_m, Bounds<double>{0.0, 1e3});
  node.read("max_range_m", max_range_m, Bounds<double>{0.01, 65.0});  // uint16 mm
  node.read("rate_hz", rate_hz, Bounds<double>{0.1, 1000.0});
  node.read("pitch_rad", pitch_rad, Bounds<double>{-1.6, 1.6});
  node.read("offset_body_m", offset_body_m, Bounds<double>{-5.0, 5.0});
  node.read("noise_enabled", noise_enabled);
  node.read("baseline_m", baseline_m, Bounds<double>{1e-3, 10.0});
  node.read("stereo_focal_length_px", stereo_focal_length_px, Bounds<double>{1.0, 1e5});
  node.read("disparity_noise_px", disparity_noise_px, kNonNegative);
  node.reject_unknown_keys();
}

void CameraParams::validate() const {
  if (max_range_m <= min_range_m) {
    throw ConfigError("camera: max_range_m must exceed min_range_m");
  }
}

void StateNoiseParams::load(const ConfigNode& node) {
  node.read("enabled", enabled);
  node.read("position_std_m", position_std_m, kNonNegative);
  node.read("velocity_std_m_s", velocity_std_m_s, kNonNegative);
  node.read("attitude_std_rad", attitude_std_rad, Bounds<double>{0.0, 1.0});
  node.read("gyro_std_rad_s", gyro_std_rad_s, kNonNegative);
  node.read("accelerometer_std_m_s2", accelerometer_std_m_s2, kNonNegative);
  node.reject_unknown_keys();
}

void GustParams::load(const ConfigNode& node) {
  node.read("enabled", enabled);
  node.read("mean_wind_m_s", mean_wind_m_s, Bounds<double>{-100.0, 100.0});
  node.read("gust_std_m_s", gust_std_m_s, Bounds<double>{0.0, 100.0});
  node.read("correlation_time_s", correlation_time_s, Bounds<double>{1e-3, 1e4});
  node.reject_unknown_keys();
}

void CollisionParams::load(const ConfigNode& node) {
  node.read_enum("policy", policy,
                 std::map<std::string, CollisionPolicy>{
                     {"record_and_continue", CollisionPolicy::kRecordAndContinue},
                     {"crash", CollisionPolicy::kCrash}});
  node.read("release_margin_m", release_margin_m, Bounds<double>{0.0, 1.0});
  node.read("max_landing_vertical_speed_m_s", max_landing_vertical_speed_m_s, kNonNegative);
  node.read("max_landing_horizontal_speed_m_s", max_landing_horizontal_speed_m_s, kNonNegative);
  node.read("max_landing_tilt_rad", max_landing_tilt_rad, Bounds<double>{0.0, 3.2});
  node.reject_unknown_keys();
}

void FailsafeParams::load(const ConfigNode& node) {
  node.read("descent_speed_m_s", descent_speed_m_s, Bounds<double>{0.01, 10.0});
  node.read("vertical_gain_1_s", vertical_gain_1_s, Bounds<double>{0.01, 100.0});
  node.read("horizontal_gain_1_s", horizontal_gain_1_s, Bounds<double>{0.0, 100.0});
  node.read("max_tilt_rad", max_tilt_rad, Bounds<double>{0.0, 1.0});
  node.read("attitude_gain_1_s2", attitude_gain_1_s2, Bounds<double>{0.01, 1e4});
  node.read("rate_gain_1_s", rate_gain_1_s, Bounds<double>{0.0, 1e3});
  node.read("yaw_attitude_gain_1_s2", yaw_attitude_gain_1_s2, Bounds<double>{0.0, 1e4});
  node.read("yaw_rate_gain_1_s", yaw_rate_gain_1_s, Bounds<double>{0.0, 1e3});
  node.reject_unknown_keys();
}

int SimulationParams::substeps_per_tick() const {
  return static_cast<int>(std::lround(physics_rate_hz / control_rate_hz));
}

void SimulationParams::load(const ConfigNode& node) {
  node.read("control_rate_hz", control_rate_hz, Bounds<double>{1.0, 10000.0});
  node.read("physics_rate_hz", physics_rate_hz, Bounds<double>{kMinPhysicsRate_Hz, 1e6});
  node.read("seed", seed);
  if (auto c = node.optional_child("camera")) camera.load(*c);
  if (auto c = node.optional_child("state_noise")) state_noise.load(*c);
  if (auto c = node.optional_child("gusts")) gusts.load(*c);
  if (auto c = node.optional_child("collisions")) collisions.load(*c);
  if (auto c = node.optional_child("failsafe")) failsafe.load(*c);
  node.reject_unknown_keys();
}

void SimulationParams::validate() const {
  if (physics_rate_hz < kMinPhysicsRate_Hz) {
    throw ConfigError("simulation: physics_rate_hz must be >= 500 Hz");
  }
  const double ratio = physics_rate_hz / control_rate_hz;
  if (ratio < 1.0 || std::abs(ratio - std::round(ratio)) > kRateRatioTolerance * ratio) {
    throw ConfigError("simulation: physics_rate_hz (" + std::to_string(physics_rate_hz) +
                      ") must be an integer multiple of control_rate_hz (" +
                      std::to_string(control_rate_hz) + ")");
  }
  camera.validate();
}

}  // namespace swarm::simworld
