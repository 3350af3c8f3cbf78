// Collision detection, ground contact, crash policy and failsafe landing.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_helpers.hpp"
#include "swarm/simworld/truth_records.hpp"
#include "swarm/truthlog/truth_log.hpp"

namespace swarm::simworld {
namespace {

using Kind = SimEvent::Kind;
using test::count_kind;
using test::hover_command;
using test::hovering_at;

// Moves the UAVs kinematically along straight lines (a scripted
// trajectory), one physics-checked tick at a time; returns all events but
// the spawn events.
struct Script {
  uint16_t id;
  Eigen::Vector3d start;
  Eigen::Vector3d velocity;
};

std::vector<SimEvent> fly_scripted(Simulation& sim, const std::vector<Script>& scripts,
                                   double duration) {
  std::vector<SimEvent> all;
  const int ticks = static_cast<int>(std::lround(duration / sim.control_dt()));
  for (int k = 0; k < ticks; ++k) {
    for (const Script& s : scripts) {
      UavState state = hovering_at(sim.vehicle(), s.start + sim.time() * s.velocity);
      state.velocity = s.velocity;
      state.crashed = sim.truth(s.id).crashed;
      sim.set_state(s.id, state);
      sim.set_rotor_speed_command(s.id, hover_command(sim.vehicle()));
    }
    for (const SimEvent& e : sim.step()) {
      if (e.kind != Kind::kSpawned) all.push_back(e);
    }
  }
  return all;
}

world::WorldSpec one_cylinder_world() {
  world::WorldSpec w = test::empty_world();
  w.cylinders.push_back({5.0, 0.0, 0.5, 0.0, 8.0});
  w.cylinders.push_back({5.0, 6.0, 0.5, 0.0, 8.0});  // never touched
  return w;
}

TEST(Collisions, FlyingThroughACylinderGivesExactlyOneEvent) {
  Simulation sim({}, one_cylinder_world(), {}, {{3, {0, 0, 2}, 0.0}});
  // 1 m/s straight through the trunk and out the other side.
  const auto events = fly_scripted(sim, {{3, {0.0, 0.1, 2.0}, {1.0, 0.0, 0.0}}}, 10.0);
  ASSERT_EQ(events.size(), 1u);
  const SimEvent& e = events.front();
  EXPECT_EQ(e.kind, Kind::kCollisionObstacle);
  EXPECT_EQ(e.uav_id, 3);
  EXPECT_EQ(e.obstacle_index, 0);
  // First contact when the centre is 0.3 m from the surface: at
  // x = 5 - sqrt(0.8^2 - 0.1^2) = 4.2063, within one physics step (1 mm).
  EXPECT_NEAR(e.position.x(), 5.0 - std::sqrt(0.64 - 0.01), 1.5e-3);
  EXPECT_EQ(sim.collision_count(), 1);
  EXPECT_FALSE(sim.truth(3).crashed);
}

TEST(Collisions, JitterAtTheThresholdIsOneEpisodeUntilClearlyApart) {
  Simulation sim({}, one_cylinder_world(), {}, {{3, {0, 0, 2}, 0.0}});
  std::vector<SimEvent> events;
  // Axis distance for a centre exactly at the contact radius: 0.5 + 0.3 m.
  auto hold_at = [&](double axis_distance) {
    UavState s = hovering_at(sim.vehicle(), {5.0 - axis_distance, 0.0, 2.0});
    sim.set_state(3, s);
    sim.set_rotor_speed_command(3, hover_command(sim.vehicle()));
    for (const SimEvent& e : sim.step()) {
      if (e.kind != Kind::kSpawned) events.push_back(e);
    }
  };
  // 5 mm in and out of contact, tick after tick: one episode (the release
  // margin is 2 cm).
  for (int k = 0; k < 50; ++k) hold_at(k % 2 ? 0.795 : 0.805);
  EXPECT_EQ(events.size(), 1u);
  // Clearly apart, then back in: a second episode.
  hold_at(0.9);
  hold_at(0.79);
  ASSERT_EQ(events.size(), 2u);
  for (const SimEvent& e : events) {
    EXPECT_EQ(e.kind, Kind::kCollisionObstacle);
    EXPECT_EQ(e.obstacle_index, 0);
  }
}

TEST(Collisions, TwoUavsMeetingGiveExactlyOneEventWithBothIds) {
  Simulation sim({}, test::empty_world(), {}, {{4, {0, 0, 3}, 0.0}, {2, {10, 0, 3}, 0.0}});
  const auto events = fly_scripted(
      sim, {{4, {0.0, 0.0, 3.0}, {1.0, 0.0, 0.0}}, {2, {10.0, 0.2, 3.0}, {-1.0, 0.0, 0.0}}}, 10.0);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, Kind::kCollisionUav);
  EXPECT_EQ(events[0].uav_id, 2);  // lower id first
  EXPECT_EQ(events[0].other_uav_id, 4);
  EXPECT_EQ(events[0].obstacle_index, -1);
  // Centre distance 0.6 m: x gap sqrt(0.36 - 0.04) at t = (10 - 0.566) / 2.
  EXPECT_NEAR(events[0].time, (10.0 - std::sqrt(0.32)) / 2.0, 1.5e-3);
}

TEST(Collisions, FallingIntoTheGroundGivesExactlyOneEvent) {
  Simulation sim({}, test::empty_world(), {}, {{5, {0, 0, 6}, 0.0}});
  std::vector<SimEvent> events;
  for (int k = 0; k < 400; ++k) {  // 4 s: falls 6 m in 1.1 s, then lies there
    for (const SimEvent& e : sim.step()) {
      if (e.kind != Kind::kSpawned) events.push_back(e);
    }
  }
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, Kind::kCollisionGround);
  EXPECT_EQ(events[0].uav_id, 5);
  const double fall = 6.0 - sim.vehicle().landed_height_m;
  EXPECT_NEAR(events[0].time, std::sqrt(2.0 * fall / vehicle::kGravity_m_s2), 1.5e-3);
  EXPECT_TRUE(sim.truth(5).landed);
  EXPECT_NEAR(sim.truth(5).position.z(), sim.vehicle().landed_height_m, 1e-12);  // no tunnelling
  EXPECT_EQ(sim.truth(5).velocity.norm(), 0.0);
}

