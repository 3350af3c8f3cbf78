// POI arrival accounting (ground station report and monitor), hand-computed.
#include <gtest/gtest.h>

#include <limits>

#include "swarm/metrics/poi_arrivals.hpp"

namespace swarm::metrics {
namespace {

constexpr double kRadius_m = 1.0;  // the ground station's default arrival radius
constexpr double kAlways = std::numeric_limits<double>::infinity();

PoiTarget at(double x, double open = 0.0, double close = kAlways) {
  return {Eigen::Vector3d(x, 0.0, 2.5), open, close};
}

TEST(PoiArrivals, AMissedPoiDoesNotBlockTheLaterOnes) {
  // The central passes POI 0 1.5 m away and flies through the others: a
  // missed POI must not keep the later ones from being collected.
  PoiArrivals arrivals({at(0.0), at(10.0), at(20.0)});
  EXPECT_TRUE(arrivals.observe({0.0, 1.5, 2.5}, kRadius_m, 5.0).empty());
  EXPECT_EQ(arrivals.observe({10.0, 0.5, 2.5}, kRadius_m, 10.0), std::vector<std::size_t>{1});
  EXPECT_EQ(arrivals.observe({20.3, 0.0, 2.0}, kRadius_m, 15.0), std::vector<std::size_t>{2});
  EXPECT_FALSE(arrivals.arrival(0).has_value());
  EXPECT_DOUBLE_EQ(*arrivals.arrival(1), 10.0);
  EXPECT_DOUBLE_EQ(*arrivals.arrival(2), 15.0);
  EXPECT_EQ(arrivals.reached_count(), 2u);
  EXPECT_FALSE(arrivals.next().has_value());  // nothing left after the last POI reached
}

TEST(PoiArrivals, TheRadiusIsInclusiveAndThreeDimensional) {
  PoiArrivals arrivals({at(0.0)});
  // 0.6^2 + 0.8^2 = 1: on the sphere counts; 0.8 m off in z and 0.61 m
  // sideways (1.006 m) does not.
  EXPECT_TRUE(arrivals.observe({0.0, 0.61, 3.3}, kRadius_m, 1.0).empty());
  EXPECT_EQ(arrivals.observe({0.0, 0.6, 3.3}, kRadius_m, 2.0).size(), 1u);
}

TEST(PoiArrivals, FirstArrivalKeptUnlessALaterOneIsInsideTheWindow) {
  PoiArrivals arrivals({at(0.0, 20.0, 30.0)});
  arrivals.observe({0.0, 0.0, 2.5}, kRadius_m, 10.0);  // early: before the window
  EXPECT_FALSE(arrivals.in_window(0));
  arrivals.observe({0.0, 0.0, 2.5}, kRadius_m, 12.0);  // still early: the first is kept
  EXPECT_DOUBLE_EQ(*arrivals.arrival(0), 10.0);
  EXPECT_EQ(arrivals.observe({0.0, 0.0, 2.5}, kRadius_m, 25.0), std::vector<std::size_t>{0});
  EXPECT_TRUE(arrivals.in_window(0));
  EXPECT_TRUE(arrivals.observe({0.0, 0.0, 2.5}, kRadius_m, 26.0).empty());  // in window: kept
  EXPECT_DOUBLE_EQ(*arrivals.arrival(0), 25.0);
}

TEST(PoiArrivals, OnePositionCanReachSeveralPois) {
  PoiArrivals arrivals({at(0.0), at(0.5), at(3.0)});
  EXPECT_EQ(arrivals.observe({0.25, 0.0, 2.5}, kRadius_m, 1.0), (std::vector<std::size_t>{0, 1}));
}

TEST(PoiArrivals, NextIsTheFirstUnreachedAfterTheLastReached) {
  PoiArrivals arrivals({at(0.0), at(10.0), at(20.0), at(30.0)});
  ASSERT_TRUE(arrivals.next().has_value());
  EXPECT_EQ(*arrivals.next(), 0u);
  arrivals.observe({0.0, 0.0, 2.5}, kRadius_m, 1.0);
  EXPECT_EQ(*arrivals.next(), 1u);
  arrivals.observe({20.0, 0.0, 2.5}, kRadius_m, 3.0);  // POI 1 missed
  EXPECT_EQ(*arrivals.next(), 3u);
  EXPECT_EQ(arrivals.reached_count(), 2u);
}

}  // namespace
}  // namespace swarm::metrics
