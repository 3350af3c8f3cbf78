#include "swarm/simworld/seeded_random.hpp"

#include <cmath>

namespace swarm::simworld {
namespace {

// 2^-53: spacing of doubles in [0.5, 1); turns the top 53 bits into [0, 1).
constexpr double kTwoPowMinus53 = 1.0 / 9007199254740992.0;
constexpr int kDiscardedLowBits = 11;  // 64 - 53

}  // namespace

SeededRandom::SeededRandom(std::uint64_t seed, std::uint64_t stream) {
  // seed_seq's mixing is specified by the standard, so this is portable.
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(stream),
                         static_cast<std::uint32_t>(stream >> 32)};
  engine_.seed(sequence);
}

double SeededRandom::uniform01() {
  return static_cast<double>(engine_() >> kDiscardedLowBits) * kTwoPowMinus53;
}

double SeededRandom::gaussian() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_gaussian_;
  }
  double u = 0.0;
  double v = 0.0;
  double s = 0.0;
  do {
    u = 2.0 * uniform01() - 1.0;
    v = 2.0 * uniform01() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double scale = std::sqrt(-2.0 * std::log(s) / s);
  spare_gaussian_ = v * scale;
  has_spare_ = true;
  return u * scale;
}

}  // namespace swarm::simworld