TEST(Collisions, CrashPolicyStopsTheMotorsAndTheBodyFallsAndStays) {
  SimulationParams p;
  p.collisions.policy = CollisionPolicy::kCrash;
  Simulation sim(p, one_cylinder_world(), {}, {{1, {0, 0, 2}, 0.0}, {2, {5, 3, 0}, 0.0}});
  ASSERT_TRUE(sim.set_state(1, [&] {
    UavState s = hovering_at(sim.vehicle(), {4.0, 0.0, 2.0});
    s.velocity = {1.0, 0.0, 0.0};
    return s;
  }()));
  std::vector<SimEvent> events;
  for (int k = 0; k < 300; ++k) {
    sim.set_rotor_speed_command(1, hover_command(sim.vehicle()));
    for (const SimEvent& e : sim.step()) {
      if (e.kind != Kind::kSpawned) events.push_back(e);
    }
  }
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, Kind::kCollisionObstacle);
  EXPECT_EQ(events[1].kind, Kind::kCrashed);
  EXPECT_EQ(events[1].uav_id, 1);
  const UavState& t = sim.truth(1);
  EXPECT_TRUE(t.crashed);
  EXPECT_TRUE(t.landed);
  EXPECT_LT(*std::max_element(t.rotor_speeds.begin(), t.rotor_speeds.end()), 1.0);
}

