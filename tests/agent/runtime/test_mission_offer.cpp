// How an agent answers a mission before take-off (AgentCore, no DDS): a
// mission that lists it as standing by puts it in STANDBY on the ground
// (motors off, EXECUTE ignored), and a mission it cannot fly is REJECTED
// with the reason in the heartbeat, so that the ground station learns it.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "core_harness.hpp"

namespace swarm::agent::test {
namespace {

constexpr uint32_t kMission = 9;  // two_uav_mission()

// Polls the preparation until a heartbeat reports `state` (bounded wait).
std::optional<Heartbeat> heartbeat_in(CoreDriver& d, MissionState state) {
  const auto began = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count() <
         kPreparationTimeoutS) {
    if (auto hb = d.core.poll_mission_preparation(d.wall); hb && hb->state == state) return hb;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return std::nullopt;
}

TEST(MissionOffer, StandbyAgentStaysOnTheGroundAndSaysWhy) {
  CoreDriver d(3);
  MissionPlan plan = two_uav_mission();
  plan.standby_ids = {3};
  d.core.accept_mission(plan);
  const auto hb = heartbeat_in(d, MissionState::kStandby);
  ASSERT_TRUE(hb);
  EXPECT_EQ(hb->mission_id, kMission);
  EXPECT_FALSE(hb->is_central);
  EXPECT_NE(hb->detail.find("not selected"), std::string::npos) << hb->detail;
  d.core.accept_command({kMission, MissionCommand::kExecute, 0.0, 1});
  for (uint64_t k = 1; k <= 20; ++k) {
    const TickOutputs out = d.tick(k, {{3, 0}});
    EXPECT_TRUE(std::all_of(out.rotor_speeds.begin(), out.rotor_speeds.end(),
                            [](double w) { return w == 0.0; }))
        << "tick " << k;
  }
  EXPECT_EQ(d.core.state(), MissionState::kStandby);
}

TEST(MissionOffer, MissionForOtherUavsOnlyIsIgnored) {
  CoreDriver d(3);
  d.core.accept_mission(two_uav_mission());
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(d.core.poll_mission_preparation(d.wall));
  EXPECT_EQ(d.core.state(), MissionState::kReady);
}

TEST(MissionOffer, UnflyableMissionIsRejectedWithTheReason) {
  CoreDriver d(1);
  MissionPlan plan = two_uav_mission();
  // 14 m away, after an 8 s take-off: service cannot start by 3 s.
  plan.waypoints[1].window_close = 3.0;
  d.core.accept_mission(plan);
  const auto hb = heartbeat_in(d, MissionState::kRejected);
  ASSERT_TRUE(hb) << "no REJECTED heartbeat";
  EXPECT_EQ(hb->mission_id, kMission);
  EXPECT_NE(hb->detail.find("cannot be flown"), std::string::npos) << hb->detail;
  EXPECT_LE(hb->detail.size(), Heartbeat::kMaxDetail);
  // The periodic heartbeat keeps saying it.
  d.wall += 1.0;
  const auto again = d.core.supervise(d.wall);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->state, MissionState::kRejected);
  EXPECT_EQ(again->detail, hb->detail);
}

}  // namespace
}  // namespace swarm::agent::test
