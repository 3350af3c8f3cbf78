// Matching of log rows by simulation time (private to swarm_metrics).
#pragma once

#include <cmath>

namespace swarm::metrics {

// s; logs write times with 4 decimals and ticks are >= 1 ms apart, so two
// rows of the same tick map to the same key.
inline constexpr double kTimeQuantum_s = 1e-4;

inline long long time_key(double t) { return std::llround(t / kTimeQuantum_s); }

}  // namespace swarm::metrics
