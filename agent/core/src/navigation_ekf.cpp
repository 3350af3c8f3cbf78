#include "swarm/agent/navigation_ekf.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "swarm/vehicle/vehicle_params.hpp"

namespace swarm::agent {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

Eigen::Quaterniond exp_map(const Eigen::Vector3d& rotation_vector) {
  const double angle = rotation_vector.norm();
  if (angle < 1e-12)
    return Eigen::Quaterniond(1.0, 0.5 * rotation_vector.x(), 0.5 * rotation_vector.y(),
                              0.5 * rotation_vector.z())
        .normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation_vector / angle));
}

Eigen::Vector3d log_map(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in.normalized();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // shortest rotation
  const double sin_half = q.vec().norm();
  if (sin_half < 1e-12) return 2.0 * q.vec();
  const double angle = 2.0 * std::atan2(sin_half, q.w());
  return angle * q.vec() / sin_half;
}

}  // namespace

void NavigationEkfParams::load(const ConfigNode& node) {
  node.read("accelerometer_noise_density", accelerometer_noise_density, Bounds<double>{1e-6, 10.0});
  node.read("gyro_noise_density", gyro_noise_density, Bounds<double>{1e-7, 1.0});
  node.read("gps_position_std_m", gps_position_std_m, Bounds<double>{1e-4, 100.0});
  node.read("gps_velocity_std_mps", gps_velocity_std_mps, Bounds<double>{1e-4, 100.0});
  node.read("attitude_std_rad", attitude_std_rad, Bounds<double>{1e-5, 1.0});
  node.read("initial_position_std_m", initial_position_std_m, Bounds<double>{1e-4, 1000.0});
  node.read("initial_velocity_std_mps", initial_velocity_std_mps, Bounds<double>{1e-4, 100.0});
  node.read("initial_attitude_std_rad", initial_attitude_std_rad, Bounds<double>{1e-5, 3.2});
  node.read("innovation_gate", innovation_gate, Bounds<double>{1.0, 1e6});
  node.read("max_predict_dt_s", max_predict_dt_s, Bounds<double>{1e-4, 1.0});
  node.reject_unknown_keys();
}

NavigationEkf::NavigationEkf(const NavigationEkfParams& params) : params_(params) {}

void NavigationEkf::initialize(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                               const Eigen::Quaterniond& orientation) {
  position_ = position;
  velocity_ = velocity;
  orientation_ = orientation.normalized();
  covariance_.setZero();
  covariance_.block<3, 3>(0, 0).diagonal().setConstant(params_.initial_position_std_m *
                                                       params_.initial_position_std_m);
  covariance_.block<3, 3>(3, 3).diagonal().setConstant(params_.initial_velocity_std_mps *
                                                       params_.initial_velocity_std_mps);
  covariance_.block<3, 3>(6, 6).diagonal().setConstant(params_.initial_attitude_std_rad *
                                                       params_.initial_attitude_std_rad);
  initialized_ = true;
}

bool NavigationEkf::predict(const Eigen::Vector3d& f, const Eigen::Vector3d& w, double dt) {
  if (!initialized_ || !f.allFinite() || !w.allFinite() || !(dt > 0.0) ||
      dt > params_.max_predict_dt_s)
    return false;
  // The specific force is rotated with the mid-step attitude: second-order
  // accurate for a body that turns during the step.
  const Eigen::Matrix3d r = (orientation_ * exp_map(0.5 * w * dt)).toRotationMatrix();
  const Eigen::Vector3d gravity(0.0, 0.0, -vehicle::kGravity_m_s2);
  const Eigen::Vector3d a = r * f + gravity;
  position_ += velocity_ * dt + 0.5 * a * dt * dt;
  velocity_ += a * dt;
  const Eigen::Quaterniond step = exp_map(w * dt);
  orientation_ = (orientation_ * step).normalized();
  angular_velocity_body_ = w;

  // Error-state transition (Sola 2017, Eq. 269 without biases).
  Matrix9d transition = Matrix9d::Identity();
  transition.block<3, 3>(0, 3) = Eigen::Matrix3d::Identity() * dt;
  transition.block<3, 3>(3, 6) = -r * skew(f) * dt;
  transition.block<3, 3>(6, 6) = step.toRotationMatrix().transpose();
  Matrix9d noise = Matrix9d::Zero();
  noise.block<3, 3>(3, 3).diagonal().setConstant(params_.accelerometer_noise_density *
                                                 params_.accelerometer_noise_density * dt);
  noise.block<3, 3>(6, 6).diagonal().setConstant(params_.gyro_noise_density *
                                                 params_.gyro_noise_density * dt);
  covariance_ = transition * covariance_ * transition.transpose() + noise;
  return true;
}

bool NavigationEkf::update(int block, const Eigen::Vector3d& innovation, double std_dev) {
  const Eigen::Matrix3d s =
      covariance_.block<3, 3>(block, block) + Eigen::Matrix3d::Identity() * (std_dev * std_dev);
  const Eigen::LLT<Eigen::Matrix3d> llt(s);
  if (llt.info() != Eigen::Success) return false;
  if (innovation.dot(llt.solve(innovation)) > params_.innovation_gate) return false;
  // K = P H^T S^-1 with H selecting the block.
  const Eigen::Matrix<double, 9, 3> gain =
      llt.solve(covariance_.block<9, 3>(0, block).transpose()).transpose();
  const Eigen::Matrix<double, 9, 1> correction = gain * innovation;
  // Joseph form keeps P symmetric positive definite.
  Matrix9d i_kh = Matrix9d::Identity();
  i_kh.block<9, 3>(0, block) -= gain;
  covariance_ =
      i_kh * covariance_ * i_kh.transpose() + gain * (std_dev * std_dev) * gain.transpose();
  position_ += correction.segment<3>(0);
  velocity_ += correction.segment<3>(3);
  orientation_ = (orientation_ * exp_map(correction.segment<3>(6))).normalized();
  return true;
}

bool NavigationEkf::update_position(const Eigen::Vector3d& gps_position) {
  if (!initialized_ || !gps_position.allFinite()) return false;
  return update(0, gps_position - position_, params_.gps_position_std_m);
}

bool NavigationEkf::update_velocity(const Eigen::Vector3d& gps_velocity) {
  if (!initialized_ || !gps_velocity.allFinite()) return false;
  return update(3, gps_velocity - velocity_, params_.gps_velocity_std_mps);
}

bool NavigationEkf::update_attitude(const Eigen::Quaterniond& measured) {
  if (!initialized_ || !measured.coeffs().allFinite() || measured.norm() < 0.5) return false;
  return update(6, log_map(orientation_.conjugate() * measured.normalized()),
                params_.attitude_std_rad);
}

}  // namespace swarm::agent
