#include "swarm/runtime/state_estimator.hpp"

namespace swarm::agent {
namespace {

Eigen::Quaterniond orientation_of(const OwnState& s) {
  return Eigen::Quaterniond(s.orientation_wxyz[0], s.orientation_wxyz[1], s.orientation_wxyz[2],
                            s.orientation_wxyz[3]);
}

}  // namespace

ControllerState DirectEstimator::estimate(const OwnState& state, double) {
  ControllerState c;
  c.position = state.position;
  c.velocity = state.velocity;
  c.orientation = orientation_of(state);
  c.angular_velocity_body = state.angular_velocity;
  return c;
}

EkfEstimator::EkfEstimator(const NavigationEkfParams& params) : params_(params), ekf_(params) {}

ControllerState EkfEstimator::estimate(const OwnState& state, double dt) {
  const Eigen::Quaterniond q = orientation_of(state);
  if (!ekf_.initialized()) {
    ekf_.initialize(state.position, state.velocity, q);
  } else {
    // Predict with the IMU reading of the previous tick, then correct with
    // this tick's GPS-like position, velocity and attitude.
    ekf_.predict(last_specific_force_, last_gyro_, dt);
    ekf_.update_position(state.position);
    ekf_.update_velocity(state.velocity);
    ekf_.update_attitude(q);
  }
  last_specific_force_ = state.specific_force;
  last_gyro_ = state.angular_velocity;
  ControllerState c;
  c.position = ekf_.position();
  c.velocity = ekf_.velocity();
  c.orientation = ekf_.orientation();
  c.angular_velocity_body = state.angular_velocity;
  return c;
}

void EkfEstimator::reset() {
  // The previous IMU reading stays: it is overwritten by the estimate that
  // initializes the filter again before any predict uses it.
  ekf_ = NavigationEkf(params_);
}

std::unique_ptr<StateEstimator> make_state_estimator(Estimation kind,
                                                     const NavigationEkfParams& ekf) {
  switch (kind) {
    case Estimation::kDirect:
      return std::make_unique<DirectEstimator>();
    case Estimation::kEkf:
      return std::make_unique<EkfEstimator>(ekf);
  }
  return std::make_unique<DirectEstimator>();
}

}  // namespace swarm::agent
