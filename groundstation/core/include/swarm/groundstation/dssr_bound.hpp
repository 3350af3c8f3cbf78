// Upper bounds (and often the optimum) of the orienteering problem with time
// windows by dynamic programming with decremental state-space relaxation
// (Righini & Salani, "New dynamic programming algorithms for the resource
// constrained elementary shortest path problem", Networks 51(3), 2008;
// applied to the OPTW in Computers & OR 36(4), 2009).
//
// Labels (node, service start, prize, visited subset of the critical set Θ)
// are extended in time order with Pareto dominance. Nodes outside Θ may
// repeat, so each completed pass yields a valid upper bound; nodes that the
// best path repeats join Θ and the pass is redone, until the best path is
// elementary (then it is optimal) or the label budget runs out. Labels whose
// prize plus an optimistic completion cannot beat the incumbent are pruned,
// which keeps the bound valid: max(incumbent, best surviving path).
// Bounded bidirectional search: passes alternate between the problem and its
// time reversal (paths from home backwards); each pass takes its completion
// bounds from the surviving labels of the last pass in the other direction,
// which tightens with every pass. The label budgets (not a clock) bound the
// work, so results are reproducible; an optional deadline (for callers with
// a time limit) stops the passes early with the bound of the last complete
// one.
//
// The labels' visited sets hold the critical nodes only, numbered in the
// order they joined, in the narrowest bit set that fits: the problem's size
// is not limited, only the critical set's (kDssrMaxCritical nodes; beyond
// that the relaxation stops with the last complete pass's bound).
#pragma once

#include <chrono>
#include <cstddef>
#include <optional>
#include <vector>

#include "swarm/groundstation/planning_problem.hpp"
#include "swarm/groundstation/reachability.hpp"

namespace swarm::groundstation {

// Largest critical set the labels hold (bits of the widest visited set).
inline constexpr std::size_t kDssrMaxCritical = 1024;

using DssrClock = std::chrono::steady_clock;

struct DssrParams {
  std::size_t max_labels_per_pass = 1'500'000;  // memory bound, ~60 B per label [-]
  int max_passes = 40;                          // passes, both directions counted [-]
  // All passes together; bounds the work (about 1 s per 2 million labels
  // on one core of the reference machine) [-].
  std::size_t max_total_labels = 30'000'000;
  // Label comparisons (dominance checks) and insertions over all passes:
  // the count that tracks the run time, since a pass with long label lists
  // per node costs far more than its label count says (1.4 to 5 * 10^8
  // per second measured on the 2-core reference machine, loaded by other
  // jobs to different degrees) [-].
  std::size_t max_work = 10'000'000'000;  // about a minute
  // Alternate directions with completion bounds from the other one; false:
  // forward passes with the reachable-prize bound only.
  bool bidirectional = true;
  // When the passes end without a proof: one more forward pass over
  // elementary paths keeping at most this many labels per node (the
  // highest prizes), for a better tour; 0: none. It has a work budget of
  // its own, max_work. Skipped on problems of more than kDssrMaxCritical
  // POIs and after the deadline [-].
  std::size_t beam_width = 0;
};

struct DssrOutcome {
  bool ran = false;                // the relaxation ran (always, on a consistent problem)
  bool proven_optimal = false;     // best_tour (or the incumbent) is optimal
  bool timed_out = false;          // a pass stopped at the deadline
  bool critical_set_full = false;  // stopped: the critical set would exceed kDssrMaxCritical
  double upper_bound = 0.0;        // valid upper bound on the prize (when ran)
  std::vector<int> best_tour;      // best elementary tour seen (may be empty)
  double best_prize = 0.0;
  int passes = 0;
  std::size_t critical_set_size = 0;
  std::size_t labels = 0;  // labels created over all passes
  std::size_t work = 0;    // label comparisons and insertions over all passes
};

// `incumbent` must be feasible (may be empty). With a `deadline` the passes
// also stop when it passes (the result then depends on the machine's speed).
DssrOutcome dssr_upper_bound(const PlanningProblem& problem, const Reachability& reach,
                             const std::vector<int>& incumbent, const DssrParams& params,
                             std::optional<DssrClock::time_point> deadline = std::nullopt);

}  // namespace swarm::groundstation
