#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "swarm/monitor/sliding_rate.hpp"

namespace swarm::monitor {
namespace {

TEST(MonitorSlidingRate, PeriodicStreamGivesItsFrequency) {
  SlidingRate rate(2.0, 0.0);
  // 5 Hz from t = 0.1 s to 10 s.
  for (int k = 1; k <= 50; ++k) rate.record(0.2 * k - 0.1);
  // Window (8.0, 10.0] holds the arrivals at 8.1, 8.3, ..., 9.9: 10 of them.
  EXPECT_DOUBLE_EQ(rate.rate_hz(10.0), 5.0);
  EXPECT_NEAR(*rate.age_s(10.0), 0.1, 1e-12);
  EXPECT_EQ(rate.total(), 50u);
}

TEST(MonitorSlidingRate, AmountPerSecondMatchesBruteForceSum) {
  std::mt19937_64 rng(7);
  std::exponential_distribution<double> gap(3.0);
  std::uniform_int_distribution<int> bytes(124, 124 + 16384);
  const double window = 2.0;
  const double start = 1.0;
  SlidingRate rate(window, start);
  std::vector<std::pair<double, double>> arrivals;
  double t = start;
  for (int i = 0; i < 300; ++i) {
    t += gap(rng);
    const double amount = bytes(rng);
    arrivals.emplace_back(t, amount);
    rate.record(t, amount);
    const double now = t + 0.01;
    double sum = 0.0;
    for (const auto& [a, b] : arrivals) sum += (a > now - window && a <= now) ? b : 0.0;
    const double observed = std::min(window, now - start);
    ASSERT_NEAR(rate.amount_per_s(now), sum / observed, 1e-9 * (1.0 + sum)) << i;
  }
  // Arrivals without an amount add nothing.
  SlidingRate plain(window, 0.0);
  plain.record(0.5);
  EXPECT_DOUBLE_EQ(plain.amount_per_s(1.0), 0.0);
  EXPECT_DOUBLE_EQ(plain.rate_hz(1.0), 1.0);
}

TEST(MonitorSlidingRate, MatchesBruteForceCountOnRandomArrivals) {
  std::mt19937_64 rng(42);
  std::exponential_distribution<double> gap(7.0);
  const double window = 1.5;
  const double start = 0.3;
  SlidingRate rate(window, start);
  std::vector<double> times;
  std::uniform_real_distribution<double> fraction(0.0, 1.0);
  double t = start;
  double upcoming = gap(rng);
  for (int i = 0; i < 400; ++i) {
    t += upcoming;
    times.push_back(t);
    rate.record(t);
    upcoming = gap(rng);
    // Query at a random instant before the next arrival (the monitor's clock
    // never goes back, so queries are non-decreasing).
    const double now = t + fraction(rng) * upcoming;
    int count = 0;
    for (double a : times) count += (a > now - window && a <= now) ? 1 : 0;
    const double observed = std::min(window, now - start);
    ASSERT_NEAR(rate.rate_hz(now), count / observed, 1e-9) << "at t=" << now;
  }
}

TEST(MonitorSlidingRate, PartialWindowDividesByObservedTime) {
  SlidingRate rate(4.0, 10.0);
  rate.record(10.5);
  rate.record(11.0);
  // Observed 1 s of the 4 s window: 2 arrivals -> 2 Hz, not 0.5 Hz.
  EXPECT_DOUBLE_EQ(rate.rate_hz(11.0), 2.0);
  EXPECT_FALSE(rate.window_covered(11.0));
  EXPECT_TRUE(rate.window_covered(14.0));
}

TEST(MonitorSlidingRate, StoppedStreamDecaysToZero) {
  SlidingRate rate(1.0, 0.0);
  for (int k = 0; k < 10; ++k) rate.record(0.1 * k);
  EXPECT_GT(rate.rate_hz(0.95), 0.0);
  EXPECT_DOUBLE_EQ(rate.rate_hz(2.0), 0.0);
  EXPECT_NEAR(*rate.age_s(2.0), 1.1, 1e-12);
}

TEST(MonitorSlidingRate, NoArrivalNoAge) {
  SlidingRate rate(1.0, 0.0);
  EXPECT_FALSE(rate.age_s(5.0).has_value());
  EXPECT_DOUBLE_EQ(rate.rate_hz(5.0), 0.0);
  EXPECT_THROW(SlidingRate(0.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::monitor
