// TickWalls: the split of lockstep tick wall times against sums and
// nearest-rank quantiles computed by hand.
#include <gtest/gtest.h>

#include "swarm/simworld/tick_walls.hpp"

namespace swarm::simworld {
namespace {

TEST(TickWalls, SplitsTicksAndComputesNearestRankQuantiles) {
  TickWalls walls;
  // 100 light ticks of 1..100 us and 3 heavy ones of 10, 12, 14 ms.
  for (int i = 1; i <= 100; ++i) walls.add(false, 1e-6 * i);
  for (double ms : {10.0, 14.0, 12.0}) walls.add(true, 1e-3 * ms);

  const TickWallSummary light = walls.summary(false);
  EXPECT_EQ(light.ticks, 100u);
  EXPECT_NEAR(light.wall_s, 1e-6 * 5050, 1e-9);
  EXPECT_NEAR(light.mean_ms, 0.0505, 1e-6);
  EXPECT_NEAR(light.p50_ms, 0.050, 1e-6);  // the 50th of 100
  EXPECT_NEAR(light.p90_ms, 0.090, 1e-6);
  EXPECT_NEAR(light.p99_ms, 0.099, 1e-6);

  const TickWallSummary heavy = walls.summary(true);
  EXPECT_EQ(heavy.ticks, 3u);
  EXPECT_NEAR(heavy.mean_ms, 12.0, 1e-4);
  EXPECT_NEAR(heavy.p50_ms, 12.0, 1e-4);  // rank ceil(1.5) = 2 of 3
  EXPECT_NEAR(heavy.p90_ms, 14.0, 1e-4);
  EXPECT_NEAR(heavy.p99_ms, 14.0, 1e-4);

  // 3 of 103 ticks, 36 of 41.05 ms of wall time.
  const std::string line = walls.describe();
  EXPECT_NE(line.find("ticks with depth frames: 2.9 % of ticks, 87.7 % of the wall time"),
            std::string::npos)
      << line;
}

TEST(TickWalls, EmptyKindsReportZeros) {
  TickWalls walls;
  EXPECT_EQ(walls.summary(true).ticks, 0u);
  EXPECT_EQ(walls.summary(true).p99_ms, 0.0);
  EXPECT_EQ(walls.describe(), "no lockstep ticks");
  walls.add(false, 0.002);
  EXPECT_EQ(walls.summary(true).ticks, 0u);
  EXPECT_NEAR(walls.summary(false).p50_ms, 2.0, 1e-6);
  EXPECT_NE(walls.describe().find("without: 100.0 % of ticks"), std::string::npos);
}

}  // namespace
}  // namespace swarm::simworld
