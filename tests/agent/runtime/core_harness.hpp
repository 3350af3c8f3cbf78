// Builds AgentCore inputs for the tick tests: own states, clock ticks,
// peer plans, depth frames and a two-UAV mission, and drives ticks.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <utility>
#include <vector>

#include "swarm/runtime/agent_core.hpp"
#include "swarm/testing/missions.hpp"

namespace swarm::agent::test {

constexpr double kDt = 0.01;  // s, the control period
// s (wall), how long a test waits for the mission preparation thread.
constexpr double kPreparationTimeoutS = 60.0;

using LiveList = std::vector<std::pair<uint16_t, uint32_t>>;

// Planner and take-off checks as in the scenarios, local planning off so
// that a tick costs only the controller.
inline AgentParams core_params() {
  AgentParams p;
  p.flight_manager.local_planning = false;
  return p;
}

inline OwnState state_at(uint64_t tick, const Eigen::Vector3d& position = {0, 0, 0.08},
                         uint32_t depth_seq = 0) {
  OwnState s;
  s.tick = tick;
  s.stamp = static_cast<double>(tick) * kDt;
  s.position = position;
  s.depth_seq = depth_seq;
  s.landed = position.z() < 0.1;
  return s;
}

inline ClockTick clock_at(uint64_t tick, LiveList live, bool lockstep = true) {
  return {tick, static_cast<double>(tick) * kDt, kDt, lockstep, std::move(live)};
}

// A straight flight from `from` at `velocity`, starting at t0.
inline bspline::UniformBSpline line(double t0, const Eigen::Vector3d& from,
                                    const Eigen::Vector3d& velocity) {
  constexpr int kDegree = 3;
  constexpr int kPoints = 12;
  constexpr double kKnot = 0.5;  // s
  Eigen::Matrix3Xd points(3, kPoints);
  // Evenly spaced control points: the cubic passes the second one at t0.
  for (int i = 0; i < kPoints; ++i) points.col(i) = from + velocity * (kKnot * (i - 1));
  return bspline::UniformBSpline(kDegree, t0, kKnot, points);
}

// A valid frame looking along +x from `camera`, every pixel 3 m deep.
inline perception::DepthImage frame_at(double stamp, const Eigen::Vector3d& camera) {
  perception::DepthImage img;
  img.stamp_s = stamp;
  img.width = 8;
  img.height = 6;
  img.fx = img.fy = 4.0;
  img.cx = 3.5;
  img.cy = 2.5;
  img.camera_position = camera;
  img.camera_orientation = perception::optical_to_body_forward();
  img.depth_mm.assign(static_cast<std::size_t>(img.width * img.height), 3000);
  return img;
}

// UAV 1 central at home, UAV 2 beside it; a short square route.
inline MissionPlan two_uav_mission() { return swarm::testing::two_uav_square_mission(); }

// Drives one core through ticks with an increasing wall time.
class CoreDriver {
 public:
  explicit CoreDriver(uint16_t id = 1, AgentParams params = core_params(), bool lockstep = true)
      : core(id, vehicle::VehicleParams{}, std::move(params), lockstep) {
    // Present from tick 0: not a late joiner (AgentCore::note_first_state).
    core.accept_state(state_at(0), wall);
  }

  // The mission, until it is installed.
  void take_mission(const MissionPlan& plan) {
    core.accept_mission(plan);
    const auto began = std::chrono::steady_clock::now();
    while (core.state() != MissionState::kMissionReceived) {
      core.poll_mission_preparation(wall);
      const double waited =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
      ASSERT_LT(waited, kPreparationTimeoutS) << "mission preparation did not finish";
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }

  // Tick k on its own state; fails the test if the tick is not ready.
  TickOutputs tick(uint64_t k, LiveList live, const Eigen::Vector3d& position = {0, 0, 0.08},
                   bool lockstep = true) {
    wall += kDt;
    core.accept_state(state_at(k, position), wall);
    core.accept_clock(clock_at(k, std::move(live), lockstep), wall);
    EXPECT_TRUE(core.tick_ready(wall)) << "tick " << k;
    return core.step(wall);
  }

  AgentCore core;
  double wall = 0.0;  // s
};

}  // namespace swarm::agent::test