TEST(Collisions, DeclaredFailedUavDescendsAndLandsGently) {
  Simulation sim({}, test::empty_world(), {}, {{9, {0, 0, 3}, 0.7}});
  UavState start = hovering_at(sim.vehicle(), {0.0, 0.0, 3.0});
  start.orientation = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ());
  start.velocity = {1.0, -0.5, 0.0};  // drifting when the agent dies
  ASSERT_TRUE(sim.set_state(9, start));
  sim.declare_failed(9);
  std::vector<SimEvent> events;
  double landed_at = -1.0;
  for (int k = 0; k < 1500 && landed_at < 0.0; ++k) {
    // The dead agent's last command is ignored.
    sim.set_rotor_speed_command(9, std::vector<double>(4, 800.0));
    for (const SimEvent& e : sim.step()) {
      if (e.kind != Kind::kSpawned) events.push_back(e);
      if (e.kind == Kind::kLanded) landed_at = e.time;
    }
  }
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, Kind::kFailed);
  EXPECT_EQ(events[1].kind, Kind::kLanded);
  // About (3 - 0.07) m at 0.5 m/s, plus braking.
  EXPECT_GT(landed_at, 4.0);
  EXPECT_LT(landed_at, 9.0);
  for (int k = 0; k < 100; ++k) sim.step();
  const UavState& t = sim.truth(9);
  EXPECT_TRUE(t.landed);
  EXPECT_TRUE(t.failsafe);
  EXPECT_FALSE(t.crashed);
  EXPECT_LT(*std::max_element(t.rotor_speeds.begin(), t.rotor_speeds.end()), 1.0);
  // It held its heading and braked its drift.
  const Eigen::Matrix3d r = t.orientation.toRotationMatrix();
  EXPECT_NEAR(std::atan2(r(1, 0), r(0, 0)), 0.7, 0.05);
  EXPECT_LT(t.position.head<2>().norm(), 2.0);
}

TEST(Collisions, FailedUavIsHandedBackOnlyOnceLandedAndAsItLies) {
  Simulation sim({}, test::empty_world(), {}, {{9, {0, 0, 3}, 0.0}});
  UavState start = hovering_at(sim.vehicle(), {0.0, 0.0, 3.0});
  start.velocity = {1.0, 0.0, 0.0};
  ASSERT_TRUE(sim.set_state(9, start));
  EXPECT_FALSE(sim.readmit(9));  // not failed
  sim.declare_failed(9);
  sim.step();
  EXPECT_FALSE(sim.readmit(9));  // failed but still in the air
  EXPECT_TRUE(sim.truth(9).failsafe);
  for (int k = 0; k < 1500 && !sim.truth(9).landed; ++k) sim.step();
  ASSERT_TRUE(sim.truth(9).landed);
  const Eigen::Vector3d lies = sim.truth(9).position;
  EXPECT_FALSE(sim.readmit(7));  // unknown id
  ASSERT_TRUE(sim.readmit(9));
  EXPECT_FALSE(sim.truth(9).failsafe);
  EXPECT_FALSE(sim.readmit(9));  // already handed back
  // No command yet: it stays where the failsafe put it.
  for (int k = 0; k < 50; ++k) sim.step();
  EXPECT_TRUE(sim.truth(9).landed);
  EXPECT_LT((sim.truth(9).position - lies).norm(), 1e-9);
  // The agent's commands count again: full thrust lifts it.
  for (int k = 0; k < 100; ++k) {
    sim.set_rotor_speed_command(9, std::vector<double>(4, sim.vehicle().max_rotor_speed_rad_s));
    sim.step();
  }
  EXPECT_FALSE(sim.truth(9).landed);
  EXPECT_GT(sim.truth(9).position.z(), lies.z() + 0.1);
}

TEST(Collisions, SpawnEventsComeWithTheFirstStep) {
  Simulation sim({}, test::empty_world(), {}, {{2, {0, 0, 0}, 0.0}, {1, {3, 0, 0}, 0.0}});
  const auto first = sim.step();
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[0].kind, Kind::kSpawned);
  EXPECT_EQ(first[0].uav_id, 1);
  EXPECT_EQ(first[1].uav_id, 2);
  EXPECT_TRUE(sim.step().empty());
  EXPECT_EQ(sim.uav_ids(), (std::vector<uint16_t>{1, 2}));
}

