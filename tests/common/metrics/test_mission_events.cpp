// Collisions by kind and completion time from truth-log events.
#include <gtest/gtest.h>

#include "swarm/metrics/mission_events.hpp"
#include "swarm/metrics/statistics.hpp"

namespace swarm::metrics {
namespace {

truthlog::StateRecord state(double t, uint16_t id, bool landed) {
  truthlog::StateRecord s;
  s.time = t;
  s.uav_id = id;
  s.landed = landed;
  return s;
}

truthlog::EventRecord event(double t, const std::string& kind, uint16_t id) {
  truthlog::EventRecord e;
  e.time = t;
  e.kind = kind;
  e.uav_id = id;
  return e;
}

TEST(MissionEvents, CompletionIsTheLastLandingAfterFlight) {
  truthlog::TruthLog truth;
  for (uint16_t id : {1, 2}) {
    truth.states.push_back(state(0.0, id, true));
    truth.states.push_back(state(1.0, id, false));
    truth.states.push_back(state(60.0 + id, id, false));
    truth.states.push_back(state(70.0, id, true));
  }
  truth.events.push_back(event(0.0, "spawned", 1));
  truth.events.push_back(event(0.0, "spawned", 2));
  truth.events.push_back(event(61.5, "landed", 1));
  truth.events.push_back(event(62.5, "landed", 2));
  truth.events.push_back(event(30.0, "collision_obstacle", 1));
  truth.events.push_back(event(31.0, "collision_uav", 1));
  truth.events.push_back(event(32.0, "collision_obstacle", 2));
  const MissionEvents m = mission_events(truth);
  ASSERT_TRUE(m.completion_time_s.has_value());
  EXPECT_DOUBLE_EQ(*m.completion_time_s, 62.5);
  EXPECT_EQ(m.collisions_obstacle, 2);
  EXPECT_EQ(m.collisions_uav, 1);
  EXPECT_EQ(m.collisions(), 3);
  EXPECT_DOUBLE_EQ(m.sim_end_s, 70.0);
}

TEST(MissionEvents, NoCompletionWhileAUavIsAirborneOrFailed) {
  truthlog::TruthLog truth;
  truth.states.push_back(state(1.0, 1, false));
  truth.states.push_back(state(2.0, 1, true));
  truth.states.push_back(state(1.0, 2, false));
  truth.states.push_back(state(2.0, 2, false));
  truth.events.push_back(event(1.5, "landed", 1));
  EXPECT_FALSE(mission_events(truth).completion_time_s.has_value());
  // Landed, then took off again: the earlier landing does not count.
  truth.events.push_back(event(1.2, "landed", 2));
  EXPECT_FALSE(mission_events(truth).completion_time_s.has_value());
  truth.events.push_back(event(2.5, "landed", 2));
  EXPECT_TRUE(mission_events(truth).completion_time_s.has_value());
  truth.events.push_back(event(2.6, "failed", 2));
  const MissionEvents m = mission_events(truth);
  EXPECT_FALSE(m.completion_time_s.has_value());
  EXPECT_EQ(m.failed_uavs, 1);
}

TEST(Statistics, QuantilesMeanAndStddev) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);  // unsorted on purpose
  EXPECT_DOUBLE_EQ(median(v), 50.5);
  EXPECT_NEAR(quantile(v, 0.99), 1.0 + 0.99 * 99.0, 1e-12);  // 99.01
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 100.0);
  EXPECT_DOUBLE_EQ(mean({1.0, 2.0, 3.0, 6.0}), 3.0);
  // (4 + 1 + 0 + 9) / 3
  EXPECT_NEAR(sample_stddev({1.0, 2.0, 3.0, 6.0}), std::sqrt(14.0 / 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(sample_stddev({5.0}), 0.0);
  EXPECT_TRUE(std::isnan(median({})));
  EXPECT_TRUE(std::isnan(mean({})));
}

}  // namespace
}  // namespace swarm::metrics
