// The one table of simworld's event names: the truth log, the ground
// station's report and the monitor all use these exact strings, so they
// are pinned here, and name -> kind -> name is the identity.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "swarm/common/sim_event.hpp"

namespace swarm {
namespace {

std::vector<std::pair<SimEventKind, std::string>> vocabulary() {
  return {{SimEventKind::kCollisionObstacle, "collision_obstacle"},
          {SimEventKind::kCollisionUav, "collision_uav"},
          {SimEventKind::kCollisionGround, "collision_ground"},
          {SimEventKind::kSpawned, "spawned"},
          {SimEventKind::kLanded, "landed"},
          {SimEventKind::kFailed, "failed"},
          {SimEventKind::kCrashed, "crashed"},
          {SimEventKind::kSimEnd, "sim_end"}};
}

TEST(SimEventNames, EveryKindHasItsTruthLogName) {
  for (const auto& [kind, name] : vocabulary()) {
    EXPECT_EQ(event_name(kind), name);
    ASSERT_TRUE(sim_event_kind(name).has_value()) << name;
    EXPECT_EQ(*sim_event_kind(name), kind) << name;
  }
}

TEST(SimEventNames, UnknownNamesAndValuesAreRejected) {
  EXPECT_FALSE(sim_event_kind("collision").has_value());
  EXPECT_FALSE(sim_event_kind("FAILED").has_value());
  EXPECT_FALSE(sim_event_kind("").has_value());
  EXPECT_STREQ(event_name(static_cast<SimEventKind>(99)), "unknown");
}

TEST(SimEventNames, CollisionsAreTheThreeCollisionKinds) {
  for (const auto& [kind, name] : vocabulary()) {
    EXPECT_EQ(is_collision(kind), name.rfind("collision_", 0) == 0) << name;
  }
}

}  // namespace
}  // namespace swarm