TEST(Collisions, MeasuredEqualsTruthWithoutNoiseAndScattersWithIt) {
  SimulationParams p;
  Simulation quiet(p, test::empty_world(), {}, {{1, {0, 0, 0}, 0.0}});
  EXPECT_EQ(quiet.measured(1).position, quiet.truth(1).position);
  p.state_noise.enabled = true;
  Simulation noisy(p, test::empty_world(), {}, {{1, {0, 0, 0}, 0.0}});
  double sum_sq = 0.0;
  const int n = 4000;
  for (int i = 0; i < n; ++i)
    sum_sq += (noisy.measured(1).position - noisy.truth(1).position).squaredNorm();
  // Three axes of 0.02 m white noise.
  EXPECT_NEAR(std::sqrt(sum_sq / (3 * n)), p.state_noise.position_std_m,
              0.1 * p.state_noise.position_std_m);
}

}  // namespace
}  // namespace swarm::simworld

namespace swarm::simworld {
namespace {

TEST(TruthRecords, SimulationEventsAndStatesRoundTripThroughTheTruthLog) {
  Simulation sim({}, test::empty_world(), {}, {{5, {0, 0, 6}, 0.0}, {6, {3, 0, 0}, 0.0}});
  const std::string dir = ::testing::TempDir() + "simworld_truth_records";
  std::vector<SimEvent> events;
  {
    truthlog::TruthLogWriter log(dir);
    for (int k = 0; k < 200; ++k) {
      for (const SimEvent& e : sim.step()) {
        events.push_back(e);
        ASSERT_TRUE(log.write_event(to_event_record(e)));
      }
      for (uint16_t id : sim.uav_ids())
        ASSERT_TRUE(log.write_state(to_state_record(id, sim.truth(id))));
    }
  }
  const truthlog::TruthLog read = truthlog::read_truth_log(dir);
  ASSERT_EQ(read.events.size(), events.size());
  ASSERT_EQ(read.events.size(), 3u);  // two spawns, one ground collision
  EXPECT_EQ(read.events[0].kind, "spawned");
  EXPECT_EQ(read.events[2].kind, "collision_ground");
  EXPECT_EQ(read.events[2].uav_id, 5);
  EXPECT_EQ(read.events[2].other_uav_id, -1);
  EXPECT_EQ(read.events[2].time, events[2].time);
  ASSERT_EQ(read.states.size(), 400u);
  EXPECT_EQ(read.states.back().position, sim.truth(6).position);
  EXPECT_TRUE(read.states.back().landed);
}

TEST(SimulationParams, LoadsEverySectionAndRejectsTypos) {
  SimulationParams p;
  p.load(ConfigNode::from_string(
      "control_rate_hz: 50\nphysics_rate_hz: 1000\nseed: 9\n"
      "camera: {width_px: 80, height_px: 60, pitch_rad: 0.2, noise_enabled: true}\n"
      "state_noise: {enabled: true, position_std_m: 0.1}\n"
      "gusts: {enabled: true, mean_wind_m_s: [1, 0, 0]}\n"
      "collisions: {policy: crash}\n"
      "failsafe: {descent_speed_m_s: 0.8}\n",
      "sim.yaml"));
  EXPECT_NO_THROW(p.validate());
  EXPECT_EQ(p.substeps_per_tick(), 20);
  EXPECT_EQ(p.seed, 9u);
  EXPECT_EQ(p.camera.width_px, 80);
  EXPECT_EQ(p.collisions.policy, CollisionPolicy::kCrash);
  EXPECT_EQ(p.gusts.mean_wind_m_s.x(), 1.0);
  EXPECT_EQ(p.failsafe.descent_speed_m_s, 0.8);
  SimulationParams q;
  EXPECT_THROW(q.load(ConfigNode::from_string("camera: {widht_px: 80}\n", "sim.yaml")),
               ConfigError);
  EXPECT_THROW(q.load(ConfigNode::from_string("collisions: {policy: bounce}\n", "sim.yaml")),
               ConfigError);
  EXPECT_THROW(q.load(ConfigNode::from_string("physics_rate_hz: 200\n", "sim.yaml")), ConfigError);
  SimulationParams range;
  range.camera.min_range_m = 12.0;
  EXPECT_THROW(range.validate(), ConfigError);
}

}  // namespace
}  // namespace swarm::simworld
