// Typed parameters of the simulator (YAML keys = member names).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <numbers>

#include "swarm/common/config.hpp"

namespace swarm::simworld {

// Forward depth camera, rendered by ray casting, with a stereo noise model.
struct CameraParams {
  int width_px = 160;
  int height_px = 120;
  double horizontal_fov_rad = std::numbers::pi / 2.0;  // rad (90 deg)
  double min_range_m = 0.2;                            // m, nearer: invalid (0)
  double max_range_m = 10.0;                           // m, farther: invalid (0)
  double rate_hz = 15.0;                               // Hz
  double pitch_rad = 0.0;                        // rad, rotation about body +y: positive looks down
  Eigen::Vector3d offset_body_m{0.1, 0.0, 0.0};  // m, optical centre in the body frame
  // Stereo depth noise sigma(z) = z^2 * disparity_noise_px / (focal * baseline).
  bool noise_enabled = false;
  double baseline_m = 0.05;  // m, Intel RealSense D435 stereo baseline (50 mm)
  // Focal length of the stereo matcher, which works at 640 px width (90 deg
  // HFOV) before the image is downsampled to width_px.
  double stereo_focal_length_px = 320.0;  // px
  double disparity_noise_px = 0.08;       // px RMS, D400-series sub-pixel spec

  double fx_px() const;  // rendered focal length
  double sigma_m(double depth_m) const;
  void load(const ConfigNode& node);
  void validate() const;
};

// GPS/IMU-like white noise on UavState (Simulation::measured).
struct StateNoiseParams {
  bool enabled = false;
  double position_std_m = 0.02;          // m, RTK-grade GPS
  double velocity_std_m_s = 0.02;        // m/s
  double attitude_std_rad = 0.005;       // rad, per axis
  double gyro_std_rad_s = 0.005;         // rad/s
  double accelerometer_std_m_s2 = 0.05;  // m/s^2
  void load(const ConfigNode& node);
};

// Wind = mean + first-order Gauss-Markov gust, the same everywhere; it acts
// through rotor and body drag on the air-relative velocity.
struct GustParams {
  bool enabled = false;
  Eigen::Vector3d mean_wind_m_s = Eigen::Vector3d::Zero();  // m/s, world
  double gust_std_m_s = 1.0;                                // m/s, per axis, stationary
  double correlation_time_s = 2.0;                          // s
  void load(const ConfigNode& node);
};

enum class CollisionPolicy { kRecordAndContinue, kCrash };

struct CollisionParams {
  CollisionPolicy policy = CollisionPolicy::kRecordAndContinue;
  // A contact ends only when the distance exceeds the contact threshold by
  // this much, so that grazing does not report one episode per step.
  double release_margin_m = 0.02;  // m
  // Touch-downs slower and more level than this are landings, others are
  // ground collisions.
  double max_landing_vertical_speed_m_s = 1.0;    // m/s
  double max_landing_horizontal_speed_m_s = 1.0;  // m/s
  double max_landing_tilt_rad = 0.5;              // rad (about 29 deg)
  void load(const ConfigNode& node);
};

// Built-in "land" failsafe of the simulated flight controller. Attitude gains
// as angular accelerations: RotorS lee controller hummingbird gains
// (attitude 0.7, rate 0.1 N m) divided by I_xx = 0.007 kg m^2.
struct FailsafeParams {
  double descent_speed_m_s = 0.5;       // m/s
  double vertical_gain_1_s = 2.0;       // 1/s, vertical speed error -> acceleration
  double horizontal_gain_1_s = 1.0;     // 1/s, horizontal speed -> braking acceleration
  double max_tilt_rad = 0.35;           // rad (20 deg)
  double attitude_gain_1_s2 = 100.0;    // 1/s^2
  double rate_gain_1_s = 14.3;          // 1/s
  double yaw_attitude_gain_1_s2 = 2.9;  // 1/s^2 (RotorS 0.035 / 0.012)
  double yaw_rate_gain_1_s = 2.1;       // 1/s (RotorS 0.025 / 0.012)
  void load(const ConfigNode& node);
};

struct SimulationParams {
  double control_rate_hz = 100.0;   // Hz, one step() per control tick
  double physics_rate_hz = 1000.0;  // Hz, RK4 substeps; an integer multiple of the control rate
  unsigned seed = 1;                // every random stream (gusts, noise) derives from it
  CameraParams camera;
  StateNoiseParams state_noise;
  GustParams gusts;
  CollisionParams collisions;
  FailsafeParams failsafe;

  int substeps_per_tick() const;
  void load(const ConfigNode& node);
  // Physics >= 500 Hz and an integer multiple of the control rate, etc.
  void validate() const;
};

}  // namespace swarm::simworld
