// Pure helpers of the lockstep benchmark: percentiles and the parsing of
// ddsperf's output. No DDS, no processes.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace swarm::bench {

struct Percentiles {
  double median = 0.0;
  double p90 = 0.0;
  double p99 = 0.0;
  std::size_t count = 0;
};

// Nearest-rank percentiles of `values` (any order); all zero when empty.
Percentiles percentiles(std::vector<double> values);

// One ddsperf ping/pong round trip summary, in microseconds.
struct DdsperfRoundTrip {
  Percentiles round_trip_us;  // median / p90 / p99 of ddsperf's per-second lines
  long long round_trips = 0;  // sum of the per-second counts used
  int seconds = 0;            // per-second lines used
};

// Parses ddsperf's ping output: one line per second such as
//   "[123] 2.000  host:456 size 256 mean 25.5us min 10.8us 50% 15.7us 90% 24.8us 99% 52.3us
//    max 4157.5us cnt 19450"
// The first line (discovery, warm-up) is left out when there are more than
// two. The result's percentiles are the medians over the seconds of each
// per-second percentile. nullopt if no such line is found.
std::optional<DdsperfRoundTrip> parse_ddsperf_ping(const std::string& output);

}  // namespace swarm::bench
