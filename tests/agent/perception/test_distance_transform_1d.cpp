// The 1-D passes against brute force on seeded random lines.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "swarm/perception/distance_transform_1d.hpp"

namespace swarm::perception {
namespace {

constexpr std::uint64_t kSeed = 20240501;

TEST(OppositeStateDistance, MatchesBruteForce) {
  std::mt19937_64 rng(kSeed);
  for (int trial = 0; trial < 500; ++trial) {
    const int n = std::uniform_int_distribution<int>(1, 60)(rng);
    const double density = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    std::bernoulli_distribution occupied(density);
    std::vector<std::uint8_t> line(n);
    for (auto& c : line) c = occupied(rng) ? 1 : 0;
    std::vector<std::int32_t> out(n);
    opposite_state_squared_distance(line.data(), n, out.data());
    for (int i = 0; i < n; ++i) {
      std::int32_t expected = kInfiniteSquaredDistance;
      for (int j = 0; j < n; ++j) {
        if (line[j] != line[i]) expected = std::min(expected, (i - j) * (i - j));
      }
      ASSERT_EQ(out[i], expected) << "trial " << trial << " cell " << i;
    }
  }
}

TEST(LowerEnvelope, MatchesBruteForceWithMissingSites) {
  std::mt19937_64 rng(kSeed + 1);
  LowerEnvelope envelope(80);
  for (int trial = 0; trial < 500; ++trial) {
    const int n = std::uniform_int_distribution<int>(1, 80)(rng);
    const double site_probability = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    std::bernoulli_distribution is_site(site_probability);
    std::uniform_int_distribution<std::int32_t> value(0, 2000);
    std::vector<std::int32_t> f(n);
    for (auto& v : f) v = is_site(rng) ? value(rng) : kInfiniteSquaredDistance;
    std::vector<std::int32_t> out(n);
    envelope.transform(f.data(), n, out.data());
    for (int i = 0; i < n; ++i) {
      std::int32_t expected = kInfiniteSquaredDistance;
      for (int j = 0; j < n; ++j) {
        if (f[j] != kInfiniteSquaredDistance)
          expected = std::min(expected, f[j] + (i - j) * (i - j));
      }
      ASSERT_EQ(out[i], expected) << "trial " << trial << " cell " << i;
    }
  }
}

}  // namespace
}  // namespace swarm::perception
