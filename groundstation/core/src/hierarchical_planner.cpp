#include "swarm/groundstation/hierarchical_planner.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <numeric>
#include <string>

#include "swarm/groundstation/dssr_bound.hpp"
#include "swarm/groundstation/heuristic.hpp"
#include "swarm/groundstation/milp_solver.hpp"
#include "swarm/groundstation/planner.hpp"
#include "swarm/groundstation/reachability.hpp"
#include "swarm/groundstation/tour_evaluation.hpp"

namespace swarm::groundstation {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Upper limits accepted from configuration; beyond them a value is a typo.
constexpr double kMaxTimeLimitS = 24.0 * 3600.0;  // one day [s]
// Sub-problems stay within the sizes the exact method was measured on (up to
// 127 POIs, groundstation/README.md) [-].
constexpr int kMaxClusterPois = 127;
constexpr double kMaxWeight = 1.0e6;     // [-]
constexpr int kMaxRounds = 1'000'000;    // [-]
constexpr int kMaxLabels = 100'000'000;  // ~6 GB of labels [-]
constexpr int kMaxNodes = 100'000'000;   // hours of branch and bound [-]
// A sub-problem gets at least this much time, even when the overall limit
// is spent, so that its exact solve can at least install its incumbent [s].
constexpr double kMinimumSubproblemS = 0.5;
// Prizes closer than this are equal (bound closes the gap) [-].
constexpr double kPrizeTolerance = 1e-6;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// How much time a cluster may use (see the header, step 3).
enum class SlotPolicy { kWindows, kPrizeShare };

const char* slot_policy_name(SlotPolicy policy) {
  return policy == SlotPolicy::kWindows ? "windows" : "prize-share";
}

// The sub-problem of one cluster: node 0 is a virtual depot at `from` (the
// last visit so far, or home) left at `depart_s`; the tour may end at any
// member (zero-cost return to the virtual depot) by `slot_end_s`.
PlanningProblem make_subproblem(const PlanningProblem& p, const Reachability& reach,
                                const std::vector<int>& members, int from, double depart_s,
                                double slot_end_s) {
  const int k = static_cast<int>(members.size());
  PlanningProblem sub;
  sub.name = p.name + " (cluster)";
  sub.start_time_s = depart_s;
  sub.deadline_s = slot_end_s;
  sub.poi_ids.push_back(0);
  sub.prize.push_back(0.0);
  sub.open_s.push_back(depart_s);
  sub.close_s.push_back(slot_end_s);
  sub.service_s.push_back(0.0);
  for (int node : members) {
    // Latest start of service that still gets the swarm home in time.
    const double home_by = p.deadline_s - p.service_s[node] - p.travel_s(node, 0);
    sub.poi_ids.push_back(p.poi_ids[node]);
    sub.prize.push_back(p.prize[node]);
    sub.open_s.push_back(p.open_s[node]);
    sub.close_s.push_back(std::min({p.close_s[node], reach.latest_s[node], home_by}));
    sub.service_s.push_back(p.service_s[node]);
  }
  sub.travel_s = Eigen::MatrixXd::Zero(k + 1, k + 1);
  for (int a = 0; a < k; ++a) {
    sub.travel_s(0, a + 1) = p.travel_s(from, members[a]);
    for (int b = 0; b < k; ++b) sub.travel_s(a + 1, b + 1) = p.travel_s(members[a], members[b]);
  }
  return sub;
}

struct Construction {
  std::vector<int> tour;
  double prize = 0.0;
  double travel_s = 0.0;
  int subproblems_proven = 0;
  int subproblems = 0;
};

// The wall-clock guard of the whole hierarchical solve.
struct Budget {
  Clock::time_point t0;
  double limit_s = 0.0;  // whole hierarchical solve [s]
};

// Step 3 for one slot policy: the clusters in `order`, one sub-problem each.
Construction construct(const PlanningProblem& p, const Reachability& reach,
                       const std::vector<std::vector<int>>& clusters, const std::vector<int>& order,
                       SlotPolicy policy, const PlannerParams& params, Budget& budget) {
  Construction out;
  std::vector<double> cluster_prize(clusters.size(), 0.0);
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    for (int node : clusters[c]) cluster_prize[c] += p.prize[node];
  }
  double prize_left = 0.0;
  for (int c : order) prize_left += cluster_prize[c];

