// The hierarchical planner (cluster, route the clusters, exact MILP within,
// improvement, global bound) against independent references: the tour
// checker of random_instances.hpp, the exact planner's proven optimum, the
// gap recomputed from prize and bound, brute force for the bounds, and
// repeat runs for determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <regex>
#include <set>
#include <string>

#include "random_instances.hpp"
#include "swarm/groundstation/clustering.hpp"
#include "swarm/groundstation/hierarchical_planner.hpp"
#include "swarm/groundstation/milp_solver.hpp"
#include "swarm/groundstation/planner.hpp"
#include "swarm/groundstation/reachability.hpp"
#include "swarm/groundstation/tour_evaluation.hpp"
#include "swarm/groundstation/tour_improvement.hpp"

namespace swarm::groundstation {
namespace {

using testing::BruteForce;
using testing::independent_schedule;
using testing::random_instance;
using testing::RandomInstanceSpec;

// Prize and gap comparisons: prizes are small integers summed in doubles.
constexpr double kPrizeTolerance = 1e-6;
// Flight times are compared to this tolerance [s].
constexpr double kTimeToleranceS = 1e-6;

// Larger instances: more POIs than the exact threshold, a horizon long
// enough that a tour visits several clusters.
RandomInstanceSpec large_spec() {
  RandomInstanceSpec spec;
  spec.min_pois = 60;
  spec.max_pois = 120;
  spec.area_m = 150.0;
  spec.horizon_s = 800.0;
  return spec;
}

PlannerParams hierarchical_params() {
  PlannerParams params;
  params.method = PlanningMethod::kHierarchical;
  params.progress_log = false;
  // Generous limits: the sub-problems (at most 25 POIs) are proven well
  // inside them, so no result depends on the clock.
  params.time_limit_s = 120.0;
  params.hierarchical.subproblem_time_limit_s = 30.0;
  return params;
}

// Every property a returned plan must have, checked without the planner's
// own evaluation code.
void expect_valid_plan(const PlanningProblem& p, const PlanResult& r) {
  double prize = -1.0;
  double travel = -1.0;
  ASSERT_TRUE(independent_schedule(p, r.tour_nodes, kScheduleToleranceS, &prize, &travel));
  EXPECT_NEAR(r.prize, prize, kPrizeTolerance);
  EXPECT_NEAR(r.travel_time_s, travel, kTimeToleranceS);
  ASSERT_EQ(r.tour_poi_ids.size(), r.tour_nodes.size());
  ASSERT_EQ(r.service_start_s.size(), r.tour_nodes.size());
  for (std::size_t k = 0; k < r.tour_nodes.size(); ++k) {
    const int node = r.tour_nodes[k];
    EXPECT_EQ(r.tour_poi_ids[k], p.poi_ids[node]);
    EXPECT_GE(r.service_start_s[k], p.open_s[node] - kTimeToleranceS);
    EXPECT_LE(r.service_start_s[k], p.close_s[node] + kScheduleToleranceS);
  }
  // Start and end at home: the first leg leaves home at the start time and
  // the return reaches home by the deadline.
  if (!r.tour_nodes.empty()) {
    EXPECT_NEAR(r.arrival_s.front(), p.start_time_s + p.travel_s(0, r.tour_nodes.front()),
                kTimeToleranceS);
    EXPECT_NEAR(r.return_time_s,
                r.service_start_s.back() + p.service_s[r.tour_nodes.back()] +
                    p.travel_s(r.tour_nodes.back(), 0),
                kTimeToleranceS);
  }
  EXPECT_LE(r.return_time_s, p.deadline_s + kScheduleToleranceS);
  // The bound bounds the prize; the gap is (bound - prize) / bound.
  EXPECT_LE(r.prize, r.prize_bound + kPrizeTolerance);
  const double gap = r.prize_bound > 0.0 ? (r.prize_bound - r.prize) / r.prize_bound : 0.0;
  EXPECT_NEAR(r.relative_gap, gap, 1e-12);
  if (r.prize < r.prize_bound - kPrizeTolerance) {
    EXPECT_FALSE(r.optimal);
    EXPECT_FALSE(r.prize_optimal);
  }
}

TEST(HierarchicalPlanner, LargeRandomInstancesAreFeasibleAndBounded) {
  constexpr int kInstances = 4;
  constexpr std::uint64_t kSeedBase = 7'700;
  for (int k = 0; k < kInstances; ++k) {
    const PlanningProblem p = random_instance(kSeedBase + k, large_spec());
    SCOPED_TRACE(p.name + " with " + std::to_string(p.node_count() - 1) + " POIs");
    // The first instance with the lexicographic objective (the default for
    // missions), the others prize-only, which keeps the suite fast (no CBC
    // travel phase per sub-problem).
    PlannerParams params = hierarchical_params();
    params.minimize_travel_time = k == 0;
    ASSERT_GT(p.node_count() - 1, params.exact_threshold_pois);
    const PlanResult r = plan_tour(p, params);
    expect_valid_plan(p, r);
    EXPECT_GT(r.prize, 0.0);
    EXPECT_EQ(r.method.rfind("hierarchical", 0), 0u) << r.method;
    if (params.minimize_travel_time) {
      // With the lexicographic objective the travel time is never proven.
      EXPECT_FALSE(r.optimal);
    } else {
      EXPECT_EQ(r.optimal, r.prize >= r.prize_bound - kPrizeTolerance);
    }
  }
}

TEST(HierarchicalPlanner, AutoPicksTheMethodByPoiCount) {
  PlannerParams params;
  RandomInstanceSpec spec = large_spec();
  const PlanningProblem big = random_instance(1, spec);
  spec.min_pois = spec.max_pois = 10;
  const PlanningProblem small = random_instance(1, spec);
  EXPECT_EQ(resolve_method(big, params), PlanningMethod::kHeuristic);
  EXPECT_EQ(resolve_method(small, params), PlanningMethod::kExact);
  params.exact_threshold_pois = big.node_count() - 1;
  EXPECT_EQ(resolve_method(big, params), PlanningMethod::kExact);
  params.method = PlanningMethod::kHierarchical;
  EXPECT_EQ(resolve_method(small, params), PlanningMethod::kHierarchical);
  params.method = PlanningMethod::kHeuristic;
  EXPECT_EQ(resolve_method(small, params), PlanningMethod::kHeuristic);
  params.method = PlanningMethod::kExact;
  params.exact_threshold_pois = 0;
  EXPECT_EQ(resolve_method(big, params), PlanningMethod::kExact);
}

// Small instances the exact planner proves, forced through the
// decomposition with clusters of at most 10 POIs (2-3 clusters).
RandomInstanceSpec small_spec() {
  RandomInstanceSpec spec;
  spec.min_pois = 20;
  spec.max_pois = 30;
  return spec;
}

PlannerParams small_hierarchical_params(bool with_dssr) {
  PlannerParams params = hierarchical_params();
  params.hierarchical.clustering.max_cluster_pois = 10;
  params.use_dssr_bound = with_dssr;
  params.minimize_travel_time = false;
  return params;
}

constexpr int kSmallInstances = 12;
constexpr std::uint64_t kSmallSeedBase = 7'800;
// The decomposition alone (no DSSR, which would find the optimum itself)
// must reach this share of the proven optimum on every small instance, and
// kMeanShareOfOptimum on average.
constexpr double kMinShareOfOptimum = 0.85;
constexpr double kMeanShareOfOptimum = 0.95;

TEST(HierarchicalPlanner, SmallInstancesAgainstTheExactOptimum) {
  PlannerParams exact;
  exact.method = PlanningMethod::kExact;
  exact.progress_log = false;
  exact.minimize_travel_time = false;
  exact.time_limit_s = 60.0;
  double share_sum = 0.0;
  int counted = 0;
  for (int k = 0; k < kSmallInstances; ++k) {
    const PlanningProblem p = random_instance(kSmallSeedBase + k, small_spec());
    SCOPED_TRACE(p.name + " with " + std::to_string(p.node_count() - 1) + " POIs");
    const PlanResult optimum = plan_tour(p, exact);
    ASSERT_TRUE(optimum.prize_optimal);
    for (bool with_dssr : {true, false}) {
      SCOPED_TRACE(with_dssr ? "with the DSSR bound" : "decomposition and LP bound only");
      const PlanResult r = plan_tour(p, small_hierarchical_params(with_dssr));
      expect_valid_plan(p, r);
      // Any valid bound is at least the optimum; no tour beats it.
      EXPECT_GE(r.prize_bound, optimum.prize - kPrizeTolerance);
      EXPECT_LE(r.prize, optimum.prize + kPrizeTolerance);
      // The gap recomputed from the independently scheduled prize.
      double prize = 0.0;
      double travel = 0.0;
      ASSERT_TRUE(independent_schedule(p, r.tour_nodes, kScheduleToleranceS, &prize, &travel));
      const double gap = r.prize_bound > 0.0 ? (r.prize_bound - prize) / r.prize_bound : 0.0;
      EXPECT_NEAR(r.relative_gap, gap, 1e-12);
      // optimal (prize only here) exactly when the bound closes the gap.
      EXPECT_EQ(r.optimal, prize >= r.prize_bound - kPrizeTolerance);
      if (with_dssr) {
        // DSSR on the whole (small) problem closes the gap.
        EXPECT_NEAR(r.prize, optimum.prize, kPrizeTolerance);
        EXPECT_TRUE(r.optimal);
      } else if (optimum.prize > 0.0) {
        EXPECT_GE(r.prize, kMinShareOfOptimum * optimum.prize);
        share_sum += r.prize / optimum.prize;
        ++counted;
      }
    }
  }
  ASSERT_GT(counted, 0);
  EXPECT_GE(share_sum / counted, kMeanShareOfOptimum);
}

TEST(HierarchicalPlanner, DeterministicForAGivenSeed) {
  RandomInstanceSpec spec = large_spec();
  spec.max_pois = spec.min_pois;
  const PlanningProblem p = random_instance(7'900, spec);
  PlannerParams params = hierarchical_params();
  params.minimize_travel_time = false;
  const PlanResult a = plan_tour(p, params);
  const PlanResult b = plan_tour(p, params);
  EXPECT_EQ(a.tour_nodes, b.tour_nodes);
  EXPECT_EQ(a.prize, b.prize);
  EXPECT_EQ(a.prize_bound, b.prize_bound);
  EXPECT_EQ(a.travel_time_s, b.travel_time_s);
}

// A node budget small enough that CBC stops by nodes rather than by proof
// in some sub-problem (without the DSSR bound, which proves most of them
// first): there a limit derived from the clock would make the tour depend
// on the machine's speed [-].
constexpr int kBindingNodeBudget = 5;
// The wall limits are scaled up by this factor, and down by it from the
// base limits below [-].
constexpr double kWallLimitScale = 4.0;
// Base wall limits of the comparison [s]: scaled down they stay far above
// what the solve takes (about 2 s, 12 s on a machine loaded 15x), so that the
// comparison is never void.
constexpr double kBaseTimeLimitS = 480.0;
constexpr double kBaseSubproblemTimeLimitS = 120.0;

// True when a construction in PlanResult::method ("... (proven/total
// sub-problems proven) ...") left a sub-problem unproven.
bool some_subproblem_unproven(const std::string& method) {
  const std::regex counts(R"(\((\d+)/(\d+) sub-problems proven\))");
  for (auto it = std::sregex_iterator(method.begin(), method.end(), counts);
       it != std::sregex_iterator(); ++it) {
    if (std::stoi((*it)[1]) < std::stoi((*it)[2])) return true;
  }
  return false;
}

TEST(HierarchicalPlanner, NodeBudgetNotTheWallClockDecidesTheTour) {
  RandomInstanceSpec spec = large_spec();
  spec.max_pois = spec.min_pois;
  const PlanningProblem p = random_instance(7'700, spec);
  PlannerParams params = hierarchical_params();
  params.minimize_travel_time = false;
  params.use_dssr_bound = false;
  params.hierarchical.subproblem_max_nodes = kBindingNodeBudget;
  params.time_limit_s = kBaseTimeLimitS;
  params.hierarchical.subproblem_time_limit_s = kBaseSubproblemTimeLimitS;
  PlannerParams longer = params;
  longer.time_limit_s *= kWallLimitScale;
  longer.hierarchical.subproblem_time_limit_s *= kWallLimitScale;
  PlannerParams shorter = params;
  shorter.time_limit_s /= kWallLimitScale;
  shorter.hierarchical.subproblem_time_limit_s /= kWallLimitScale;

  const PlanResult a = plan_tour(p, params);
  ASSERT_TRUE(some_subproblem_unproven(a.method)) << a.method;
  const PlanResult b = plan_tour(p, params);
  const PlanResult c = plan_tour(p, longer);
  const PlanResult d = plan_tour(p, shorter);
  // The shorter wall limits were not reached (else the comparison is void).
  ASSERT_LT(d.seconds, shorter.hierarchical.subproblem_time_limit_s) << d.method;
  for (const PlanResult* other : {&b, &c, &d}) {
    expect_valid_plan(p, *other);
    EXPECT_EQ(other->tour_nodes, a.tour_nodes) << other->method;
    EXPECT_EQ(other->prize, a.prize);
    EXPECT_EQ(other->prize_bound, a.prize_bound);
    EXPECT_EQ(other->method.substr(0, other->method.find("; kept")),
              a.method.substr(0, a.method.find("; kept")));
  }
}

TEST(HierarchicalParams, NodeBudgetFromYamlAndRejectedWhenZero) {
  PlannerParams params;
  params.load(ConfigNode::from_string(
      "hierarchical: {subproblem_max_nodes: 750, subproblem_time_limit_s: 4}\n"
      "milp_max_nodes: 300\n",
      "planner.yaml"));
  EXPECT_EQ(params.hierarchical.subproblem_max_nodes, 750);
  EXPECT_EQ(params.hierarchical.subproblem_time_limit_s, 4.0);
  EXPECT_EQ(params.milp_max_nodes, 300);
  PlannerParams bad;
  EXPECT_THROW(bad.load(ConfigNode::from_string("hierarchical: {subproblem_max_nodes: 0}\n", "b")),
               ConfigError);
  EXPECT_THROW(bad.load(ConfigNode::from_string("milp_max_nodes: -1\n", "b")), ConfigError);
}

TEST(Clustering, PartitionsTheEligiblePoisWithinCapacity) {
  const PlanningProblem p = random_instance(7'950, large_spec());
  const Reachability reach = analyse_reachability(p);
  for (int capacity : {1, 7, 25, 200}) {
    SCOPED_TRACE("capacity " + std::to_string(capacity));
    ClusteringParams params;
    params.max_cluster_pois = capacity;
    const auto clusters = cluster_pois(p, reach, params);
    std::multiset<int> seen;
    for (const auto& c : clusters) {
      EXPECT_FALSE(c.empty());
      EXPECT_LE(static_cast<int>(c.size()), capacity);
      seen.insert(c.begin(), c.end());
    }
    std::multiset<int> eligible;
    for (int i = 1; i < p.node_count(); ++i) {
      if (reach.reachable[i] && p.prize[i] > 0.0) eligible.insert(i);
    }
    EXPECT_EQ(seen, eligible);
    const int m = static_cast<int>(eligible.size());
    EXPECT_EQ(static_cast<int>(clusters.size()), (m + capacity - 1) / capacity);
    EXPECT_EQ(clusters, cluster_pois(p, reach, params));  // deterministic
  }
}

// A problem with POIs in `groups` tight blobs on a circle of radius 100 m
// around home, all windows equal: flight time = distance (1 m/s).
PlanningProblem blobs(int groups, int per_group, double window_s) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> jitter(-2.0, 2.0);
  std::vector<double> x{0.0}, y{0.0};
  std::vector<int> blob{-1};
  for (int g = 0; g < groups; ++g) {
    const double angle = 2.0 * M_PI * g / groups;
    for (int k = 0; k < per_group; ++k) {
      x.push_back(100.0 * std::cos(angle) + jitter(rng));
      y.push_back(100.0 * std::sin(angle) + jitter(rng));
      blob.push_back(g);
    }
  }
  const int n = static_cast<int>(x.size());
  PlanningProblem p;
  p.name = "blobs";
  p.start_time_s = 0.0;
  p.deadline_s = window_s;
  for (int i = 0; i < n; ++i) {
    p.poi_ids.push_back(static_cast<std::uint32_t>(i));
    p.prize.push_back(i == 0 ? 0.0 : 1.0);
    p.open_s.push_back(0.0);
    p.close_s.push_back(window_s);
    p.service_s.push_back(0.0);
  }
  p.travel_s.resize(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) p.travel_s(i, j) = std::hypot(x[i] - x[j], y[i] - y[j]);
  }
  return p;
}

TEST(Clustering, SeparatedBlobsBecomeClustersRoutedAroundTheCircle) {
  constexpr int kGroups = 6;
  constexpr int kPerGroup = 5;
  const PlanningProblem p = blobs(kGroups, kPerGroup, 5000.0);
  const Reachability reach = analyse_reachability(p);
  HierarchicalParams params;
  params.clustering.max_cluster_pois = kPerGroup;
  const auto clusters = cluster_pois(p, reach, params.clustering);
  ASSERT_EQ(static_cast<int>(clusters.size()), kGroups);
  std::vector<int> blob_of_cluster;
  for (const auto& c : clusters) {
    const int blob = (c.front() - 1) / kPerGroup;
    for (int node : c) EXPECT_EQ((node - 1) / kPerGroup, blob);
    blob_of_cluster.push_back(blob);
  }
  // Equal windows: the route is the shortest cycle home -> blobs -> home,
  // which goes around the circle (either way).
  const std::vector<int> order = route_clusters(p, reach, clusters, params);
  ASSERT_EQ(static_cast<int>(order.size()), kGroups);
  for (std::size_t k = 1; k < order.size(); ++k) {
    const int step =
        (blob_of_cluster[order[k]] - blob_of_cluster[order[k - 1]] + kGroups) % kGroups;
    EXPECT_TRUE(step == 1 || step == kGroups - 1) << "step " << step;
  }
}

TEST(TourImprovement, NeverWorseAndFeasibleAndNoBetterThanBruteForce) {
  constexpr int kInstances = 40;
  RandomInstanceSpec spec;
  spec.min_pois = 5;
  spec.max_pois = 8;
  for (int k = 0; k < kInstances; ++k) {
    const PlanningProblem p = random_instance(8'000 + k, spec);
    SCOPED_TRACE(p.name);
    const Reachability reach = analyse_reachability(p);
    const auto optimum = BruteForce(p).solve();
    // Start from the reverse of a greedy ILS tour (often worse) and from empty.
    HeuristicParams quick;
    quick.iterations = 0;
    std::vector<int> start = iterated_local_search(p, reach, quick);
    for (const std::vector<int>& initial : {start, std::vector<int>{}}) {
      double p0 = 0.0;
      double t0 = 0.0;
      ASSERT_TRUE(independent_schedule(p, initial, kScheduleToleranceS, &p0, &t0));
      const std::vector<int> improved = local_search(p, reach, initial, 50);
      double p1 = 0.0;
      double t1 = 0.0;
      ASSERT_TRUE(independent_schedule(p, improved, kScheduleToleranceS, &p1, &t1));
      EXPECT_TRUE(p1 > p0 + kPrizeTolerance ||
                  (p1 > p0 - kPrizeTolerance && t1 <= t0 + kTimeToleranceS));
      EXPECT_LE(p1, optimum.prize + kPrizeTolerance);
    }
  }
}

TEST(TourImprovement, TwoOptUncrossesAVisitAllTour) {
  // Home at the origin and four POIs, visited in an order whose legs cross;
  // wide windows and a generous deadline, so every POI fits and only the
  // order matters: local search must reach the shortest visit-all tour.
  PlanningProblem p;
  p.name = "square";
  const double x[] = {0, 0, 10, 10, 0};
  const double y[] = {0, 10, 0, 10, 20};
  const int n = 5;
  for (int i = 0; i < n; ++i) {
    p.poi_ids.push_back(static_cast<std::uint32_t>(i));
    p.prize.push_back(i == 0 ? 0.0 : 1.0);
    p.open_s.push_back(0.0);
    p.close_s.push_back(1000.0);
    p.service_s.push_back(0.0);
  }
  p.deadline_s = 1000.0;
  p.travel_s.resize(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) p.travel_s(i, j) = std::hypot(x[i] - x[j], y[i] - y[j]);
  }
  const Reachability reach = analyse_reachability(p);
  const std::vector<int> crossing{2, 1, 3, 4};
  const std::vector<int> improved = local_search(p, reach, crossing, 50);
  double prize = 0.0;
  double travel = 0.0;
  ASSERT_TRUE(independent_schedule(p, improved, kScheduleToleranceS, &prize, &travel));
  const auto optimum = BruteForce(p).solve();
  EXPECT_DOUBLE_EQ(prize, 4.0);
  EXPECT_NEAR(travel, optimum.travel_s, kTimeToleranceS);
}

TEST(GlobalBound, LpBoundIsAtLeastTheBruteForceOptimum) {
  constexpr int kInstances = 40;
  RandomInstanceSpec spec;
  spec.min_pois = 4;
  spec.max_pois = 8;
  for (int k = 0; k < kInstances; ++k) {
    const PlanningProblem p = random_instance(8'100 + k, spec);
    SCOPED_TRACE(p.name);
    const auto optimum = BruteForce(p).solve();
    const std::optional<double> bound = lp_prize_bound(p, analyse_reachability(p));
    ASSERT_TRUE(bound.has_value());
    EXPECT_GE(*bound, optimum.prize - kPrizeTolerance);
  }
}

TEST(PlannerParams, MethodAndHierarchicalKeysFromYaml) {
  PlannerParams params;
  params.load(
      ConfigNode::from_string("method: hierarchical\nexact_threshold_pois: 12\n"
                              "milp_max_pois: 40\nheuristic: {reference_pois: 30}\n"
                              "hierarchical: {max_cluster_pois: 9, window_weight: 0.5, seed: 4}\n",
                              "planner.yaml"));
  EXPECT_EQ(params.method, PlanningMethod::kHierarchical);
  EXPECT_EQ(params.exact_threshold_pois, 12);
  EXPECT_EQ(params.milp_max_pois, 40);
  EXPECT_EQ(params.heuristic_method.reference_pois, 30);
  EXPECT_EQ(params.hierarchical.clustering.max_cluster_pois, 9);
  EXPECT_DOUBLE_EQ(params.hierarchical.clustering.window_weight, 0.5);
  EXPECT_EQ(params.hierarchical.clustering.seed, 4u);
  const char* bad[] = {"method: fastest\n", "hierarchical: {max_cluster_pois: 0}\n",
                       "hierarchical: {cluster_size: 9}\n", "milp_max_pois: -1\n",
                       "heuristic: {reference_pois: 0}\n"};
  for (const char* text : bad) {
    SCOPED_TRACE(text);
    PlannerParams p;
    try {
      p.load(ConfigNode::from_string(text, "planner.yaml"));
      ADD_FAILURE() << "accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("planner.yaml"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace swarm::groundstation
