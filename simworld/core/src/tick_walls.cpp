#include "swarm/simworld/tick_walls.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace swarm::simworld {
namespace {

// Nearest rank: the smallest value with at least q of the samples at or below it.
double quantile_ms(const std::vector<float>& sorted, double q) {
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return 1e3 * sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

}  // namespace

void TickWalls::add(bool with_depth, double wall_s) {
  (with_depth ? with_depth_s_ : without_depth_s_).push_back(static_cast<float>(wall_s));
}

TickWallSummary TickWalls::summary(bool with_depth) const {
  std::vector<float> sorted = with_depth ? with_depth_s_ : without_depth_s_;
  TickWallSummary s;
  s.ticks = sorted.size();
  if (sorted.empty()) return s;
  std::sort(sorted.begin(), sorted.end());
  s.wall_s = std::accumulate(sorted.begin(), sorted.end(), 0.0);
  s.mean_ms = 1e3 * s.wall_s / static_cast<double>(s.ticks);
  s.p50_ms = quantile_ms(sorted, 0.5);
  s.p90_ms = quantile_ms(sorted, 0.9);
  s.p99_ms = quantile_ms(sorted, 0.99);
  return s;
}

std::string TickWalls::describe() const {
  const TickWallSummary depth = summary(true);
  const TickWallSummary other = summary(false);
  const double ticks = static_cast<double>(depth.ticks + other.ticks);
  const double wall = depth.wall_s + other.wall_s;
  if (ticks == 0 || wall <= 0.0) return "no lockstep ticks";
  auto part = [&](const char* name, const TickWallSummary& s) {
    return fmt::format(
        "{}: {:.1f} % of ticks, {:.1f} % of the wall time, mean {:.3f} ms, p50 {:.3f}, p90 {:.3f}, "
        "p99 {:.3f} ms",
        name, 100.0 * static_cast<double>(s.ticks) / ticks, 100.0 * s.wall_s / wall, s.mean_ms,
        s.p50_ms, s.p90_ms, s.p99_ms);
  };
  return part("ticks with depth frames", depth) + "; " + part("without", other);
}

}  // namespace swarm::simworld
