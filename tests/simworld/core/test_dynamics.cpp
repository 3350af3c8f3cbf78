// Physics acceptance tests against analytic references.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_helpers.hpp"

namespace swarm::simworld {
namespace {

using test::empty_world;
using test::hover_command;
using test::hovering_at;
using vehicle::kGravity_m_s2;

constexpr uint16_t kId = 1;

Simulation single_uav(SimulationParams params = {}, VehicleParams vehicle = {},
                      Eigen::Vector3d position = {0.0, 0.0, 50.0}) {
  return Simulation(params, empty_world(), vehicle, {{kId, position, 0.0}});
}

TEST(Dynamics, AnalyticHoverSpeedHoldsAltitudeWithinOneMillimetreFor10s) {
  Simulation sim = single_uav();
  const Eigen::Vector3d start(1.0, -2.0, 2.0);
  ASSERT_TRUE(sim.set_state(kId, hovering_at(sim.vehicle(), start)));
  const std::vector<double> hover = hover_command(sim.vehicle());
  const int ticks = static_cast<int>(std::lround(10.0 / sim.control_dt()));
  double worst = 0.0;
  for (int k = 0; k < ticks; ++k) {
    ASSERT_TRUE(sim.set_rotor_speed_command(kId, hover));
    sim.step();
    worst = std::max(worst, (sim.truth(kId).position - start).norm());
  }
  EXPECT_NEAR(sim.time(), 10.0, 1e-12);
  EXPECT_LT(worst, 1e-3);
  EXPECT_FALSE(sim.truth(kId).landed);
  // Hovering, the accelerometer reads +g along body z.
  EXPECT_NEAR(sim.truth(kId).specific_force_body.z(), kGravity_m_s2, 1e-9);
}

TEST(Dynamics, FreeFallMatchesHalfGTSquared) {
  Simulation sim = single_uav();
  const double z0 = 100.0;
  UavState s = hovering_at(sim.vehicle(), {0.0, 0.0, z0});
  std::fill(s.rotor_speeds.begin(), s.rotor_speeds.end(), 0.0);
  ASSERT_TRUE(sim.set_state(kId, s));
  for (int k = 1; k <= 300; ++k) {
    sim.step();
    const double t = sim.time();
    ASSERT_NEAR(sim.truth(kId).position.z(), z0 - 0.5 * kGravity_m_s2 * t * t, 1e-9) << "t=" << t;
    ASSERT_NEAR(sim.truth(kId).velocity.z(), -kGravity_m_s2 * t, 1e-9);
  }
  // In free fall the accelerometer reads zero.
  EXPECT_LT(sim.truth(kId).specific_force_body.norm(), 1e-12);
}

double mechanical_energy(const UavState& s, const VehicleParams& v) {
  const Eigen::Vector3d& w = s.angular_velocity_body;
  return 0.5 * v.mass_kg * s.velocity.squaredNorm() + v.mass_kg * kGravity_m_s2 * s.position.z() +
         0.5 * w.dot(v.inertia_diag_kg_m2.cwiseProduct(w));
}

TEST(Dynamics, WithDragAndMotorsOffEnergyNeverIncreases) {
  VehicleParams vehicle;
  vehicle.body_drag_coefficient_kg_m = 0.05;
  Simulation sim = single_uav({}, vehicle);
  UavState s = hovering_at(vehicle, {0.0, 0.0, 200.0});
  std::fill(s.rotor_speeds.begin(), s.rotor_speeds.end(), 0.0);
  s.velocity = {3.0, -2.0, 4.0};
  s.angular_velocity_body = {1.0, -0.5, 2.0};
  s.orientation = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized());
  ASSERT_TRUE(sim.set_state(kId, s));
  double previous = mechanical_energy(sim.truth(kId), vehicle);
  const double initial = previous;
  for (int k = 0; k < 400; ++k) {
    sim.step();
    const double e = mechanical_energy(sim.truth(kId), vehicle);
    // Round-off allowance: 1e-12 of the energy scale.
    ASSERT_LE(e, previous + 1e-12 * std::abs(initial)) << "tick " << k;
    previous = e;
  }
  // Drag must actually dissipate: the body falls towards terminal speed.
  EXPECT_LT(previous, initial - 100.0);
  EXPECT_FALSE(sim.truth(kId).landed);
}

TEST(Dynamics, WithoutDragTorqueFreeTumblingConservesEnergy) {
  Simulation sim = single_uav();
  UavState s = hovering_at(sim.vehicle(), {0.0, 0.0, 200.0});
  std::fill(s.rotor_speeds.begin(), s.rotor_speeds.end(), 0.0);
  s.velocity = {1.0, 2.0, 0.0};
  s.angular_velocity_body = {3.0, -1.0, 2.0};
  ASSERT_TRUE(sim.set_state(kId, s));
  const double initial = mechanical_energy(sim.truth(kId), sim.vehicle());
  for (int k = 0; k < 200; ++k) sim.step();
  EXPECT_NEAR(mechanical_energy(sim.truth(kId), sim.vehicle()), initial, 1e-8 * std::abs(initial));
}

// 400 Hz control ticks put tau_up = 12.5 ms at exactly 5 ticks.
SimulationParams fast_ticks() {
  SimulationParams p;
  p.control_rate_hz = 400.0;
  p.physics_rate_hz = 2000.0;
  return p;
}

TEST(Dynamics, RotorSpeedStepFollowsTheMotorTimeConstants) {
  Simulation sim = single_uav(fast_ticks());
  const VehicleParams& v = sim.vehicle();
  UavState s = hovering_at(v, {0.0, 0.0, 100.0});
  std::fill(s.rotor_speeds.begin(), s.rotor_speeds.end(), 0.0);
  ASSERT_TRUE(sim.set_state(kId, s));
  const double target = 600.0;
  const std::vector<double> up(4, target);
  const int tau_ticks = static_cast<int>(std::lround(v.time_constant_up_s / sim.control_dt()));
  ASSERT_EQ(tau_ticks, 5);
  for (int k = 1; k <= 20; ++k) {
    sim.set_rotor_speed_command(kId, up);
    sim.step();
    const double expected = target * (1.0 - std::exp(-sim.time() / v.time_constant_up_s));
    ASSERT_NEAR(sim.truth(kId).rotor_speeds[0], expected, 1e-6 * target) << "tick " << k;
    if (k == tau_ticks) {
      EXPECT_NEAR(sim.truth(kId).rotor_speeds[2] / target, 1.0 - std::exp(-1.0), 1e-6);
    }
  }
  // Spin-down uses the slower time constant.
  const double start_speed = sim.truth(kId).rotor_speeds[0];
  const double t0 = sim.time();
  const std::vector<double> off(4, 0.0);
  for (int k = 1; k <= 10; ++k) {
    sim.set_rotor_speed_command(kId, off);
    sim.step();
    const double expected = start_speed * std::exp(-(sim.time() - t0) / v.time_constant_down_s);
    ASSERT_NEAR(sim.truth(kId).rotor_speeds[1], expected, 1e-6 * target);
  }
  EXPECT_NEAR(sim.truth(kId).rotor_speeds[1] / start_speed, std::exp(-1.0), 1e-6);
}

TEST(Dynamics, BodyRateStepResponseFollowsTheMotorLag) {
  Simulation sim = single_uav(fast_ticks());
  const VehicleParams& v = sim.vehicle();
  const double hover = v.hover_rotor_speed_rad_s();
  ASSERT_TRUE(sim.set_state(kId, hovering_at(v, {0.0, 0.0, 100.0})));
  // Left rotor (index 1) up, right rotor (index 3) down: a pure roll torque
  // step once the motors settle.
  const double delta = 5.0;
  const std::vector<double> command = {hover, hover + delta, hover, hover - delta};
  // Reference: roll rate = integral of L k (w1^2 - w3^2) / I_xx with the
  // analytic first-order motor responses, by Simpson's rule.
  auto roll_torque = [&](double t) {
    const double w1 = hover + delta * (1.0 - std::exp(-t / v.time_constant_up_s));
    const double w3 = hover - delta * (1.0 - std::exp(-t / v.time_constant_down_s));
    return 0.17 * v.motor_constant_n_s2 * (w1 * w1 - w3 * w3);
  };
  auto reference_rate = [&](double t) {
    const int n = 2000;
    const double h = t / n;
    double sum = roll_torque(0.0) + roll_torque(t);
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * roll_torque(i * h);
    return sum * h / 3.0 / v.inertia_diag_kg_m2.x();
  };
  const double settled_torque = 0.17 * v.motor_constant_n_s2 * 4.0 * hover * delta;
  for (int k = 1; k <= 40; ++k) {
    sim.set_rotor_speed_command(kId, command);
    sim.step();
    const double t = sim.time();
    const double p = sim.truth(kId).angular_velocity_body.x();
    ASSERT_NEAR(p, reference_rate(t), 2e-3 * std::abs(reference_rate(t)) + 1e-9) << "t=" << t;
    if (k == 5) {
      // At tau_up the lag is visible: well below an instantaneous torque step.
      EXPECT_LT(p, 0.7 * settled_torque * t / v.inertia_diag_kg_m2.x());
    }
  }
  EXPECT_GT(sim.truth(kId).angular_velocity_body.x(), 0.0);
}

TEST(Dynamics, LandedUavTakesOffWhenThrustExceedsWeight) {
  Simulation sim = single_uav({}, {}, {0.0, 0.0, 0.0});
  EXPECT_TRUE(sim.truth(kId).landed);
  EXPECT_NEAR(sim.truth(kId).position.z(), sim.vehicle().landed_height_m, 1e-12);
  std::vector<double> climb = hover_command(sim.vehicle());
  for (double& w : climb) w *= 1.1;
  for (int k = 0; k < 100; ++k) {
    sim.set_rotor_speed_command(kId, climb);
    sim.step();
  }
  EXPECT_FALSE(sim.truth(kId).landed);
  // (1.1^2 - 1) g = 2.06 m/s^2 for most of a second.
  EXPECT_GT(sim.truth(kId).position.z(), 0.5);
}

TEST(Dynamics, CommandsAreValidated) {
  Simulation sim = single_uav();
  EXPECT_FALSE(sim.set_rotor_speed_command(99, std::vector<double>(4, 100.0)));
  EXPECT_FALSE(sim.set_rotor_speed_command(kId, std::vector<double>(3, 100.0)));
  const std::vector<double> not_finite = {100.0, NAN, 100.0, 100.0};
  EXPECT_FALSE(sim.set_rotor_speed_command(kId, not_finite));
  EXPECT_TRUE(sim.set_rotor_speed_command(kId, std::vector<double>(4, 100.0)));
  EXPECT_THROW(sim.truth(99), std::out_of_range);
  SimulationParams bad;
  bad.physics_rate_hz = 450.0;
  EXPECT_THROW(single_uav(bad), ConfigError);
  bad.physics_rate_hz = 1050.0;
  EXPECT_THROW(single_uav(bad), ConfigError);
  EXPECT_THROW(Simulation({}, empty_world(), {}, {{1, {0, 0, 0}, 0}, {1, {5, 0, 0}, 0}}),
               ConfigError);
  VehicleParams nine_rotors;
  nine_rotors.rotors.clear();
  for (int i = 0; i < 9; ++i) nine_rotors.rotors.push_back({0.7 * i, 0.2, i % 2 ? 1 : -1});
  ASSERT_NO_THROW(nine_rotors.validate());
  EXPECT_THROW(Simulation({}, empty_world(), nine_rotors, {{1, {0, 0, 0}, 0}}), ConfigError);
}

// Same seed and inputs: bit-identical; another seed: different noise.
TEST(Dynamics, RunsAreDeterministicWithNoiseAndGusts) {
  SimulationParams p;
  p.seed = 42;
  p.gusts.enabled = true;
  p.state_noise.enabled = true;
  p.camera.noise_enabled = true;
  auto run = [&](unsigned seed) {
    SimulationParams q = p;
    q.seed = seed;
    Simulation sim(q, empty_world(), {}, {{1, {0, 0, 5}, 0.0}, {2, {3, 0, 5}, 1.0}});
    for (uint16_t id : sim.uav_ids())
      sim.set_state(id, hovering_at(sim.vehicle(), sim.truth(id).position));
    std::vector<double> trace;
    for (int k = 0; k < 60; ++k) {
      for (uint16_t id : sim.uav_ids()) {
        sim.set_rotor_speed_command(id, hover_command(sim.vehicle()));
        const UavState m = sim.measured(id);
        trace.insert(trace.end(), m.position.data(), m.position.data() + 3);
        if (sim.depth_due(id)) {
          const DepthImage f = sim.render_depth(id);
          for (std::size_t i = 0; i < f.depth_mm.size(); i += 97) trace.push_back(f.depth_mm[i]);
        }
      }
      sim.step();
      for (uint16_t id : sim.uav_ids()) {
        const UavState& t = sim.truth(id);
        trace.insert(trace.end(), t.position.data(), t.position.data() + 3);
        trace.insert(trace.end(), t.orientation.coeffs().data(), t.orientation.coeffs().data() + 4);
      }
    }
    return trace;
  };
  const std::vector<double> a = run(42);
  const std::vector<double> b = run(42);
  const std::vector<double> c = run(43);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b);
  ASSERT_EQ(a.size(), c.size());
  EXPECT_FALSE(a == c);
}

TEST(Dynamics, GustsPushAHoveringUav) {
  SimulationParams p;
  p.gusts.enabled = true;
  p.gusts.mean_wind_m_s = {3.0, 0.0, 0.0};
  p.gusts.gust_std_m_s = 0.0;
  Simulation sim = single_uav(p);
  ASSERT_TRUE(sim.set_state(kId, hovering_at(sim.vehicle(), {0, 0, 10})));
  for (int k = 0; k < 100; ++k) {
    sim.set_rotor_speed_command(kId, hover_command(sim.vehicle()));
    sim.step();
  }
  // Rotor drag on the air-relative velocity pushes it downwind.
  EXPECT_GT(sim.truth(kId).velocity.x(), 0.1);
}

}  // namespace
}  // namespace swarm::simworld
