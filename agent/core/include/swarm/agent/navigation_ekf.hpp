// GPS + IMU state estimation (the paper, Sec. II: "GPS and IMU data are fused
// into the state estimation module for odometry extraction").
//
// An error-state EKF (Sola 2017, "Quaternion kinematics for the error-state
// Kalman filter", Sec. 5 and 7) over position, velocity and attitude:
// nominal state (p, v, q body->world), 9-dimensional error state
// (dp, dv, dtheta) with the attitude error in the body frame,
// q_true = q (x) Exp(dtheta). The IMU (specific force and angular rate, body
// frame) drives the prediction; GPS position, GPS velocity and an AHRS
// attitude (what simworld's measured state provides) are updates. IMU biases
// are not estimated: simworld's IMU noise is white.
//
// Loop functions return bool (false = input rejected: non-finite, dt out of
// range, or innovation beyond the gate) and never throw or allocate.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "swarm/common/config.hpp"

namespace swarm::agent {

struct NavigationEkfParams {
  // Continuous-time white-noise densities of the IMU: simworld's per-sample
  // standard deviations (0.05 m/s^2, 0.005 rad/s) times sqrt(dt) at its
  // 100 Hz control rate.
  double accelerometer_noise_density = 0.005;  // m/s^2/sqrt(Hz)
  double gyro_noise_density = 0.0005;          // rad/s/sqrt(Hz)
  // Measurement standard deviations (simworld StateNoiseParams defaults).
  double gps_position_std_m = 0.02;    // m
  double gps_velocity_std_mps = 0.02;  // m/s
  double attitude_std_rad = 0.005;     // rad, per axis
  // Initial uncertainty.
  double initial_position_std_m = 0.1;     // m
  double initial_velocity_std_mps = 0.1;   // m/s
  double initial_attitude_std_rad = 0.05;  // rad
  // Mahalanobis gate on 3-dof innovations: chi-square 99.9 % quantile.
  double innovation_gate = 16.27;
  double max_predict_dt_s = 0.1;  // s, longer gaps are rejected (reinitialize instead)

  void load(const ConfigNode& node);
};

class NavigationEkf {
 public:
  using Matrix9d = Eigen::Matrix<double, 9, 9>;

  explicit NavigationEkf(const NavigationEkfParams& params);

  void initialize(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                  const Eigen::Quaterniond& orientation);
  bool initialized() const { return initialized_; }

  // IMU prediction over dt (s) with specific force (m/s^2) and angular rate
  // (rad/s), both in the body frame, held constant over the step.
  bool predict(const Eigen::Vector3d& specific_force_body,
               const Eigen::Vector3d& angular_velocity_body, double dt);
  bool update_position(const Eigen::Vector3d& gps_position);
  bool update_velocity(const Eigen::Vector3d& gps_velocity);
  bool update_attitude(const Eigen::Quaterniond& measured_orientation);

  const Eigen::Vector3d& position() const { return position_; }
  const Eigen::Vector3d& velocity() const { return velocity_; }
  const Eigen::Quaterniond& orientation() const { return orientation_; }
  // Angular velocity of the last prediction (body frame): the gyro reading,
  // reported with the estimate since no bias is estimated.
  const Eigen::Vector3d& angular_velocity_body() const { return angular_velocity_body_; }
  const Matrix9d& covariance() const { return covariance_; }

 private:
  // Generic 3-dof update on error-state block `block` (0 p, 3 v, 6 theta).
  bool update(int block, const Eigen::Vector3d& innovation, double std_dev);

  NavigationEkfParams params_;
  bool initialized_ = false;
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d angular_velocity_body_ = Eigen::Vector3d::Zero();
  Matrix9d covariance_ = Matrix9d::Identity();
};

}  // namespace swarm::agent
