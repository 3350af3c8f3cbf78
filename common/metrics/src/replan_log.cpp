#include "swarm/metrics/replan_log.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "swarm/metrics/statistics.hpp"

namespace swarm::metrics {
namespace {

constexpr const char* kHeader = "time,solve_ms,status,iterations,trigger";
constexpr std::size_t kFieldCount = 5;

bool parse_finite(const std::string& text, double& value) {
  try {
    std::size_t used = 0;
    value = std::stod(text, &used);
    return used == text.size() && std::isfinite(value);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

std::optional<ReplanLog> read_replan_log(const std::string& path) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the replan log");
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != kHeader) {
    throw std::runtime_error(path + ":1: unexpected header '" + line + "' (want " + kHeader + ")");
  }
  ReplanLog log;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) fields.push_back(cell);
    ReplanSample s;
    double iterations = 0.0;
    if (fields.size() != kFieldCount || !parse_finite(fields[0], s.time) ||
        !parse_finite(fields[1], s.solve_ms) || !parse_finite(fields[3], iterations)) {
      ++log.malformed_rows;
      continue;
    }
    s.status = fields[2];
    s.iterations = static_cast<int>(iterations);
    s.trigger = fields[4];
    log.samples.push_back(s);
  }
  return log;
}

ReplanStats replan_stats(const std::vector<ReplanLog>& logs) {
  ReplanStats st;
  std::vector<double> times;
  for (const ReplanLog& log : logs) {
    ++st.logs;
    st.malformed_rows += log.malformed_rows;
    for (const ReplanSample& s : log.samples) {
      times.push_back(s.solve_ms);
      ++st.by_status[s.status];
    }
  }
  st.count = times.size();
  st.median_ms = median(times);
  st.p99_ms = quantile(times, 0.99);
  st.mean_ms = mean(times);
  st.max_ms = times.empty() ? std::numeric_limits<double>::quiet_NaN()
                            : *std::max_element(times.begin(), times.end());
  return st;
}

double longest_without_optimized_plan_s(const ReplanLog& log, double end_s) {
  double longest = 0.0;
  bool stuck = false;
  double stuck_since = 0.0;
  for (const ReplanSample& s : log.samples) {
    const bool optimized = s.status == kOptimizedStatus;
    if (optimized && stuck) {
      longest = std::max(longest, s.time - stuck_since);
      stuck = false;
    } else if (!optimized && !stuck) {
      stuck = true;
      stuck_since = s.time;
    }
  }
  if (stuck) longest = std::max(longest, end_s - stuck_since);
  return longest;
}

}  // namespace swarm::metrics
