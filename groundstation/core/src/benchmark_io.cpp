#include "swarm/groundstation/benchmark_io.hpp"

#include <cmath>
#include <filesystem>
#include <regex>

#include "swarm/common/config.hpp"
#include "text_file.hpp"

namespace swarm::groundstation {
namespace {

// Guards the truncation against sqrt round-off just below an exact decimal
// (e.g. 2.9999999999 for a true 3.0) [-].
constexpr double kTruncationGuard = 1e-9;
// Solomon instances keep one decimal, Cordeau instances two (benchmark README).
constexpr int kSolomonDecimals = 1;
constexpr int kCordeauDecimals = 2;

[[noreturn]] void fail_at(const std::string& origin, std::size_t line, const std::string& what) {
  throw ConfigError(origin + ":" + std::to_string(line) + ": " + what);
}

double number_at(const std::string& origin, std::size_t line, const std::string& field,
                 const std::string& token) {
  double v = 0.0;
  if (!detail::parse_finite(token, &v)) {
    fail_at(origin, line, "field '" + field + "' must be a finite number, got '" + token + "'");
  }
  return v;
}

// Customers a benchmark file may declare: far above every published OPTW
// and TSPTW instance (a few hundred), so a larger count is a corrupt file,
// and (N+1)^2 travel times stay within int and memory.
constexpr int kMaxBenchmarkCustomers = 10000;

}  // namespace

double truncated_distance(double dx, double dy, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::floor(std::hypot(dx, dy) * scale + kTruncationGuard) / scale;
}

int toptw_truncation_decimals(const std::string& path) {
  const std::string stem = std::filesystem::path(path).filename().string();
  return stem.rfind("pr", 0) == 0 ? kCordeauDecimals : kSolomonDecimals;
}

PlanningProblem read_toptw(const std::string& path) {
  return parse_toptw(detail::read_text_file(path), path, toptw_truncation_decimals(path));
}

PlanningProblem parse_toptw(const std::string& text, const std::string& origin,
                            int truncation_decimals) {
  const std::vector<std::string> lines = detail::split_lines(text);
  if (lines.size() < 3)
    fail_at(origin, lines.size(), "expected a header, a second line and vertices");
  const auto header = detail::split_whitespace(lines[0]);
  if (header.size() < 3) fail_at(origin, 1, "header must read 'k v N t'");
  const double n_value = number_at(origin, 1, "N", header[2]);
  if (n_value < 0 || n_value != std::floor(n_value) || n_value > kMaxBenchmarkCustomers) {
    fail_at(origin, 1,
            "field 'N' must be an integer in [0, " + std::to_string(kMaxBenchmarkCustomers) + "]");
  }
  const int customers = static_cast<int>(n_value);
  PlanningProblem p;
  p.name = std::filesystem::path(origin).stem().string();
  std::vector<double> x, y;
  std::size_t line_index = 2;
  for (int vertex = 0; vertex <= customers; ++vertex) {
    while (line_index < lines.size() && detail::trim(lines[line_index]).empty()) ++line_index;
    const std::size_t line_no = line_index + 1;
    if (line_index >= lines.size()) {
      fail_at(origin, line_no,
              "expected " + std::to_string(customers + 1) + " vertex lines, found only " +
                  std::to_string(vertex));
    }
    const auto tok = detail::split_whitespace(lines[line_index++]);
    // i x y d S f a [a pattern entries] O C
    if (tok.size() < 9) fail_at(origin, line_no, "vertex line needs at least 9 fields");
    const double patterns = number_at(origin, line_no, "a", tok[6]);
    // Bounded before the cast: a count beyond the line's fields cannot match.
    if (patterns < 0 || patterns != std::floor(patterns) ||
        patterns > static_cast<double>(tok.size()) ||
        tok.size() != 9 + static_cast<std::size_t>(patterns)) {
      fail_at(origin, line_no, "field count does not match the pattern count 'a'");
    }
    if (number_at(origin, line_no, "i", tok[0]) != vertex) {
      fail_at(origin, line_no, "field 'i' must be " + std::to_string(vertex));
    }
    x.push_back(number_at(origin, line_no, "x", tok[1]));
    y.push_back(number_at(origin, line_no, "y", tok[2]));
    const double service = number_at(origin, line_no, "d", tok[3]);
    const double prize = number_at(origin, line_no, "S", tok[4]);
    const double open = number_at(origin, line_no, "O", tok[tok.size() - 2]);
    const double close = number_at(origin, line_no, "C", tok[tok.size() - 1]);
    if (service < 0) fail_at(origin, line_no, "field 'd' (service duration) is negative");
    if (prize < 0) fail_at(origin, line_no, "field 'S' (prize) is negative");
    if (close < open) fail_at(origin, line_no, "field 'C' (window close) is before 'O' (open)");
    p.poi_ids.push_back(static_cast<std::uint32_t>(vertex));
    p.prize.push_back(vertex == 0 ? 0.0 : prize);
    p.service_s.push_back(vertex == 0 ? 0.0 : service);
    p.open_s.push_back(open);
    p.close_s.push_back(close);
  }
  p.start_time_s = p.open_s[0];
  p.deadline_s = p.close_s[0];
  const int n = customers + 1;
  p.travel_s.resize(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      p.travel_s(i, j) = truncated_distance(x[i] - x[j], y[i] - y[j], truncation_decimals);
    }
  }
  return p;
}

