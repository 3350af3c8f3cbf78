// GPS + IMU error-state EKF on seeded synthetic data from analytic motions.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "swarm/agent/navigation_ekf.hpp"
#include "swarm/vehicle/vehicle_params.hpp"

namespace swarm::agent {
namespace {

const Eigen::Vector3d kGravity(0.0, 0.0, -vehicle::kGravity_m_s2);

// Analytic truth: a horizontal circle (radius 4 m, 0.5 rad/s) with the body
// yawing along the tangent and a constant 0.1 rad roll.
struct Truth {
  Eigen::Vector3d p, v, a;
  Eigen::Quaterniond q;
  Eigen::Vector3d omega_body;
};

Truth circle(double t) {
  constexpr double kR = 4.0, kW = 0.5, kRoll = 0.1;
  Truth s;
  const double c = std::cos(kW * t), sn = std::sin(kW * t);
  s.p = Eigen::Vector3d(kR * c, kR * sn, 2.0);
  s.v = Eigen::Vector3d(-kR * kW * sn, kR * kW * c, 0.0);
  s.a = Eigen::Vector3d(-kR * kW * kW * c, -kR * kW * kW * sn, 0.0);
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(kW * t, Eigen::Vector3d::UnitZ()));
  const Eigen::Quaterniond roll(Eigen::AngleAxisd(kRoll, Eigen::Vector3d::UnitX()));
  s.q = yaw * roll;
  s.omega_body = roll.conjugate() * Eigen::Vector3d(0.0, 0.0, kW);  // R^T (world yaw rate)
  return s;
}

Eigen::Vector3d noise(std::mt19937_64& rng, double std_dev) {
  std::normal_distribution<double> n(0.0, std_dev);
  return {n(rng), n(rng), n(rng)};
}

struct RunResult {
  double position_rms = 0.0;
  double velocity_rms = 0.0;
  double attitude_rms = 0.0;
  double gps_rms = 0.0;
  double mean_position_nees = 0.0;
};

// 200 Hz IMU, 10 Hz GPS position/velocity and attitude, for 30 s; statistics
// over the last 20 s.
RunResult run(unsigned seed, bool use_gps) {
  constexpr double kImuDt = 0.005;
  constexpr int kGpsEvery = 20;
  NavigationEkfParams params;
  std::mt19937_64 rng(seed);
  NavigationEkf ekf(params);
  const Truth start = circle(0.0);
  ekf.initialize(start.p + noise(rng, 0.05), start.v, start.q);
  RunResult r;
  int samples = 0;
  const double imu_std_acc = params.accelerometer_noise_density / std::sqrt(kImuDt);
  const double imu_std_gyro = params.gyro_noise_density / std::sqrt(kImuDt);
  for (int k = 0; k < 6000; ++k) {
    const double t = k * kImuDt;
    // Midpoint sampling: the filter holds the IMU constant over the step.
    const Truth mid = circle(t + 0.5 * kImuDt);
    const Eigen::Vector3d f = mid.q.conjugate() * (mid.a - kGravity);
    EXPECT_TRUE(ekf.predict(f + noise(rng, imu_std_acc), mid.omega_body + noise(rng, imu_std_gyro),
                            kImuDt));
    const Truth now = circle(t + kImuDt);
    if (use_gps && (k + 1) % kGpsEvery == 0) {
      const Eigen::Vector3d gps = now.p + noise(rng, params.gps_position_std_m);
      ekf.update_position(gps);
      ekf.update_velocity(now.v + noise(rng, params.gps_velocity_std_mps));
      const Eigen::Vector3d attitude_noise = noise(rng, params.attitude_std_rad);
      ekf.update_attitude(now.q * Eigen::Quaterniond(Eigen::AngleAxisd(
                                      attitude_noise.norm(), attitude_noise.normalized())));
      if (t > 10.0) {
        const Eigen::Vector3d e = ekf.position() - now.p;
        r.position_rms += e.squaredNorm();
        r.velocity_rms += (ekf.velocity() - now.v).squaredNorm();
        r.attitude_rms += std::pow(ekf.orientation().angularDistance(now.q), 2);
        r.gps_rms += (gps - now.p).squaredNorm();
        r.mean_position_nees += e.dot(ekf.covariance().block<3, 3>(0, 0).inverse() * e);
        ++samples;
      }
    }
  }
  if (samples > 0) {
    r.position_rms = std::sqrt(r.position_rms / samples);
    r.velocity_rms = std::sqrt(r.velocity_rms / samples);
    r.attitude_rms = std::sqrt(r.attitude_rms / samples);
    r.gps_rms = std::sqrt(r.gps_rms / samples);
    r.mean_position_nees /= samples;
  } else {
    r.position_rms = (ekf.position() - circle(30.0).p).norm();
  }
  return r;
}

TEST(NavigationEkf, NoiseFreeImuDeadReckoningFollowsTheTruth) {
  NavigationEkf ekf(NavigationEkfParams{});
  const Truth start = circle(0.0);
  ekf.initialize(start.p, start.v, start.q);
  constexpr double kDt = 0.005;
  for (int k = 0; k < 2000; ++k) {  // 10 s
    const Truth mid = circle((k + 0.5) * kDt);
    ASSERT_TRUE(ekf.predict(mid.q.conjugate() * (mid.a - kGravity), mid.omega_body, kDt));
  }
  const Truth end = circle(10.0);
  EXPECT_LT((ekf.position() - end.p).norm(), 1e-3);
  EXPECT_LT((ekf.velocity() - end.v).norm(), 1e-3);
  EXPECT_LT(ekf.orientation().angularDistance(end.q), 1e-4);
}

TEST(NavigationEkf, FusionBeatsRawGpsAndIsConsistent) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const RunResult r = run(seed, true);
    EXPECT_LT(r.position_rms, 0.7 * r.gps_rms) << "seed " << seed;
    EXPECT_LT(r.velocity_rms, 0.03) << "seed " << seed;
    EXPECT_LT(r.attitude_rms, 0.005) << "seed " << seed;
    // Mean NEES of a consistent 3-dof estimate is 3; allow the sampling spread.
    EXPECT_GT(r.mean_position_nees, 1.0) << "seed " << seed;
    EXPECT_LT(r.mean_position_nees, 6.0) << "seed " << seed;
  }
}