  PlannerParams sub_params = params;
  sub_params.method = PlanningMethod::kExact;
  sub_params.progress_log = false;
  sub_params.dssr = params.hierarchical.subproblem_dssr;
  sub_params.milp_max_nodes = params.hierarchical.subproblem_max_nodes;
  for (int c : order) {
    const TourEvaluation so_far = evaluate_tour(p, out.tour);
    const int from = out.tour.empty() ? 0 : out.tour.back();
    const double depart_s =
        out.tour.empty() ? p.start_time_s : so_far.service_start_s.back() + p.service_s[from];
    // All the time the cluster's windows allow ...
    double slot_end_s = -kInfinity;
    for (int node : clusters[c]) {
      slot_end_s = std::max(slot_end_s, reach.latest_s[node] + p.service_s[node]);
    }
    slot_end_s = std::min(slot_end_s, p.deadline_s);
    // ... or, under the prize-share policy, a share of the time left.
    if (policy == SlotPolicy::kPrizeShare && prize_left > 0.0) {
      const double share = cluster_prize[c] / prize_left;
      slot_end_s = std::min(slot_end_s, depart_s + share * (p.deadline_s - depart_s));
    }
    prize_left -= cluster_prize[c];
    if (!(slot_end_s > depart_s)) continue;

    // The node budget ends the sub-problem; the wall limits only guard.
    const double remaining_s = budget.limit_s - seconds_since(budget.t0);
    sub_params.time_limit_s = std::min(params.hierarchical.subproblem_time_limit_s,
                                       std::max(kMinimumSubproblemS, remaining_s));
    const PlanningProblem sub = make_subproblem(p, reach, clusters[c], from, depart_s, slot_end_s);
    const PlanResult solved = plan_exact(sub, sub_params);
    ++out.subproblems;
    out.subproblems_proven += solved.prize_optimal ? 1 : 0;
    std::vector<int> extended = out.tour;
    for (int sub_node : solved.tour_nodes) extended.push_back(clusters[c][sub_node - 1]);
    // The window and home-return tightening make this hold; the check keeps
    // a round-off surprise from ever producing an infeasible tour.
    if (evaluate_tour(p, extended).feasible) out.tour = std::move(extended);
  }
  const TourEvaluation eval = evaluate_tour(p, out.tour);
  out.prize = eval.prize;
  out.travel_s = eval.travel_time_s;
  return out;
}

std::string cluster_sizes(const std::vector<std::vector<int>>& clusters) {
  std::string s;
  for (const auto& c : clusters) s += (s.empty() ? "" : "/") + std::to_string(c.size());
  return s;
}

}  // namespace

void HierarchicalParams::load(const ConfigNode& node) {
  node.read("max_cluster_pois", clustering.max_cluster_pois, Bounds<int>{1, kMaxClusterPois});
  node.read("window_weight", clustering.window_weight, Bounds<double>{0.0, kMaxWeight});
  node.read("time_order_weight", time_order_weight, Bounds<double>{0.0, kMaxWeight});
  node.read("subproblem_max_nodes", subproblem_max_nodes, Bounds<int>{1, kMaxNodes});
  node.read("subproblem_time_limit_s", subproblem_time_limit_s,
            Bounds<double>{0.0, kMaxTimeLimitS});
  node.read("use_lp_bound", use_lp_bound);
  int labels = static_cast<int>(bound_dssr.max_labels_per_pass);
  node.read("bound_labels_per_pass", labels, Bounds<int>{1, kMaxLabels});
  bound_dssr.max_labels_per_pass = static_cast<std::size_t>(labels);
  node.read("bound_max_passes", bound_dssr.max_passes, Bounds<int>{0, kMaxRounds});
  labels = static_cast<int>(subproblem_dssr.max_labels_per_pass);
  node.read("subproblem_labels_per_pass", labels, Bounds<int>{1, kMaxLabels});
  subproblem_dssr.max_labels_per_pass = static_cast<std::size_t>(labels);
  node.read("subproblem_max_passes", subproblem_dssr.max_passes, Bounds<int>{0, kMaxRounds});
  unsigned seed = static_cast<unsigned>(clustering.seed);
  node.read("seed", seed);
  clustering.seed = seed;
  improvement.search.seed = seed;
  node.read("improvement_rounds", improvement.max_rounds, Bounds<int>{0, kMaxRounds});
  node.read("ils_iterations", improvement.search.iterations, Bounds<int>{0, kMaxRounds});
  node.read("ils_max_no_improvement", improvement.search.max_no_improvement,
            Bounds<int>{1, kMaxRounds});
  node.reject_unknown_keys();
  validate();
}

void HierarchicalParams::validate() const {
  if (clustering.max_cluster_pois < 1 || clustering.max_cluster_pois > kMaxClusterPois) {
    throw ConfigError("planner.hierarchical: max_cluster_pois must be in [1, " +
                      std::to_string(kMaxClusterPois) + "]");
  }
  if (subproblem_max_nodes < 1) {
    throw ConfigError("planner.hierarchical: subproblem_max_nodes must be at least 1");
  }
  if (!(subproblem_time_limit_s > 0.0)) {
    throw ConfigError("planner.hierarchical: subproblem_time_limit_s must be positive");
  }
  if (improvement.search.max_no_improvement < 1) {
    throw ConfigError("planner.hierarchical: ils_max_no_improvement must be at least 1");
  }
}

