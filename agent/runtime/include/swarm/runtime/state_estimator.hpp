// Where the controller's state estimate comes from, one implementation per
// AgentParams::estimation, chosen once at start-up (make_state_estimator).
#pragma once

#include <memory>

#include "swarm/agent/geometric_controller.hpp"
#include "swarm/agent/navigation_ekf.hpp"
#include "swarm/common/swarm_link.hpp"

namespace swarm::agent {

class StateEstimator {
 public:
  virtual ~StateEstimator() = default;
  // The estimate of this tick from its own state; dt (s) since the previous
  // tick.
  virtual ControllerState estimate(const OwnState& state, double dt) = 0;
  // Forgets everything learnt so far (the agent was dropped and its past
  // state must not steer it); the next estimate starts afresh.
  virtual void reset() = 0;
};

// sim/state as it is (ground truth when simworld's noise is off).
class DirectEstimator final : public StateEstimator {
 public:
  ControllerState estimate(const OwnState& state, double dt) override;
  void reset() override {}
};

// NavigationEkf over sim/state's GPS-like position, velocity and attitude
// and its IMU-like specific force and angular rate.
class EkfEstimator final : public StateEstimator {
 public:
  explicit EkfEstimator(const NavigationEkfParams& params);
  ControllerState estimate(const OwnState& state, double dt) override;
  void reset() override;
  const NavigationEkf& filter() const { return ekf_; }

 private:
  NavigationEkfParams params_;
  NavigationEkf ekf_;
  // The IMU reading of the previous tick, which drives this tick's predict.
  Eigen::Vector3d last_specific_force_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_gyro_ = Eigen::Vector3d::Zero();
};

enum class Estimation { kDirect, kEkf };

std::unique_ptr<StateEstimator> make_state_estimator(Estimation kind,
                                                     const NavigationEkfParams& ekf);

}  // namespace swarm::agent