PlanningProblem read_tsptw_dzn(const std::string& path) {
  return parse_tsptw_dzn(detail::read_text_file(path), path);
}

PlanningProblem parse_tsptw_dzn(const std::string& text, const std::string& origin) {
  // Numbers after the '[' of an array2d, ignoring its index-set arguments.
  auto array_numbers = [&](const std::string& name) {
    const auto at = text.find(name);
    if (at == std::string::npos) throw ConfigError(origin + ": missing '" + name + "'");
    const auto open = text.find('[', at);
    const auto close = text.find(']', open);
    if (open == std::string::npos || close == std::string::npos) {
      throw ConfigError(origin + ": '" + name + "' must be an array2d(..., [| ... |])");
    }
    std::string body = text.substr(open + 1, close - open - 1);
    for (char& c : body) {
      if (c == '|' || c == ',') c = ' ';
    }
    std::vector<double> values;
    for (const auto& tok : detail::split_whitespace(body)) {
      double v = 0.0;
      if (!detail::parse_finite(tok, &v)) {
        throw ConfigError(origin + ": '" + name + "' holds a non-number '" + tok + "'");
      }
      values.push_back(v);
    }
    return values;
  };
  std::smatch match;
  const std::regex n_pattern(R"(\bN\s*=\s*(\d+)\s*;)");
  if (!std::regex_search(text, match, n_pattern)) {
    throw ConfigError(origin + ": missing 'N = <customers>;'");
  }
  // At most 5 digits pass the bound; more cannot be a count in range.
  const std::string digits = match[1].str();
  if (digits.size() > 5 || std::stoi(digits) > kMaxBenchmarkCustomers) {
    throw ConfigError(origin + ": 'N' must be at most " + std::to_string(kMaxBenchmarkCustomers));
  }
  const int n = std::stoi(digits) + 1;
  const std::vector<double> travel = array_numbers("TravelTimes");
  const std::vector<double> windows = array_numbers("TimeWindows");
  if (travel.size() != static_cast<std::size_t>(n * n)) {
    throw ConfigError(origin + ": 'TravelTimes' must hold (N+1)^2 = " + std::to_string(n * n) +
                      " numbers, got " + std::to_string(travel.size()));
  }
  if (windows.size() != static_cast<std::size_t>(2 * n)) {
    throw ConfigError(origin + ": 'TimeWindows' must hold 2 (N+1) = " + std::to_string(2 * n) +
                      " numbers, got " + std::to_string(windows.size()));
  }
  PlanningProblem p;
  p.name = std::filesystem::path(origin).stem().string();
  p.travel_s.resize(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      p.travel_s(i, j) = travel[static_cast<std::size_t>(i * n + j)];
      if (p.travel_s(i, j) < 0) throw ConfigError(origin + ": negative travel time");
    }
    p.poi_ids.push_back(static_cast<std::uint32_t>(i));
    p.prize.push_back(i == 0 ? 0.0 : 1.0);
    p.service_s.push_back(0.0);
    p.open_s.push_back(windows[static_cast<std::size_t>(i)]);
    p.close_s.push_back(windows[static_cast<std::size_t>(n + i)]);
    if (p.close_s[i] < p.open_s[i]) {
      throw ConfigError(origin + ": window of vertex " + std::to_string(i) +
                        " closes before it opens");
    }
  }
  p.start_time_s = p.open_s[0];
  p.deadline_s = p.close_s[0];
  return p;
}

}  // namespace swarm::groundstation
