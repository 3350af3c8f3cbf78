#include "swarm/groundstation/planner.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>

#include "swarm/groundstation/dssr_bound.hpp"
#include "swarm/groundstation/milp_solver.hpp"
#include "swarm/groundstation/reachability.hpp"
#include "swarm/groundstation/tour_evaluation.hpp"
#include "swarm/groundstation/tour_improvement.hpp"

namespace swarm::groundstation {
namespace {

// Upper limits accepted from configuration; beyond them a value is a typo.
constexpr double kMaxTimeLimitS = 24.0 * 3600.0;  // one day [s]
constexpr int kMaxHeuristicIterations = 10'000'000;
constexpr int kMaxPoiThreshold = 1'000'000;
constexpr int kMaxMilpNodes = 100'000'000;  // hours of branch and bound [-]
constexpr int kMaxRestarts = 10'000;
constexpr int kMaxRounds = 1'000'000;
constexpr int kMaxPasses = 10'000;
// Label and work counts read from YAML (32-bit there); 2^31 labels of about
// 60 B each would be far beyond any memory [-].
constexpr int kMaxCount = 2'000'000'000;
// Prize differences below this are ties [-].
constexpr double kPrizeTolerance = 1e-9;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Reads a positive count (YAML ints are 32-bit here) into a size_t.
void read_count(const ConfigNode& node, const std::string& key, std::size_t& value) {
  int count = static_cast<int>(std::min<std::size_t>(value, kMaxCount));
  node.read(key, count, Bounds<int>{1, kMaxCount});
  value = static_cast<std::size_t>(count);
}

PlanResult fill_result(const PlanningProblem& p, const std::vector<int>& tour) {
  PlanResult r;
  const TourEvaluation eval = evaluate_tour(p, tour);
  r.tour_nodes = tour;
  for (int node : tour) r.tour_poi_ids.push_back(p.poi_ids[node]);
  r.arrival_s = eval.arrival_s;
  r.service_start_s = eval.service_start_s;
  r.return_time_s = eval.return_time_s;
  r.prize = eval.prize;
  r.travel_time_s = eval.travel_time_s;
  return r;
}

}  // namespace

double relative_prize_gap(double prize, double bound) {
  return bound > 0.0 ? std::max(0.0, (bound - prize) / bound) : 0.0;
}

PlanningMethod parse_planning_method(const std::string& name, const std::string& what) {
  if (name == "auto") return PlanningMethod::kAuto;
  if (name == "exact") return PlanningMethod::kExact;
  if (name == "heuristic") return PlanningMethod::kHeuristic;
  if (name == "hierarchical") return PlanningMethod::kHierarchical;
  throw ConfigError(what + ": unknown planning method '" + name +
                    "' (auto, exact, heuristic, hierarchical)");
}

const char* planning_method_name(PlanningMethod method) {
  switch (method) {
    case PlanningMethod::kAuto:
      return "auto";
    case PlanningMethod::kExact:
      return "exact";
    case PlanningMethod::kHeuristic:
      return "heuristic";
    case PlanningMethod::kHierarchical:
      return "hierarchical";
  }
  return "auto";
}

void PlannerParams::load(const ConfigNode& node) {
  node.read("time_limit_s", time_limit_s, Bounds<double>{0.0, kMaxTimeLimitS});
  node.read("milp_max_nodes", milp_max_nodes, Bounds<int>{0, kMaxMilpNodes});
  node.read("relative_gap", relative_gap, Bounds<double>{0.0, 1.0});
  node.read("minimize_travel_time", minimize_travel_time);
  node.read("solver_log", solver_log);
  node.read("use_dssr_bound", use_dssr_bound);
  node.read_enum(
      "method", method,
      std::map<std::string, PlanningMethod>{{"auto", PlanningMethod::kAuto},
                                            {"exact", PlanningMethod::kExact},
                                            {"heuristic", PlanningMethod::kHeuristic},
                                            {"hierarchical", PlanningMethod::kHierarchical}});
  node.read("exact_threshold_pois", exact_threshold_pois, Bounds<int>{0, kMaxPoiThreshold});
  node.read("milp_max_pois", milp_max_pois, Bounds<int>{0, kMaxPoiThreshold});
  node.read("progress_log", progress_log);
  if (auto h = node.optional_child("heuristic")) {
    h->read("iterations", heuristic.iterations, Bounds<int>{0, kMaxHeuristicIterations});
    h->read("max_no_improvement", heuristic.max_no_improvement,
            Bounds<int>{1, kMaxHeuristicIterations});
    unsigned seed = static_cast<unsigned>(heuristic.seed);
    h->read("seed", seed);
    heuristic.seed = seed;
    h->read("restarts", heuristic_method.restarts, Bounds<int>{1, kMaxRestarts});
    h->read("improvement_rounds", heuristic_method.improvement_rounds, Bounds<int>{0, kMaxRounds});
    read_count(*h, "bound_labels_per_pass", heuristic_method.bound_dssr.max_labels_per_pass);
    read_count(*h, "bound_max_labels", heuristic_method.bound_dssr.max_total_labels);
    read_count(*h, "bound_max_work", heuristic_method.bound_dssr.max_work);
    h->read("reference_pois", heuristic_method.reference_pois, Bounds<int>{1, kMaxPoiThreshold});
    h->reject_unknown_keys();
  }
  if (auto d = node.optional_child("dssr")) {
    read_count(*d, "labels_per_pass", dssr.max_labels_per_pass);
    d->read("max_passes", dssr.max_passes, Bounds<int>{1, kMaxPasses});
    read_count(*d, "max_labels", dssr.max_total_labels);
    d->reject_unknown_keys();
  }
  if (auto h = node.optional_child("hierarchical")) hierarchical.load(*h);
  node.reject_unknown_keys();
  validate();
}

void PlannerParams::validate() const {
  if (!(time_limit_s > 0.0)) throw ConfigError("planner: time_limit_s must be positive");
  if (heuristic.max_no_improvement < 1) {
    throw ConfigError("planner: heuristic.max_no_improvement must be at least 1");
  }
  if (milp_max_nodes < 0) throw ConfigError("planner: milp_max_nodes must be non-negative");
  if (exact_threshold_pois < 0) {
    throw ConfigError("planner: exact_threshold_pois must be non-negative");
  }
  if (milp_max_pois < 0) throw ConfigError("planner: milp_max_pois must be non-negative");
  if (heuristic_method.restarts < 1) {
    throw ConfigError("planner: heuristic.restarts must be at least 1");
  }
  if (heuristic_method.reference_pois < 1) {
    throw ConfigError("planner: heuristic.reference_pois must be at least 1");
  }
  hierarchical.validate();
}

PlanningMethod resolve_method(const PlanningProblem& problem, const PlannerParams& params) {
  if (params.method != PlanningMethod::kAuto) return params.method;
  return problem.node_count() - 1 > params.exact_threshold_pois ? PlanningMethod::kHeuristic
                                                                : PlanningMethod::kExact;
}

PlanResult plan_tour(const PlanningProblem& problem, const PlannerParams& params) {
  switch (resolve_method(problem, params)) {
    case PlanningMethod::kHierarchical:
      return plan_hierarchical(problem, params);
    case PlanningMethod::kHeuristic:
      return plan_heuristic(problem, params);
    default:
      return plan_exact(problem, params);
  }
}

namespace {

// The heuristic method's budgets for a problem of `pois` POIs: as configured
// up to reference_pois, scaled down above (counts, so the tour stays
// independent of the machine). The ILS budgets shrink with the square root
// of the size ratio, since fewer rounds cost more tour quality than a
// smaller relaxation budget does; the relaxation's work shrinks with the
// ratio itself.
struct HeuristicBudgets {
  HeuristicParams ils;
  DssrParams bound_dssr;
  double scale = 1.0;  // reference_pois / POIs, at most 1 [-]
};

HeuristicBudgets heuristic_budgets(int pois, const PlannerParams& params) {
  const HeuristicMethodParams& hp = params.heuristic_method;
  HeuristicBudgets out;
  out.scale = pois > hp.reference_pois ? static_cast<double>(hp.reference_pois) / pois : 1.0;
  const auto scaled = [](auto budget, double factor) {
    using T = decltype(budget);
    return std::max(T{1}, static_cast<T>(std::ceil(static_cast<double>(budget) * factor)));
  };
  const double ils_scale = std::sqrt(out.scale);
  out.ils = params.heuristic;
  out.ils.iterations = out.ils.iterations > 0 ? scaled(out.ils.iterations, ils_scale) : 0;
  out.ils.max_no_improvement = scaled(out.ils.max_no_improvement, ils_scale);
  out.bound_dssr = hp.bound_dssr;
  out.bound_dssr.max_work = scaled(out.bound_dssr.max_work, out.scale);
  return out;
}

// The best of `restarts` ILS runs (seeds seed, seed + 1, ...), each polished
// by local search.
std::vector<int> multi_start_tour(const PlanningProblem& problem, const Reachability& reach,
                                  const HeuristicParams& ils, int restarts, int rounds) {
  std::vector<int> best;
  TourEvaluation best_eval = evaluate_tour(problem, best);
  for (int run = 0; run < restarts; ++run) {
    HeuristicParams search = ils;
    search.seed = ils.seed + static_cast<std::uint64_t>(run);
    std::vector<int> tour = iterated_local_search(problem, reach, search);
    tour = local_search(problem, reach, std::move(tour), rounds);
    const TourEvaluation eval = evaluate_tour(problem, tour);
    if (eval.feasible && lexicographically_better(eval.prize, eval.travel_time_s, best_eval.prize,
                                                  best_eval.travel_time_s)) {
      best = std::move(tour);
      best_eval = eval;
    }
  }
  return best;
}

}  // namespace

PlanResult plan_heuristic(const PlanningProblem& problem, const PlannerParams& params) {
  const auto t0 = std::chrono::steady_clock::now();
  problem.check_consistent();
  const int pois = problem.node_count() - 1;
  const HeuristicMethodParams& hp = params.heuristic_method;
  const HeuristicBudgets budgets = heuristic_budgets(pois, params);
  if (params.progress_log) {
    spdlog::info("planner: heuristic method on {} POIs ({} restarts, budget scale {:.3f})", pois,
                 hp.restarts, budgets.scale);
  }
  const Reachability reach = analyse_reachability(problem);
  std::vector<int> best =
      multi_start_tour(problem, reach, budgets.ils, hp.restarts, hp.improvement_rounds);
  TourEvaluation best_eval = evaluate_tour(problem, best);
  const double search_s = seconds_since(t0);
  double bound = 0.0;
  for (int i = 1; i < problem.node_count(); ++i) bound += reach.reachable[i] ? problem.prize[i] : 0;
  char dssr_text[160] = "no dssr";
  if (params.use_dssr_bound && bound > best_eval.prize + kPrizeTolerance) {
    const auto dssr_t0 = std::chrono::steady_clock::now();
    const DssrOutcome dssr = dssr_upper_bound(problem, reach, best, budgets.bound_dssr);
    if (dssr.ran) {
      bound = std::min(bound, dssr.upper_bound);
      const TourEvaluation e = evaluate_tour(problem, dssr.best_tour);
      if (e.feasible && e.prize > best_eval.prize + kPrizeTolerance) {
        best = local_search(problem, reach, dssr.best_tour, hp.improvement_rounds);
        best_eval = evaluate_tour(problem, best);
      }
      std::snprintf(dssr_text, sizeof dssr_text,
                    "dssr(bound %.6g, %s, %d passes, %zu labels, %.3g work, %.2f s)",
                    dssr.upper_bound, dssr.proven_optimal ? "proven" : "open", dssr.passes,
                    dssr.labels, static_cast<double>(dssr.work), seconds_since(dssr_t0));
    }
  }
  PlanResult result = fill_result(problem, best);
  result.prize_bound = std::max(bound, result.prize);
  result.relative_gap = relative_prize_gap(result.prize, result.prize_bound);
  result.prize_optimal = result.prize >= result.prize_bound - kPrizeTolerance;
  // The travel time of a heuristic tour is not proven minimal.
  result.optimal = result.prize_optimal && (!params.minimize_travel_time || best.empty());
  char text[160];
  std::snprintf(text, sizeof text, "heuristic: ils x%d (prize %.6g, %.2f s) + ", hp.restarts,
                result.prize, search_s);
  result.method = text + std::string(dssr_text);
  result.seconds = seconds_since(t0);
  return result;
}

PlanResult plan_exact(const PlanningProblem& problem, const PlannerParams& params) {
  const auto t0 = std::chrono::steady_clock::now();
  problem.check_consistent();
  if (params.progress_log) {
    spdlog::info("planner: exact method on {} POIs (time limit {} s)", problem.node_count() - 1,
                 params.time_limit_s);
  }
  const Reachability reach = analyse_reachability(problem);
  const int pois = problem.node_count() - 1;
  const bool use_milp = pois <= params.milp_max_pois;
  // Without CBC the incumbent is the result unless the relaxation finds a
  // better tour, so it starts from the heuristic method's search.
  std::vector<int> incumbent =
      use_milp ? iterated_local_search(problem, reach, params.heuristic)
               : multi_start_tour(problem, reach, heuristic_budgets(pois, params).ils,
                                  params.heuristic_method.restarts,
                                  params.heuristic_method.improvement_rounds);
  // The DSSR relaxation bounds the prize (often proving the optimum); its
  // bound enters the MILP as the valid inequality sum p_i y_i <= bound.
  std::optional<double> prize_cap;
  std::string method;
  bool proven_by_dssr = false;
  bool dssr_timed_out = false;
  if (params.use_dssr_bound) {
    const auto dssr_t0 = std::chrono::steady_clock::now();
    const auto deadline = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(params.time_limit_s));
    const DssrOutcome dssr = dssr_upper_bound(problem, reach, incumbent, params.dssr, deadline);
    incumbent = dssr.best_tour;
    prize_cap = dssr.upper_bound;
    proven_by_dssr = dssr.proven_optimal;
    dssr_timed_out = dssr.timed_out;
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "dssr(bound %.6g, %s%s%s, %d passes, |crit| %zu, %zu labels, %.3g work, "
                  "%.2f s) + ",
                  dssr.upper_bound, dssr.proven_optimal ? "proven" : "open",
                  dssr.timed_out ? ", time limit" : "",
                  dssr.critical_set_full ? ", critical set full" : "", dssr.passes,
                  dssr.critical_set_size, dssr.labels, static_cast<double>(dssr.work),
                  seconds_since(dssr_t0));
    method = buf;
    if (params.progress_log) {
      spdlog::info("planner: incumbent prize {}, DSSR bound {} ({})", dssr.best_prize,
                   dssr.upper_bound, dssr.proven_optimal ? "proven" : "open");
    }
  }
  const double heuristic_s = seconds_since(t0);

  if (!use_milp || dssr_timed_out) {
    // No CBC: the relaxation's tour and bound are the result. After the
    // time limit CBC is not started at all, since it does not keep short
    // limits (it ran 55 s on a 0.05 s limit on a 100-POI instance).
    PlanResult result = fill_result(problem, incumbent);
    double reachable = 0.0;
    for (int i = 1; i < problem.node_count(); ++i) {
      reachable += reach.reachable[i] ? problem.prize[i] : 0.0;
    }
    result.prize_bound = std::max(prize_cap.value_or(reachable), result.prize);
    result.prize_optimal = proven_by_dssr || result.prize >= result.prize_bound - kPrizeTolerance;
    result.optimal =
        result.prize_optimal && (!params.minimize_travel_time || result.tour_nodes.empty());
    result.relative_gap = relative_prize_gap(result.prize, result.prize_bound);
    const std::string why = use_milp ? std::string("time limit reached")
                                     : std::to_string(pois) + " POIs > milp_max_pois " +
                                           std::to_string(params.milp_max_pois);
    result.method =
        std::string("exact: ") +
        (use_milp ? "ils + " : "ils x" + std::to_string(params.heuristic_method.restarts) + " + ") +
        method + "no milp (" + why + ")";
    result.seconds = seconds_since(t0);
    return result;
  }

  MilpParams milp;
  milp.time_limit_s = std::max(0.0, params.time_limit_s - heuristic_s);
  milp.max_nodes = params.milp_max_nodes;
  milp.relative_gap = params.relative_gap;
  milp.minimize_travel_time = params.minimize_travel_time;
  milp.log = params.solver_log;
  const MilpOutcome outcome = solve_milp(problem, reach, incumbent, milp, prize_cap);

  PlanResult result = fill_result(problem, outcome.tour);
  result.prize_bound = std::max(outcome.prize_phase.bound, result.prize);
  result.prize_optimal = outcome.prize_phase.proven_optimal;
  result.optimal =
      result.prize_optimal && (!params.minimize_travel_time || result.tour_nodes.empty() ||
                               (outcome.travel_phase && outcome.travel_phase->proven_optimal));
  char phases[160];
  std::snprintf(phases, sizeof phases, "milp(prize %.2f s%s%s)", outcome.prize_phase.seconds,
                outcome.travel_phase ? ", travel " : "",
                outcome.travel_phase
                    ? (std::to_string(outcome.travel_phase->seconds).substr(0, 6) + " s").c_str()
                    : "");
  result.relative_gap = relative_prize_gap(result.prize, result.prize_bound);
  result.method = "exact: " + method + phases;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace swarm::groundstation
