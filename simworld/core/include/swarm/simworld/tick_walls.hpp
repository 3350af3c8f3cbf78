// Wall time of each lockstep tick (simworld's first write of tick k to the
// last agent's answer), split into ticks that carried depth frames and
// ticks that did not. A tick lasts as long as its slowest agent, so the
// split shows where a run's wall time goes in a way the per-stage means
// (StageClock) cannot: with 15 Hz cameras a few heavy ticks can take most
// of it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace swarm::simworld {

struct TickWallSummary {
  std::size_t ticks = 0;
  double wall_s = 0.0;   // sum over the ticks
  double mean_ms = 0.0;  // 0 when ticks == 0, as are the quantiles
  double p50_ms = 0.0;   // nearest-rank quantiles
  double p90_ms = 0.0;
  double p99_ms = 0.0;
};

class TickWalls {
 public:
  void add(bool with_depth, double wall_s);
  TickWallSummary summary(bool with_depth) const;
  // One line for the log: both kinds, with their share of ticks and wall time.
  std::string describe() const;

 private:
  std::vector<float> with_depth_s_;
  std::vector<float> without_depth_s_;
};

}  // namespace swarm::simworld
