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

// The current header, and the one before the plan coverage columns (logs
// of older runs stay readable).
constexpr const char* kHeader =
    "time,solve_ms,status,iterations,trigger,plan_samples,plan_unobserved";
constexpr std::size_t kFieldCount = 7;
constexpr const char* kHeaderWithoutCoverage = "time,solve_ms,status,iterations,trigger";
constexpr std::size_t kFieldCountWithoutCoverage = 5;

bool parse_finite(const std::string& text, double& value) {
  try {
    std::size_t used = 0;
    value = std::stod(text, &used);
    return used == text.size() && std::isfinite(value);
  } catch (const std::exception&) {
    return false;
  }
}

// A count column: empty (no plan) or a non-negative integer.
bool parse_count(const std::string& text, std::optional<int>& value) {
  if (text.empty()) {
    value.reset();
    return true;
  }
  double v = 0.0;
  if (!parse_finite(text, v) || v < 0.0 || v != std::floor(v) || v > 1e9) return false;
  value = static_cast<int>(v);
  return true;
}

}  // namespace

std::optional<ReplanLog> read_replan_log(const std::string& path) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the replan log");
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != kHeader && line != kHeaderWithoutCoverage) {
    throw std::runtime_error(path + ":1: unexpected header '" + line + "' (want " + kHeader + ")");
  }
  const std::size_t field_count = line == kHeader ? kFieldCount : kFieldCountWithoutCoverage;
  ReplanLog log;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) fields.push_back(cell);
    // getline drops one trailing empty cell: two empty coverage cells read as one.
    if (line.back() == ',') fields.emplace_back();
    ReplanSample s;
    double iterations = 0.0;
    if (fields.size() != field_count || !parse_finite(fields[0], s.time) ||
        !parse_finite(fields[1], s.solve_ms) || !parse_finite(fields[3], iterations) ||
        (field_count == kFieldCount &&
         (!parse_count(fields[5], s.plan_samples) || !parse_count(fields[6], s.plan_unobserved) ||
          s.plan_samples.has_value() != s.plan_unobserved.has_value() ||
          s.plan_unobserved.value_or(0) > s.plan_samples.value_or(0)))) {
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
      if (s.plan_samples) {
        st.plan_samples += static_cast<std::size_t>(*s.plan_samples);
        st.plan_unobserved += static_cast<std::size_t>(*s.plan_unobserved);
      }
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
