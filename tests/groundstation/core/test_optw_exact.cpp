// The exact method (bounded bidirectional DSSR) and the heuristic method
// against an independent brute force on seeded random instances, and the
// exact method against the published optima of public benchmark instances.
#include <gtest/gtest.h>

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
// (budgets are counts, not time).
TEST(OptwHeuristic, FeasibleBoundedAndDeterministic) {
  for (int k = 0; k < kInstances; k += 2) {
    const PlanningProblem p = random_instance(kSeedBase + k, spec_for(k));
    SCOPED_TRACE(p.name);
    const auto reference = BruteForce(p).solve();
    PlannerParams params;
    params.progress_log = false;
    params.method = PlanningMethod::kHeuristic;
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
