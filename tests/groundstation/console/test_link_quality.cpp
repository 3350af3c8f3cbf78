// A UAV's heartbeat loss from the gaps in their sequence numbers, over a
// sliding window; and the same in the console's JSON state.
#include <gtest/gtest.h>

#include "swarm/common/config.hpp"
#include "swarm/console/console_model.hpp"
#include "swarm/console/link_quality.hpp"

namespace swarm::console {
namespace {

// Heartbeats 5 per second: seq k at time 0.2 k.
constexpr double kPeriodS = 0.2;

TEST(LinkQuality, NoLossWithoutGaps) {
  LinkQuality q(10.0);
  for (uint32_t k = 1; k <= 20; ++k) q.on_heartbeat(k, kPeriodS * k);
  const LinkSummary s = q.summary(kPeriodS * 20);
  ASSERT_TRUE(s.loss.has_value());
  EXPECT_EQ(*s.loss, 0.0);
  EXPECT_EQ(s.received_in_window, 20u);
  EXPECT_EQ(s.missed_total, 0u);
}

TEST(LinkQuality, GapsCountAsLost) {
  // 1..20 with 5, 6 and 12 missing: 17 received, 3 lost of 20 sent.
  LinkQuality q(10.0);
  for (uint32_t k = 1; k <= 20; ++k) {
    if (k == 5 || k == 6 || k == 12) continue;
    q.on_heartbeat(k, kPeriodS * k);
  }
  const LinkSummary s = q.summary(kPeriodS * 20);
  ASSERT_TRUE(s.loss.has_value());
  EXPECT_DOUBLE_EQ(*s.loss, 3.0 / 20.0);
  EXPECT_EQ(s.received_in_window, 17u);
  EXPECT_EQ(s.missed_in_window, 3u);
  EXPECT_EQ(s.missed_total, 3u);
}

TEST(LinkQuality, OldGapsLeaveTheWindow) {
  // A burst lost early (seqs 3-9), then 60 heartbeats without a gap: after
  // the 2 s window has passed the burst the loss is 0 again; the total
  // keeps it.
  LinkQuality q(2.0);
  q.on_heartbeat(1, 0.2);
  q.on_heartbeat(2, 0.4);
  q.on_heartbeat(10, 2.0);
  const LinkSummary early = q.summary(2.0);  // 1, 2 and 10 received, 3-9 lost
  ASSERT_TRUE(early.loss.has_value());
  EXPECT_DOUBLE_EQ(*early.loss, 7.0 / 10.0);
  for (uint32_t k = 11; k <= 70; ++k) q.on_heartbeat(k, kPeriodS * k);
  const LinkSummary s = q.summary(kPeriodS * 70);
  ASSERT_TRUE(s.loss.has_value());
  EXPECT_EQ(*s.loss, 0.0);
  EXPECT_EQ(s.missed_total, 7u);
  // Heartbeats 61..70 lie in (12 s, 14 s]: 10 of them.
  EXPECT_EQ(s.received_in_window, 10u);
}

TEST(LinkQuality, NothingInTheWindowIsUnknown) {
  LinkQuality q(2.0);
  EXPECT_FALSE(q.summary(0.0).loss.has_value());
  q.on_heartbeat(1, 1.0);
  EXPECT_TRUE(q.summary(2.9).loss.has_value());
  EXPECT_FALSE(q.summary(3.0).loss.has_value()) << "the heartbeat at 1 s left a 2 s window";
}

TEST(LinkQuality, RestartAndRepeatAreNotLosses) {
  LinkQuality q(10.0);
  q.on_heartbeat(40, 0.2);
  q.on_heartbeat(41, 0.4);
  q.on_heartbeat(41, 0.5);  // the same sample again
  q.on_heartbeat(1, 0.6);   // the agent restarted
  q.on_heartbeat(2, 0.8);
  const LinkSummary s = q.summary(1.0);
  EXPECT_EQ(s.restarts, 1u);
  EXPECT_EQ(s.missed_total, 0u);
  EXPECT_EQ(s.received_in_window, 4u);
  EXPECT_EQ(*s.loss, 0.0);
}

TEST(LinkQuality, WindowMustBePositive) { EXPECT_THROW(LinkQuality(0.0), ConfigError); }

monitor::HeartbeatInput heartbeat(uint16_t id, uint32_t seq) {
  monitor::HeartbeatInput hb;
  hb.uav_id = id;
  hb.seq = seq;
  hb.state = "EXECUTING";
  hb.mission_id = 7;
  return hb;
}

TEST(ConsoleModelLink, UavJsonCarriesTheLink) {
  ConsoleParams params;
  params.link_window_s = 4.0;
  ConsoleModel model(params);
  // UAV 1 loses every fourth heartbeat, UAV 2 none; 5 per second for 10 s.
  for (uint32_t k = 1; k <= 50; ++k) {
    if (k % 4 != 0) model.on_heartbeat(heartbeat(1, k), kPeriodS * k);
    model.on_heartbeat(heartbeat(2, k), kPeriodS * k);
  }
  monitor::Snapshot snap;
  snap.monitor_time_s = 10.0;
  for (uint16_t id : {1, 2}) {
    monitor::UavSnapshot u;
    u.id = id;
    u.status = monitor::UavStatus::kLive;
    u.heartbeat_rate_hz = id == 1 ? 3.75 : 5.0;
    u.liveliness_alive = true;
    u.deadline_missed = id == 1 ? 2 : 0;
    snap.uavs.push_back(u);
  }
  const ConsoleModel::Rendered r = model.update(snap, std::nullopt, monitor::MissionProgress(1.0));
  for (const nlohmann::json* state : {&r.full, &r.delta}) {
    const nlohmann::json& u1 = (*state)["uavs"][0]["link"];
    const nlohmann::json& u2 = (*state)["uavs"][1]["link"];
    // The window (6 s, 10 s] holds seqs 31..50: 15 of UAV 1's, 5 lost.
    EXPECT_EQ(u1["heartbeats_received"], 15);
    EXPECT_EQ(u1["heartbeats_missed"], 5);
    EXPECT_NEAR(u1["heartbeat_loss"].get<double>(), 0.25, 1e-9);
    EXPECT_EQ(u1["heartbeats_missed_total"], 12);
    EXPECT_EQ(u1["deadline_missed"], 2);
    EXPECT_EQ(u1["heartbeat_rate_hz"], 3.75);
    EXPECT_EQ(u1["liveliness_alive"], true);
    EXPECT_EQ(u1["window_s"], 4.0);
    EXPECT_EQ(u2["heartbeat_loss"], 0.0);
    EXPECT_EQ(u2["heartbeats_received"], 20);
  }
}

TEST(ConsoleModelLink, NoHeartbeatNoLoss) {
  ConsoleModel model(ConsoleParams{});
  monitor::Snapshot snap;
  snap.monitor_time_s = 1.0;
  monitor::UavSnapshot u;
  u.id = 4;
  snap.uavs.push_back(u);
  const ConsoleModel::Rendered r = model.update(snap, std::nullopt, monitor::MissionProgress(1.0));
  EXPECT_TRUE(r.full["uavs"][0]["link"]["heartbeat_loss"].is_null());
  EXPECT_EQ(r.full["uavs"][0]["link"]["heartbeats_received"], 0);
}

}  // namespace
}  // namespace swarm::console
