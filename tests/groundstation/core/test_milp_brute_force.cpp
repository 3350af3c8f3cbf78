// The MILP (through CBC) and the whole planner against brute-force
// enumeration on 200 random instances with at most 8 POIs each.
#include <gtest/gtest.h>

#include "random_instances.hpp"
#include "swarm/groundstation/dssr_bound.hpp"
#include "swarm/groundstation/milp_solver.hpp"
#include "swarm/groundstation/planner.hpp"
#include "swarm/groundstation/reachability.hpp"
#include "swarm/groundstation/tour_evaluation.hpp"

namespace swarm::groundstation {
namespace {

using testing::BruteForce;
using testing::independent_schedule;
using testing::random_instance;
using testing::RandomInstanceSpec;

constexpr int kInstances = 200;
constexpr std::uint64_t kSeedBase = 7'000;
// Flight-time totals are compared to this tolerance [s]; the solver works in
// doubles with LP tolerances of 1e-7 and below.
constexpr double kTravelToleranceS = 1e-5;

RandomInstanceSpec spec_for(int k) {
  RandomInstanceSpec spec;
  spec.truncate_travel = (k % 2) == 1;
  return spec;
}

TEST(MilpBruteForce, ColdMilpMatchesEnumeration) {
  for (int k = 0; k < kInstances; ++k) {
    const PlanningProblem p = random_instance(kSeedBase + k, spec_for(k));
    SCOPED_TRACE(p.name + " with " + std::to_string(p.node_count() - 1) + " POIs");
    const auto reference = BruteForce(p).solve();
    const Reachability reach = analyse_reachability(p);
    MilpParams params;
    params.time_limit_s = 30.0;
    const MilpOutcome out = solve_milp(p, reach, {}, params);  // no incumbent: CBC alone
    ASSERT_TRUE(out.prize_phase.proven_optimal);
    double prize = -1.0;
    double travel = -1.0;
    ASSERT_TRUE(independent_schedule(p, out.tour, kScheduleToleranceS, &prize, &travel));
    EXPECT_DOUBLE_EQ(prize, reference.prize);
    EXPECT_NEAR(travel, reference.travel_s, kTravelToleranceS);
    EXPECT_NEAR(out.prize_phase.bound, reference.prize, 1e-6);
  }
}

TEST(MilpBruteForce, PlannerMatchesEnumerationAndReportsOptimal) {
  PlannerParams params;
  params.time_limit_s = 30.0;
  for (int k = 0; k < kInstances; ++k) {
    const PlanningProblem p = random_instance(kSeedBase + k, spec_for(k));
    SCOPED_TRACE(p.name);
    const auto reference = BruteForce(p).solve();
    const PlanResult r = plan_tour(p, params);
    EXPECT_TRUE(r.optimal);
    double prize = -1.0;
    double travel = -1.0;
    ASSERT_TRUE(independent_schedule(p, r.tour_nodes, kScheduleToleranceS, &prize, &travel));
    EXPECT_DOUBLE_EQ(r.prize, reference.prize);
    EXPECT_DOUBLE_EQ(prize, r.prize);
    EXPECT_NEAR(r.travel_time_s, reference.travel_s, kTravelToleranceS);
    EXPECT_NEAR(travel, r.travel_time_s, 1e-9);
    EXPECT_NEAR(r.prize_bound, reference.prize, 1e-6);
    ASSERT_EQ(r.tour_poi_ids.size(), r.tour_nodes.size());
    for (std::size_t i = 0; i < r.tour_nodes.size(); ++i) {
      EXPECT_EQ(r.tour_poi_ids[i], p.poi_ids[r.tour_nodes[i]]);
      EXPECT_GE(r.service_start_s[i], p.open_s[r.tour_nodes[i]] - 1e-9);
      EXPECT_LE(r.service_start_s[i], p.close_s[r.tour_nodes[i]] + kScheduleToleranceS);
    }
    EXPECT_LE(r.return_time_s, p.deadline_s + kScheduleToleranceS);
  }
}

// The heuristic's tours are feasible and never beat the proven optimum.
TEST(MilpBruteForce, HeuristicIsFeasibleAndBounded) {
  for (int k = 0; k < kInstances; ++k) {
    const PlanningProblem p = random_instance(kSeedBase + k, spec_for(k));
    SCOPED_TRACE(p.name);
    const auto reference = BruteForce(p).solve();
    const Reachability reach = analyse_reachability(p);
    const std::vector<int> tour = iterated_local_search(p, reach, HeuristicParams{});
    double prize = -1.0;
    double travel = -1.0;
    ASSERT_TRUE(independent_schedule(p, tour, 0.0, &prize, &travel));
    EXPECT_LE(prize, reference.prize + 1e-9);
  }
}

// Reachability must never remove a node or arc that the optimum uses.
TEST(MilpBruteForce, ReachabilityKeepsOptimalTours) {
  for (int k = 0; k < kInstances; ++k) {
    const PlanningProblem p = random_instance(kSeedBase + k, spec_for(k));
    SCOPED_TRACE(p.name);
    const auto reference = BruteForce(p).solve();
    const Reachability reach = analyse_reachability(p);
    int previous = 0;
    for (int v : reference.tour) {
      EXPECT_TRUE(reach.reachable[v]);
      EXPECT_TRUE(reach.arc[previous][v]);
      previous = v;
    }
    if (!reference.tour.empty()) {
      EXPECT_TRUE(reach.arc[previous][0]);
    }
  }
}

// The DSSR relaxation's bound is never below the optimum, and when it claims
// optimality its tour has the optimal prize. Run from an empty incumbent and
// from the heuristic's, with a tiny label budget too (bound must stay valid).
TEST(MilpBruteForce, DssrBoundIsValidAndItsOptimaAreExact) {
  int proven = 0;
  for (int k = 0; k < kInstances; ++k) {
    const PlanningProblem p = random_instance(kSeedBase + k, spec_for(k));
    SCOPED_TRACE(p.name);
    const auto reference = BruteForce(p).solve();
    const Reachability reach = analyse_reachability(p);
    const std::vector<int> heuristic = iterated_local_search(p, reach, HeuristicParams{});
    for (const std::vector<int>& start : {std::vector<int>{}, heuristic}) {
      for (std::size_t budget : {std::size_t{20}, std::size_t{1'000'000}}) {
        DssrParams params;
        params.max_labels_per_pass = budget;
        const DssrOutcome out = dssr_upper_bound(p, reach, start, params);
        ASSERT_TRUE(out.ran);
        EXPECT_GE(out.upper_bound, reference.prize - 1e-9);
        double prize = -1.0;
        double travel = -1.0;
        ASSERT_TRUE(independent_schedule(p, out.best_tour, kScheduleToleranceS, &prize, &travel));
        EXPECT_DOUBLE_EQ(prize, out.best_prize);
        if (out.proven_optimal) {
          EXPECT_DOUBLE_EQ(out.best_prize, reference.prize);
          EXPECT_DOUBLE_EQ(out.upper_bound, reference.prize);
          ++proven;
        }
      }
    }
  }
  EXPECT_GT(proven, kInstances);  // the large budget proves most instances
}

}  // namespace
}  // namespace swarm::groundstation
