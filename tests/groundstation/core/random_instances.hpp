// Seeded random planning problems and an independent brute-force reference
// for the solver tests. The brute force schedules tours with its own code
// (not evaluate_tour) so that the two definitions check each other.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "swarm/groundstation/planning_problem.hpp"

namespace swarm::groundstation::testing {

struct BruteForceOptimum {
  double prize = 0.0;
  double travel_s = 0.0;
  std::vector<int> tour;
};

// Schedules `tour` with earliest starts; returns false if a window or the
// deadline is violated (tolerance `tol`). Fills prize and flight time.
inline bool independent_schedule(const PlanningProblem& p, const std::vector<int>& tour, double tol,
                                 double* prize, double* travel) {
  double t = p.start_time_s;
  double sum_prize = 0.0;
  double sum_travel = 0.0;
  int at = 0;
  std::vector<char> used(p.node_count(), 0);
  for (int v : tour) {
    if (v < 1 || v >= p.node_count() || used[v]) return false;
    used[v] = 1;
    t += p.travel_s(at, v);
    sum_travel += p.travel_s(at, v);
    if (t < p.open_s[v]) t = p.open_s[v];
    if (t > p.close_s[v] + tol) return false;
    t += p.service_s[v];
    sum_prize += p.prize[v];
    at = v;
  }
  if (!tour.empty()) {
    t += p.travel_s(at, 0);
    sum_travel += p.travel_s(at, 0);
  }
  if (t > p.deadline_s + tol) return false;
  *prize = sum_prize;
  *travel = sum_travel;
  return true;
}

// Depth-first enumeration of every elementary sequence, extended only while
// it stays feasible (a prefix that misses a window can never be completed).
class BruteForce {
 public:
  explicit BruteForce(const PlanningProblem& p) : p_(p), used_(p.node_count(), 0) {}

  BruteForceOptimum solve() {
    best_ = {};
    path_.clear();
    extend(0, p_.start_time_s, 0.0, 0.0);
    return best_;
  }

 private:
  static constexpr double kTieTolerance = 1e-9;

  void consider(double prize, double travel) {
    if (prize > best_.prize + kTieTolerance ||
        (prize > best_.prize - kTieTolerance && travel < best_.travel_s - kTieTolerance)) {
      best_.prize = prize;
      best_.travel_s = travel;
      best_.tour = path_;
    }
  }

  void extend(int at, double clock, double prize, double travel) {
    if (!path_.empty()) {
      const double back = clock + p_.travel_s(at, 0);
      if (back <= p_.deadline_s) consider(prize, travel + p_.travel_s(at, 0));
    }
    for (int v = 1; v < p_.node_count(); ++v) {
      if (used_[v]) continue;
      double t = clock + p_.travel_s(at, v);
      if (t < p_.open_s[v]) t = p_.open_s[v];
      if (t > p_.close_s[v]) continue;
      used_[v] = 1;
      path_.push_back(v);
      extend(v, t + p_.service_s[v], prize + p_.prize[v], travel + p_.travel_s(at, v));
      path_.pop_back();
      used_[v] = 0;
    }
  }

  const PlanningProblem& p_;
  std::vector<char> used_;
  std::vector<int> path_;
  BruteForceOptimum best_;
};

struct RandomInstanceSpec {
  int min_pois = 0;  // the POI count is uniform in [min_pois, max_pois]
  int max_pois = 8;
  double area_m = 100.0;         // square side [m]
  double horizon_s = 300.0;      // deadline - start [s]
  bool truncate_travel = false;  // Solomon-style truncation to 0.1 s
};

// Windows are a mix of tight and wide ones so that both the time
// propagation and the budget bind on some instances.
inline PlanningProblem random_instance(std::uint64_t seed, const RandomInstanceSpec& spec) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> count(spec.min_pois, spec.max_pois);
  const int n = count(rng) + 1;
  std::uniform_real_distribution<double> coord(0.0, spec.area_m);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> prize(1, 10);
  PlanningProblem p;
  p.name = "random_" + std::to_string(seed);
  p.start_time_s = 10.0 * unit(rng);
  p.deadline_s = p.start_time_s + spec.horizon_s * (0.3 + 0.7 * unit(rng));
  std::vector<double> x(n), y(n);
  for (int i = 0; i < n; ++i) {
    x[i] = coord(rng);
    y[i] = coord(rng);
    p.poi_ids.push_back(static_cast<std::uint32_t>(i == 0 ? 0 : 100 + i));
    p.prize.push_back(i == 0 ? 0.0 : prize(rng));
    if (i == 0) {
      p.open_s.push_back(p.start_time_s);
      p.close_s.push_back(p.deadline_s);
      p.service_s.push_back(0.0);
      continue;
    }
    const double open = p.start_time_s + spec.horizon_s * unit(rng) * 0.8;
    const double width = unit(rng) < 0.5 ? 5.0 + 30.0 * unit(rng) : 50.0 + 200.0 * unit(rng);
    p.open_s.push_back(open);
    p.close_s.push_back(open + width);
    p.service_s.push_back(unit(rng) < 0.3 ? 0.0 : 10.0 * unit(rng));
  }
  p.travel_s.resize(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      double d = std::hypot(x[i] - x[j], y[i] - y[j]);
      if (spec.truncate_travel) d = std::floor(d * 10.0) / 10.0;
      p.travel_s(i, j) = d;
    }
  }
  return p;
}

}  // namespace swarm::groundstation::testing
