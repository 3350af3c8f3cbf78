#include "bench_stats.hpp"

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>

namespace swarm::bench {
namespace {

// Nearest rank of percentile q (0..1) in a sorted, non-empty vector.
double rank(const std::vector<double>& sorted, double q) {
  const double r = std::ceil(q * static_cast<double>(sorted.size()));
  const std::size_t i = r < 1.0 ? 0 : static_cast<std::size_t>(r) - 1;
  return sorted[std::min(i, sorted.size() - 1)];
}

}  // namespace

Percentiles percentiles(std::vector<double> values) {
  Percentiles p;
  p.count = values.size();
  if (values.empty()) return p;
  std::sort(values.begin(), values.end());
  p.median = rank(values, 0.5);
  p.p90 = rank(values, 0.9);
  p.p99 = rank(values, 0.99);
  return p;
}

std::optional<DdsperfRoundTrip> parse_ddsperf_ping(const std::string& output) {
  const std::regex kLine(
      R"(size \d+ mean [0-9.]+us min [0-9.]+us 50% ([0-9.]+)us 90% ([0-9.]+)us 99% ([0-9.]+)us max [0-9.]+us cnt (\d+))");
  std::vector<double> p50, p90, p99;
  std::vector<long long> counts;
  std::istringstream lines(output);
  std::string line;
  std::smatch m;
  while (std::getline(lines, line)) {
    if (!std::regex_search(line, m, kLine)) continue;
    p50.push_back(std::stod(m[1]));
    p90.push_back(std::stod(m[2]));
    p99.push_back(std::stod(m[3]));
    counts.push_back(std::stoll(m[4]));
  }
  if (p50.empty()) return std::nullopt;
  // The first second holds discovery and cold caches.
  constexpr std::size_t kKeepFirstUpTo = 2;
  if (p50.size() > kKeepFirstUpTo) {
    p50.erase(p50.begin());
    p90.erase(p90.begin());
    p99.erase(p99.begin());
    counts.erase(counts.begin());
  }
  DdsperfRoundTrip r;
  r.round_trip_us.median = percentiles(p50).median;
  r.round_trip_us.p90 = percentiles(p90).median;
  r.round_trip_us.p99 = percentiles(p99).median;
  r.round_trip_us.count = p50.size();
  for (long long c : counts) r.round_trips += c;
  r.seconds = static_cast<int>(p50.size());
  return r;
}

}  // namespace swarm::bench