std::vector<int> route_clusters(const PlanningProblem& p, const Reachability& reach,
                                const std::vector<std::vector<int>>& clusters,
                                const HierarchicalParams& params) {
  const int k = static_cast<int>(clusters.size());
  std::vector<int> medoid(k, 0);
  std::vector<double> centre_s(k, 0.0);
  for (int c = 0; c < k; ++c) {
    double best = kInfinity;
    double weight = 0.0;
    for (int a : clusters[c]) {
      double sum = 0.0;
      for (int b : clusters[c]) sum += 0.5 * (p.travel_s(a, b) + p.travel_s(b, a));
      if (sum < best) {
        best = sum;
        medoid[c] = a;
      }
      const double w = std::max(p.prize[a], 0.0);
      centre_s[c] += w * 0.5 * (reach.earliest_s[a] + reach.latest_s[a]);
      weight += w;
    }
    centre_s[c] = weight > 0.0 ? centre_s[c] / weight : 0.0;
  }
  std::vector<int> order(k);
  std::iota(order.begin(), order.end(), 0);
  if (k <= 1) return order;
  // Fallback for many clusters: by window centre.
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return centre_s[a] < centre_s[b]; });
  if (k > kMaxExactClusterRoute) return order;

  const auto leg = [&](int a, int b) {
    return p.travel_s(medoid[a], medoid[b]) +
           params.time_order_weight * std::max(0.0, centre_s[a] - centre_s[b]);
  };
  // Held-Karp over subsets: cost[S][last] of leaving home, visiting S, ending at last.
  const std::size_t subsets = std::size_t{1} << k;
  std::vector<std::vector<double>> cost(subsets, std::vector<double>(k, kInfinity));
  std::vector<std::vector<int>> parent(subsets, std::vector<int>(k, -1));
  for (int c = 0; c < k; ++c) cost[std::size_t{1} << c][c] = p.travel_s(0, medoid[c]);
  for (std::size_t s = 1; s < subsets; ++s) {
    for (int last = 0; last < k; ++last) {
      if (!(s & (std::size_t{1} << last)) || cost[s][last] == kInfinity) continue;
      for (int next = 0; next < k; ++next) {
        const std::size_t bit = std::size_t{1} << next;
        if (s & bit) continue;
        const double value = cost[s][last] + leg(last, next);
        if (value < cost[s | bit][next]) {
          cost[s | bit][next] = value;
          parent[s | bit][next] = last;
        }
      }
    }
  }
  const std::size_t all = subsets - 1;
  int last = 0;
  double best = kInfinity;
  for (int c = 0; c < k; ++c) {
    const double value = cost[all][c] + p.travel_s(medoid[c], 0);
    if (value < best) {
      best = value;
      last = c;
    }
  }
  order.clear();
  for (std::size_t s = all; last >= 0;) {
    order.push_back(last);
    const int previous = parent[s][last];
    s &= ~(std::size_t{1} << last);
    last = previous;
  }
  std::reverse(order.begin(), order.end());
  return order;
}

