// The exact method (bounded bidirectional DSSR) and the heuristic method
// against an independent brute force on seeded random instances, and the
// exact method against the published optima of public benchmark instances.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "random_instances.hpp"
#include "swarm/groundstation/benchmark_io.hpp"
#include "swarm/groundstation/dssr_bound.hpp"
#include "swarm/groundstation/heuristic.hpp"
#include "swarm/groundstation/planner.hpp"
#include "swarm/groundstation/reachability.hpp"
#include "swarm/groundstation/tour_evaluation.hpp"

namespace swarm::groundstation {
namespace {

using testing::BruteForce;
using testing::independent_schedule;
using testing::random_instance;
using testing::RandomInstanceSpec;

const std::string kData = GS_TEST_DATA_DIR;
constexpr int kInstances = 150;
constexpr std::uint64_t kSeedBase = 24'000;
constexpr double kPrizeTolerance = 1e-9;

// Solomon-style truncation on odd seeds, zero service on every third (then
// co-located or near POIs chain cheaply and the relaxation repeats them),
// nine POIs on some so that the critical set has to grow.
RandomInstanceSpec spec_for(int k) {
  RandomInstanceSpec spec;
  spec.truncate_travel = (k % 2) == 1;
  spec.min_pois = k % 5 == 0 ? 9 : 3;
  spec.max_pois = 9;
  spec.area_m = (k % 3) == 0 ? 40.0 : 100.0;
  return spec;
}

// The relaxation's claims against enumeration, in both variants: the bound
// is never below the optimum, a claimed optimum is the optimum, and the tour
// returned is feasible by an independent schedule. A tiny label budget must
// leave a valid bound too.
TEST(OptwExact, BidirectionalDssrMatchesBruteForce) {
  int proven = 0;
  int runs = 0;
  for (int k = 0; k < kInstances; ++k) {
    const PlanningProblem p = random_instance(kSeedBase + k, spec_for(k));
    SCOPED_TRACE(p.name + " with " + std::to_string(p.node_count() - 1) + " POIs");
    const auto reference = BruteForce(p).solve();
    const Reachability reach = analyse_reachability(p);
    for (bool bidirectional : {true, false}) {
      for (std::size_t budget : {std::size_t{30}, std::size_t{1'000'000}}) {
        DssrParams params;
        params.bidirectional = bidirectional;
        params.max_labels_per_pass = budget;
        const DssrOutcome out = dssr_upper_bound(p, reach, {}, params);
        ASSERT_TRUE(out.ran);
        ++runs;
        EXPECT_GE(out.upper_bound, reference.prize - kPrizeTolerance);
        double prize = -1.0;
        double travel = -1.0;
        ASSERT_TRUE(independent_schedule(p, out.best_tour, kScheduleToleranceS, &prize, &travel));
        EXPECT_DOUBLE_EQ(prize, out.best_prize);
        if (budget > 100) {
          // With the full budget these small instances are always settled.
          EXPECT_TRUE(out.proven_optimal);
        }
        if (out.proven_optimal) {
          EXPECT_DOUBLE_EQ(out.best_prize, reference.prize);
          EXPECT_DOUBLE_EQ(out.upper_bound, reference.prize);
          ++proven;
        }
      }
    }
  }
  EXPECT_GT(proven, runs / 2);
}

// `p` with `decoys` POIs put before its own, which no tour can reach (their
// windows open after the deadline): the relaxation's labels must then hold
// critical nodes with large indices, and the exact method runs without CBC
// above milp_max_pois POIs. Its optimum is the optimum of `p`.
PlanningProblem with_decoys(const PlanningProblem& p, int decoys) {
  const int n = p.node_count() + decoys;
  PlanningProblem out;
  out.name = p.name + "+decoys";
  out.start_time_s = p.start_time_s;
  out.deadline_s = p.deadline_s;
  const auto original = [&](int v) { return v == 0 ? 0 : v - decoys; };  // -1..: decoy
  out.travel_s.resize(n, n);
  for (int v = 0; v < n; ++v) {
    const int o = original(v);
    const bool decoy = o <= 0 && v != 0;
    out.poi_ids.push_back(decoy ? static_cast<std::uint32_t>(10'000 + v) : p.poi_ids[o]);
    out.prize.push_back(decoy ? 1.0 : p.prize[o]);
    out.open_s.push_back(decoy ? p.deadline_s + 1.0 : p.open_s[o]);
    out.close_s.push_back(decoy ? p.deadline_s + 2.0 : p.close_s[o]);
    out.service_s.push_back(decoy ? 0.0 : p.service_s[o]);
    for (int w = 0; w < n; ++w) {
      const int ow = original(w);
      const bool decoy_w = ow <= 0 && w != 0;
      out.travel_s(v, w) = decoy || decoy_w ? 1.0 : p.travel_s(o, ow);
    }
  }
  return out;
}

// Problems of 210 nodes, whose critical POIs have indices above 200: the
// relaxation (critical sets in compact bits) and the exact
// method without CBC agree with the brute force of the instance without its
// decoys, and the relaxation has to grow its critical set on some of them.
TEST(OptwExact, LargeProblemsMatchBruteForce) {
  constexpr int kDecoys = 200;
  int grew = 0;
  for (int k = 0; k < kInstances; k += 5) {
    const PlanningProblem small = random_instance(kSeedBase + k, spec_for(k));
    const PlanningProblem p = with_decoys(small, kDecoys);
    SCOPED_TRACE(p.name);
    const auto reference = BruteForce(small).solve();
    const DssrOutcome out = dssr_upper_bound(p, analyse_reachability(p), {}, DssrParams{});
    EXPECT_TRUE(out.proven_optimal);
    EXPECT_DOUBLE_EQ(out.best_prize, reference.prize);
    EXPECT_DOUBLE_EQ(out.upper_bound, reference.prize);
    grew += out.critical_set_size > 0 ? 1 : 0;
    PlannerParams params;
    params.progress_log = false;
    params.minimize_travel_time = false;
    ASSERT_GT(p.node_count() - 1, params.milp_max_pois);
    const PlanResult r = plan_exact(p, params);
    EXPECT_TRUE(r.prize_optimal) << r.method;
    EXPECT_NE(r.method.find("no milp"), std::string::npos) << r.method;
    EXPECT_DOUBLE_EQ(r.prize, reference.prize);
    double prize = -1.0;
    double travel = -1.0;
    EXPECT_TRUE(independent_schedule(p, r.tour_nodes, kScheduleToleranceS, &prize, &travel));
    EXPECT_DOUBLE_EQ(prize, reference.prize);
  }
  EXPECT_GT(grew, 0);
}

// A deadline that has passed stops the relaxation at once with a valid
// bound (never below a feasible tour's prize, here the heuristic's) and a
// feasible tour, on Cordeau's largest instance (288 POIs).
TEST(OptwExact, DeadlineStopsTheRelaxationWithAValidBound) {
  const PlanningProblem p = read_toptw(kData + "/optw/pr10.txt");
  const Reachability reach = analyse_reachability(p);
  HeuristicParams search;
  search.iterations = 200;
  const std::vector<int> tour = iterated_local_search(p, reach, search);
  const double tour_prize = evaluate_tour(p, tour).prize;
  const DssrOutcome out = dssr_upper_bound(p, reach, tour, DssrParams{}, DssrClock::now());
  EXPECT_TRUE(out.timed_out);
  EXPECT_FALSE(out.proven_optimal);
  EXPECT_EQ(out.passes, 1);
  EXPECT_GE(out.upper_bound, tour_prize);
  EXPECT_GE(out.best_prize, tour_prize);
  double prize = -1.0;
  double travel = -1.0;
  EXPECT_TRUE(independent_schedule(p, out.best_tour, kScheduleToleranceS, &prize, &travel));
}

// The exact method on pr02 (96 POIs; its relaxation needs about 2 * 10^9
// label comparisons, several seconds, to prove it) under a 0.3 s limit:
// the relaxation stops at the limit, CBC is not started, and the bound stays
// valid (not below the heuristic method's prize).
TEST(OptwExact, TimeLimitStopsTheExactMethodWithAValidBound) {
  const PlanningProblem p = read_toptw(kData + "/optw/pr02.txt");
  PlannerParams params;
  params.progress_log = false;
  params.minimize_travel_time = false;
  params.time_limit_s = 0.3;
  const PlanResult r = plan_exact(p, params);
  EXPECT_NE(r.method.find("no milp (time limit reached)"), std::string::npos) << r.method;
  EXPECT_FALSE(r.prize_optimal) << r.method;
  params.method = PlanningMethod::kHeuristic;
  const PlanResult h = plan_tour(p, params);
  EXPECT_GE(r.prize_bound, h.prize);
  EXPECT_LE(r.prize, r.prize_bound);
  double prize = -1.0;
  double travel = -1.0;
  EXPECT_TRUE(independent_schedule(p, r.tour_nodes, kScheduleToleranceS, &prize, &travel));
  EXPECT_DOUBLE_EQ(prize, r.prize);
}

// The planner's exact method reports optimal exactly when the brute force
// agrees, and its tour is feasible by the independent schedule.
TEST(OptwExact, ExactMethodIsOptimalOnRandomInstances) {
  for (int k = 0; k < kInstances; k += 3) {
    const PlanningProblem p = random_instance(kSeedBase + k, spec_for(k));
    SCOPED_TRACE(p.name);
    const auto reference = BruteForce(p).solve();
    PlannerParams params;
    params.progress_log = false;
    params.minimize_travel_time = false;
    const PlanResult r = plan_exact(p, params);
    EXPECT_TRUE(r.prize_optimal) << r.method;
    EXPECT_DOUBLE_EQ(r.prize, reference.prize);
    double prize = -1.0;
    double travel = -1.0;
    EXPECT_TRUE(independent_schedule(p, r.tour_nodes, kScheduleToleranceS, &prize, &travel));
  }
}

// The heuristic method: feasible, never above the optimum, its bound never
// below it, "prize optimal" only when it is, and the same tour on a rerun
// (budgets are counts, not time), also with its budgets scaled down (a
// reference size below the instance's).
TEST(OptwHeuristic, FeasibleBoundedAndDeterministic) {
  for (int k = 0; k < kInstances; k += 2) {
    const PlanningProblem p = random_instance(kSeedBase + k, spec_for(k));
    SCOPED_TRACE(p.name);
    const auto reference = BruteForce(p).solve();
    PlannerParams params;
    params.progress_log = false;
    params.method = PlanningMethod::kHeuristic;
    if (k % 4 == 2) params.heuristic_method.reference_pois = 2;
    const PlanResult a = plan_tour(p, params);
    const PlanResult b = plan_tour(p, params);
    double prize = -1.0;
    double travel = -1.0;
    ASSERT_TRUE(independent_schedule(p, a.tour_nodes, kScheduleToleranceS, &prize, &travel));
    EXPECT_DOUBLE_EQ(prize, a.prize);
    EXPECT_LE(a.prize, reference.prize + kPrizeTolerance);
    EXPECT_GE(a.prize_bound, reference.prize - kPrizeTolerance);
    if (a.prize_optimal) {
      EXPECT_DOUBLE_EQ(a.prize, reference.prize);
    }
    EXPECT_EQ(a.tour_nodes, b.tour_nodes);
    EXPECT_EQ(a.prize_bound, b.prize_bound);
  }
}

struct PublishedOptimum {
  const char* file;  // under tests/data/groundstation/optw
  double prize;
};

// Published optima (Righini & Salani 2009; the 50-customer values as listed
// in ../shared/benchmarks/README.md). Each is proven in well under a second.
constexpr PublishedOptimum kPublished[] = {
    {"50_c101.txt", 270}, {"50_r101.txt", 126}, {"50_rc101.txt", 180}, {"pr01.txt", 308},
    {"c101.txt", 320},    {"r101.txt", 198},    {"rc101.txt", 219},
};

TEST(OptwExact, ProvesThePublishedOptima) {
  for (const PublishedOptimum& inst : kPublished) {
    SCOPED_TRACE(inst.file);
    const PlanningProblem p = read_toptw(kData + "/optw/" + inst.file);
    PlannerParams params;
    params.progress_log = false;
    params.minimize_travel_time = false;
    const PlanResult r = plan_exact(p, params);
    EXPECT_TRUE(r.prize_optimal) << r.method;
    EXPECT_DOUBLE_EQ(r.prize, inst.prize) << r.method;
    EXPECT_DOUBLE_EQ(r.prize_bound, inst.prize);
    double prize = -1.0;
    double travel = -1.0;
    EXPECT_TRUE(independent_schedule(p, r.tour_nodes, kScheduleToleranceS, &prize, &travel));
    EXPECT_DOUBLE_EQ(prize, inst.prize);
  }
}

}  // namespace
}  // namespace swarm::groundstation