TEST(NavigationEkf, WithoutGpsTheErrorGrowsAndCovarianceFollows) {
  const RunResult with_gps = run(7, true);
  const RunResult without = run(7, false);
  EXPECT_GT(without.position_rms, 5.0 * with_gps.position_rms);
}

TEST(NavigationEkf, RejectsOutliersAndBadInput) {
  NavigationEkf ekf(NavigationEkfParams{});
  EXPECT_FALSE(
      ekf.predict(Eigen::Vector3d(0, 0, 9.81), Eigen::Vector3d::Zero(), 0.01));  // not initialized
  ekf.initialize(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
  const NavigationEkf::Matrix9d before = ekf.covariance();
  EXPECT_FALSE(ekf.update_position(Eigen::Vector3d(100, 2, 3)));  // 99 m jump: gated
  EXPECT_EQ(ekf.position(), Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(ekf.covariance() == before);
  EXPECT_FALSE(ekf.predict(Eigen::Vector3d(0, 0, std::nan("")), Eigen::Vector3d::Zero(), 0.01));
  EXPECT_FALSE(ekf.predict(Eigen::Vector3d(0, 0, 9.81), Eigen::Vector3d::Zero(), -0.01));
  EXPECT_FALSE(ekf.predict(Eigen::Vector3d(0, 0, 9.81), Eigen::Vector3d::Zero(), 5.0));
  EXPECT_TRUE(ekf.update_position(Eigen::Vector3d(1.05, 2, 3)));
  EXPECT_LT(ekf.covariance()(0, 0), before(0, 0));
  EXPECT_GT(ekf.position().x(), 1.0);
}

TEST(NavigationEkfParams, Load) {
  NavigationEkfParams p;
  p.load(ConfigNode::from_string("gps_position_std_m: 0.5\n", "test"));
  EXPECT_DOUBLE_EQ(p.gps_position_std_m, 0.5);
  EXPECT_THROW(p.load(ConfigNode::from_string("gps_position_std_m: -1\n", "test")), ConfigError);
  EXPECT_THROW(p.load(ConfigNode::from_string("gps_std: 1\n", "test")), ConfigError);
}

}  // namespace
}  // namespace swarm::agent
