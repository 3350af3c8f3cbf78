// Seeded random numbers whose sequences are the same on every standard
// library: std::mt19937_64 is fully specified by the standard, but the
// std::*_distribution classes are not, so the conversions live here.
#pragma once

#include <cstdint>
#include <random>

namespace swarm::simworld {

class SeededRandom {
 public:
  // `stream` separates independent sequences drawn from one seed (e.g. one
  // per UAV and purpose) without correlating them.
  explicit SeededRandom(std::uint64_t seed, std::uint64_t stream = 0);

  // Uniform in [0, 1) with 53 random bits.
  double uniform01();
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  // Standard normal (Marsaglia's polar method).
  double gaussian();

 private:
  std::mt19937_64 engine_;
  double spare_gaussian_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace swarm::simworld