PlanResult plan_hierarchical(const PlanningProblem& problem, const PlannerParams& params) {
  const Clock::time_point t0 = Clock::now();
  problem.check_consistent();
  const HierarchicalParams& hp = params.hierarchical;
  const Reachability reach = analyse_reachability(problem);

  // 1-2: cluster and route the clusters.
  const std::vector<std::vector<int>> clusters = cluster_pois(problem, reach, hp.clustering);
  const std::vector<int> order = route_clusters(problem, reach, clusters, hp);
  if (params.progress_log) {
    spdlog::info(
        "planner: hierarchical method on {} POIs: {} clusters of {} POIs (time limit {} s)",
        problem.node_count() - 1, clusters.size(), cluster_sizes(clusters), params.time_limit_s);
  }

  // 3: one construction per slot policy; keep the better.
  Budget budget;
  budget.t0 = t0;
  budget.limit_s = params.time_limit_s;
  Construction best;
  SlotPolicy best_policy = SlotPolicy::kWindows;
  std::string constructions;
  bool first = true;
  for (SlotPolicy policy : {SlotPolicy::kWindows, SlotPolicy::kPrizeShare}) {
    Construction c = construct(problem, reach, clusters, order, policy, params, budget);
    char buf[128];
    std::snprintf(buf, sizeof buf, "%s%s %.6g (%d/%d sub-problems proven)",
                  constructions.empty() ? "" : ", ", slot_policy_name(policy), c.prize,
                  c.subproblems_proven, c.subproblems);
    constructions += buf;
    if (params.progress_log) {
      spdlog::info(
          "planner: construction with {} slots: prize {}, travel {:.1f} s, {}/{} "
          "sub-problems proven, {:.2f} s",
          slot_policy_name(policy), c.prize, c.travel_s, c.subproblems_proven, c.subproblems,
          seconds_since(t0));
    }
    if (first || lexicographically_better(c.prize, c.travel_s, best.prize, best.travel_s)) {
      best = std::move(c);
      best_policy = policy;
    }
    first = false;
  }

  // 4: improvement on the whole tour.
  std::vector<int> tour = improve_tour(problem, reach, best.tour, hp.improvement);
  TourEvaluation eval = evaluate_tour(problem, tour);
  if (!eval.feasible) {  // cannot happen by construction; never return a broken tour
    tour = best.tour;
    eval = evaluate_tour(problem, tour);
  }
  const double improved_prize = eval.prize;
  if (params.progress_log) {
    spdlog::info("planner: improvement: prize {} -> {}, travel {:.1f} s, {:.2f} s", best.prize,
                 eval.prize, eval.travel_time_s, seconds_since(t0));
  }

  // 5: the global bound.
  double bound = 0.0;
  for (int i = 1; i < problem.node_count(); ++i) {
    if (reach.reachable[i]) bound += problem.prize[i];
  }
  std::string bound_text = "reachable prize " + std::to_string(bound);
  const auto adopt = [&](const std::vector<int>& candidate) {
    const TourEvaluation e = evaluate_tour(problem, candidate);
    if (e.feasible &&
        lexicographically_better(e.prize, e.travel_time_s, eval.prize, eval.travel_time_s)) {
      tour = local_search(problem, reach, candidate, hp.improvement.max_rounds);
      eval = evaluate_tour(problem, tour);
    }
  };
  if (params.use_dssr_bound && bound > eval.prize + kPrizeTolerance) {
    const Clock::time_point dssr_t0 = Clock::now();
    const DssrOutcome dssr = dssr_upper_bound(problem, reach, tour, hp.bound_dssr);
    if (dssr.ran) {
      bound = std::min(bound, dssr.upper_bound);
      adopt(dssr.best_tour);
      char buf[128];
      std::snprintf(buf, sizeof buf, ", dssr %.6g (%s, %d passes, %.2f s)", dssr.upper_bound,
                    dssr.proven_optimal ? "proven" : "open", dssr.passes, seconds_since(dssr_t0));
      bound_text += buf;
    }
    if (params.progress_log) {
      spdlog::info("planner: DSSR bound {} ({:.2f} s)", bound, seconds_since(t0));
    }
  }
  if (bound > eval.prize + kPrizeTolerance && hp.use_lp_bound) {
    const Clock::time_point lp_t0 = Clock::now();
    const std::optional<double> lp = lp_prize_bound(problem, reach, bound);
    if (lp) bound = std::min(bound, *lp);
    char buf[96];
    std::snprintf(buf, sizeof buf, ", lp %s (%.2f s)", lp ? std::to_string(*lp).c_str() : "failed",
                  seconds_since(lp_t0));
    bound_text += buf;
    if (params.progress_log) {
      spdlog::info("planner: LP bound {} ({:.2f} s)", lp ? *lp : bound, seconds_since(t0));
    }
  }

  PlanResult result;
  result.tour_nodes = tour;
  for (int node : tour) result.tour_poi_ids.push_back(problem.poi_ids[node]);
  result.arrival_s = eval.arrival_s;
  result.service_start_s = eval.service_start_s;
  result.return_time_s = eval.return_time_s;
  result.prize = eval.prize;
  result.travel_time_s = eval.travel_time_s;
  result.prize_bound = std::max(bound, result.prize);
  result.relative_gap = relative_prize_gap(result.prize, result.prize_bound);
  result.prize_optimal = result.prize >= result.prize_bound - kPrizeTolerance;
  // The travel time of a decomposed tour is never proven minimal.
  result.optimal = result.prize_optimal && (!params.minimize_travel_time || tour.empty());
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "hierarchical: %zu clusters %s; construction %s; kept %s; "
                "improved %.6g; bound: ",
                clusters.size(), cluster_sizes(clusters).c_str(), constructions.c_str(),
                slot_policy_name(best_policy), improved_prize);
  result.method = buf + bound_text;
  result.seconds = seconds_since(t0);
  if (params.progress_log) {
    spdlog::info("planner: hierarchical result: prize {}, bound {}, gap {:.2f} %, {:.2f} s",
                 result.prize, result.prize_bound, 100.0 * result.relative_gap, result.seconds);
  }
  return result;
}

}  // namespace swarm::groundstation
