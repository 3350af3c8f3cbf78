#include "swarm/groundstation/milp_solver.hpp"

#include <CbcModel.hpp>
#include <CbcSolver.hpp>
#include <CoinPackedMatrix.hpp>
#include <CoinPackedVector.hpp>
#include <OsiClpSolverInterface.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "swarm/groundstation/tour_evaluation.hpp"

namespace swarm::groundstation {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// A binary is taken as 1 above this value when reading CBC's solution [-].
constexpr double kBinaryThreshold = 0.5;
// Relative slack on the phase-2 prize floor, absorbing LP round-off [-].
constexpr double kPrizeFloorRelativeSlack = 1e-9;
// Relative slack added to an LP bound so that the simplex's primal and dual
// tolerances (1e-7) cannot make it cut off the true optimum [-].
constexpr double kLpBoundRelativeSlack = 1e-7;
// Big-M coefficients smaller than this are treated as non-binding [s].
constexpr double kNegligibleBigMS = 1e-9;
// CBC is given at least this much time for a phase, even when the budget is
// spent, so that it can at least install the incumbent [s].
constexpr double kMinimumPhaseSeconds = 0.05;

struct Arc {
  int from = 0;
  int to = 0;
};

// The column layout and rows of the model; phase 2 adds one row and swaps
// the objective.
class OrienteeringModel {
 public:
  OrienteeringModel(const PlanningProblem& p, const Reachability& r) : p_(p), r_(r) {
    const int n = p.node_count();
    visit_col_.assign(n, -1);
    time_col_.assign(n, -1);
    for (int i = 1; i < n; ++i) {
      if (!r.reachable[i]) continue;
      visit_col_[i] = add_column(0.0, 1.0, true, "y_" + std::to_string(i));
    }
    arc_col_.assign(n, std::vector<int>(n, -1));
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        if (!r.arc[i][j]) continue;
        arc_col_[i][j] =
            add_column(0.0, 1.0, true, "x_" + std::to_string(i) + "_" + std::to_string(j));
        arcs_.push_back({i, j});
      }
    }
    for (int i = 1; i < n; ++i) {
      if (!r.reachable[i]) continue;
      time_col_[i] = add_column(r.earliest_s[i], std::max(r.earliest_s[i], r.latest_s[i]), false,
                                "t_" + std::to_string(i));
    }
    add_rows();
  }

  int column_count() const { return static_cast<int>(lower_.size()); }

  // Loads the model into `solver` with the phase's objective.
  void load(OsiClpSolverInterface& solver, bool travel_objective, std::optional<double> prize_cap,
            std::optional<double> prize_floor) const {
    std::vector<double> objective(lower_.size(), 0.0);
    if (travel_objective) {
      for (const Arc& a : arcs_) objective[arc_col_[a.from][a.to]] = p_.travel_s(a.from, a.to);
    } else {
      // CBC minimizes: the negated prize.
      for (int i = 1; i < p_.node_count(); ++i) {
        if (visit_col_[i] >= 0) objective[visit_col_[i]] = -p_.prize[i];
      }
    }
    CoinPackedMatrix matrix(false, 0, 0);
    matrix.setDimensions(0, column_count());
    std::vector<double> row_lower = row_lower_;
    std::vector<double> row_upper = row_upper_;
    for (const CoinPackedVector& row : rows_) matrix.appendRow(row);
    if (prize_cap || prize_floor) {
      CoinPackedVector row;
      for (int i = 1; i < p_.node_count(); ++i) {
        if (visit_col_[i] >= 0 && p_.prize[i] != 0.0) row.insert(visit_col_[i], p_.prize[i]);
      }
      matrix.appendRow(row);
      row_lower.push_back(prize_floor ? *prize_floor : -kInfinity);
      row_upper.push_back(prize_cap ? *prize_cap : kInfinity);
    }
    solver.loadProblem(matrix, lower_.data(), upper_.data(), objective.data(), row_lower.data(),
                       row_upper.data());
    for (int c = 0; c < column_count(); ++c) {
      if (integer_[c]) solver.setInteger(c);
      solver.setColName(c, names_[c]);
    }
  }

  // Column values of a tour, for CBC's MIP start.
  std::vector<std::pair<std::string, double>> start_values(const std::vector<int>& tour) const {
    std::vector<double> value(lower_.size(), 0.0);
    for (int c = 0; c < column_count(); ++c) value[c] = integer_[c] ? 0.0 : lower_[c];
    const TourEvaluation eval = evaluate_tour(p_, tour);
    int previous = 0;
    for (std::size_t k = 0; k < tour.size(); ++k) {
      const int node = tour[k];
      value[visit_col_[node]] = 1.0;
      value[arc_col_[previous][node]] = 1.0;
      value[time_col_[node]] =
          std::clamp(eval.service_start_s[k], lower_[time_col_[node]], upper_[time_col_[node]]);
      previous = node;
    }
    if (!tour.empty()) value[arc_col_[previous][0]] = 1.0;
    std::vector<std::pair<std::string, double>> out;
    out.reserve(value.size());
    for (int c = 0; c < column_count(); ++c) out.emplace_back(names_[c], value[c]);
    return out;
  }

  // True if every leg of the tour is a column of the model.
  bool representable(const std::vector<int>& tour) const {
    int previous = 0;
    for (int node : tour) {
      if (node <= 0 || node >= p_.node_count() || arc_col_[previous][node] < 0) return false;
      previous = node;
    }
    return tour.empty() || arc_col_[previous][0] >= 0;
  }

  // Follows the x_ij = 1 legs from home.
  std::vector<int> extract_tour(const double* solution) const {
    std::vector<int> tour;
    int current = 0;
    const int n = p_.node_count();
    for (int steps = 0; steps < n; ++steps) {
      int next = -1;
      for (int j = 0; j < n; ++j) {
        const int c = arc_col_[current][j];
        if (c >= 0 && solution[c] > kBinaryThreshold) {
          next = j;
          break;
        }
      }
      if (next <= 0) break;
      tour.push_back(next);
      current = next;
    }
    return tour;
  }

 private:
  int add_column(double lo, double hi, bool integer, std::string name) {
    lower_.push_back(lo);
    upper_.push_back(hi);
    integer_.push_back(integer);
    names_.push_back(std::move(name));
    return static_cast<int>(lower_.size()) - 1;
  }
  void add_row(CoinPackedVector row, double lo, double hi) {
    rows_.push_back(std::move(row));
    row_lower_.push_back(lo);
    row_upper_.push_back(hi);
  }

  void add_rows() {
    const int n = p_.node_count();
    // Home: at most one departure, returns equal departures.
    {
      CoinPackedVector out_row, balance;
      for (int j = 1; j < n; ++j) {
        if (arc_col_[0][j] >= 0) {
          out_row.insert(arc_col_[0][j], 1.0);
          balance.insert(arc_col_[0][j], 1.0);
        }
      }
      for (int i = 1; i < n; ++i) {
        if (arc_col_[i][0] >= 0) balance.insert(arc_col_[i][0], -1.0);
      }
      add_row(out_row, -kInfinity, 1.0);
      add_row(balance, 0.0, 0.0);
    }
    // Degrees of each POI.
    for (int i = 1; i < n; ++i) {
      if (visit_col_[i] < 0) continue;
      CoinPackedVector out_row, in_row;
      for (int j = 0; j < n; ++j) {
        if (arc_col_[i][j] >= 0) out_row.insert(arc_col_[i][j], 1.0);
        if (arc_col_[j][i] >= 0) in_row.insert(arc_col_[j][i], 1.0);
      }
      out_row.insert(visit_col_[i], -1.0);
      in_row.insert(visit_col_[i], -1.0);
      add_row(out_row, 0.0, 0.0);
      add_row(in_row, 0.0, 0.0);
    }
    // Time propagation with per-arc big-M.
    for (const Arc& a : arcs_) {
      const int x = arc_col_[a.from][a.to];
      const double leg = std::max(Reachability::leg_cost(p_, a.from, a.to), kMinimumLegS);
      if (a.from == 0) {
        // T_j >= start + t_0j when x_0j = 1.
        const double needed = p_.start_time_s + leg;
        const double slack = needed - r_.earliest_s[a.to];
        if (slack <= kNegligibleBigMS) continue;
        CoinPackedVector row;
        row.insert(time_col_[a.to], -1.0);
        row.insert(x, slack);
        add_row(row, -kInfinity, -r_.earliest_s[a.to]);
      } else if (a.to == 0) {
        // T_i + s_i + t_i0 <= deadline when x_i0 = 1.
        const double big_m = r_.latest_s[a.from] + leg - p_.deadline_s;
        if (big_m <= kNegligibleBigMS) continue;
        CoinPackedVector row;
        row.insert(time_col_[a.from], 1.0);
        row.insert(x, big_m);
        add_row(row, -kInfinity, r_.latest_s[a.from]);
      } else {
        // T_i - T_j + M x_ij <= M - leg.
        const double big_m = r_.latest_s[a.from] + leg - r_.earliest_s[a.to];
        if (big_m <= kNegligibleBigMS) continue;
        CoinPackedVector row;
        row.insert(time_col_[a.from], 1.0);
        row.insert(time_col_[a.to], -1.0);
        row.insert(x, big_m);
        add_row(row, -kInfinity, big_m - leg);
      }
    }
    // Duration knapsack: service plus flight cannot exceed the horizon.
    {
      CoinPackedVector row;
      for (const Arc& a : arcs_) {
        const double leg = Reachability::leg_cost(p_, a.from, a.to);
        if (leg > 0.0) row.insert(arc_col_[a.from][a.to], leg);
      }
      add_row(row, -kInfinity, p_.deadline_s - p_.start_time_s);
    }
    // 2-cycles and incompatible pairs.
    for (int i = 1; i < n; ++i) {
      if (visit_col_[i] < 0) continue;
      for (int j = i + 1; j < n; ++j) {
        if (visit_col_[j] < 0) continue;
        if (!r_.compatible(i, j)) {
          CoinPackedVector row;
          row.insert(visit_col_[i], 1.0);
          row.insert(visit_col_[j], 1.0);
          add_row(row, -kInfinity, 1.0);
          continue;
        }
        if (arc_col_[i][j] >= 0 && arc_col_[j][i] >= 0) {
          for (int endpoint : {i, j}) {
            CoinPackedVector row;
            row.insert(arc_col_[i][j], 1.0);
            row.insert(arc_col_[j][i], 1.0);
            row.insert(visit_col_[endpoint], -1.0);
            add_row(row, -kInfinity, 0.0);
          }
        }
      }
    }
  }

  const PlanningProblem& p_;
  const Reachability& r_;
  std::vector<int> visit_col_, time_col_;
  std::vector<std::vector<int>> arc_col_;
  std::vector<Arc> arcs_;
  std::vector<double> lower_, upper_;
  std::vector<bool> integer_;
  std::vector<std::string> names_;
  std::vector<CoinPackedVector> rows_;
  std::vector<double> row_lower_, row_upper_;
};

// CbcMain1's progress callback; the planner does not interrupt CBC.
int no_callback(CbcModel* /*model*/, int /*where_from*/) { return 0; }

struct PhaseRequest {
  bool travel_objective = false;
  std::optional<double> prize_cap;
  std::optional<double> prize_floor;
  double seconds = 0.0;
  int max_nodes = 0;  // 0: no node limit
  double relative_gap = 0.0;
  bool log = false;
};

MilpPhaseOutcome run_phase(const PlanningProblem& p, const OrienteeringModel& model,
                           const std::vector<int>& incumbent, const PhaseRequest& request) {
  const auto t0 = std::chrono::steady_clock::now();
  MilpPhaseOutcome out;
  OsiClpSolverInterface solver;
  model.load(solver, request.travel_objective, request.prize_cap, request.prize_floor);
  CbcModel cbc(solver);
  CbcSolverUsefulData data;
  data.noPrinting_ = !request.log;
  data.useSignalHandler_ = false;
  CbcMain0(cbc, data);
  if (!request.log) cbc.setLogLevel(0);
  if (model.representable(incumbent)) cbc.setMIPStart(model.start_values(incumbent));
  const std::string seconds = std::to_string(std::max(request.seconds, kMinimumPhaseSeconds));
  const std::string gap = std::to_string(request.relative_gap);
  const std::string log_level = request.log ? "1" : "0";
  // CBC measures -sec in CPU time unless told otherwise; the planner's limit
  // is wall-clock time (the machine's cores are shared).
  std::vector<const char*> argv = {"swarm_planner", "-log",    log_level.c_str(),
                                   "-timeMode",     "elapsed", "-sec",
                                   seconds.c_str(), "-ratio",  gap.c_str()};
  const std::string max_nodes = std::to_string(request.max_nodes);
  if (request.max_nodes > 0) {
    argv.push_back("-maxNodes");
    argv.push_back(max_nodes.c_str());
  }
  argv.push_back("-solve");
  argv.push_back("-quit");
  CbcMain1(static_cast<int>(argv.size()), argv.data(), cbc, no_callback, data);

  const double* solution = cbc.bestSolution();
  if (solution != nullptr) {
    std::vector<int> tour = model.extract_tour(solution);
    const TourEvaluation eval = evaluate_tour(p, tour);
    if (eval.feasible) {
      out.has_solution = true;
      out.tour = std::move(tour);
      out.objective = request.travel_objective ? eval.travel_time_s : eval.prize;
    }
  }
  const double best_possible = cbc.getBestPossibleObjValue();
  out.proven_optimal = out.has_solution && cbc.isProvenOptimal();
  if (request.travel_objective) {
    out.bound = out.proven_optimal ? out.objective : best_possible;
  } else {
    out.bound = out.proven_optimal ? out.objective : -best_possible;
  }
  // An infeasible model proves that no tour beats the empty one (phase 1).
  if (!request.travel_objective && cbc.isProvenInfeasible()) {
    out.has_solution = true;
    out.tour.clear();
    out.objective = 0.0;
    out.bound = 0.0;
    out.proven_optimal = true;
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace

MilpOutcome solve_milp(const PlanningProblem& problem, const Reachability& reach,
                       const std::vector<int>& incumbent, const MilpParams& params,
                       std::optional<double> prize_cap) {
  MilpOutcome out;
  bool any_prize = false;
  for (int i = 1; i < problem.node_count(); ++i) {
    any_prize = any_prize || (reach.reachable[i] && problem.prize[i] > 0.0);
  }
  if (!any_prize) {
    // Nothing worth flying to: staying home is optimal for both objectives.
    out.prize_phase.has_solution = true;
    out.prize_phase.proven_optimal = true;
    return out;
  }
  const OrienteeringModel model(problem, reach);
  const TourEvaluation incumbent_eval = evaluate_tour(problem, incumbent);
  const std::vector<int> start = incumbent_eval.feasible ? incumbent : std::vector<int>{};

  const double start_prize = incumbent_eval.feasible ? incumbent_eval.prize : 0.0;
  if (prize_cap && !start.empty() &&
      start_prize >= *prize_cap - kPrizeFloorRelativeSlack * std::max(1.0, *prize_cap)) {
    // The incumbent already meets the external bound: phase 1 has nothing
    // to prove, and CBC would only spend its presolve re-proving it.
    out.prize_phase.has_solution = true;
    out.prize_phase.tour = start;
    out.prize_phase.objective = start_prize;
    out.prize_phase.bound = start_prize;
    out.prize_phase.proven_optimal = true;
  } else {
    PhaseRequest prize_request;
    prize_request.prize_cap = prize_cap;
    prize_request.seconds = params.time_limit_s;
    prize_request.max_nodes = params.max_nodes;
    prize_request.relative_gap = params.relative_gap;
    prize_request.log = params.log;
    out.prize_phase = run_phase(problem, model, start, prize_request);
  }
  // Keep the better of CBC's tour and the incumbent.
  out.tour = start;
  double best_prize = incumbent_eval.feasible ? incumbent_eval.prize : 0.0;
  if (out.prize_phase.has_solution && out.prize_phase.objective >= best_prize) {
    out.tour = out.prize_phase.tour;
    best_prize = out.prize_phase.objective;
  }
  if (out.prize_phase.proven_optimal) out.prize_phase.bound = out.prize_phase.objective;
  if (prize_cap) out.prize_phase.bound = std::min(out.prize_phase.bound, *prize_cap);

  if (!params.minimize_travel_time || !out.prize_phase.proven_optimal || out.tour.empty()) {
    return out;
  }
  PhaseRequest travel_request;
  travel_request.travel_objective = true;
  travel_request.prize_floor = best_prize - kPrizeFloorRelativeSlack * std::max(1.0, best_prize);
  travel_request.seconds = params.time_limit_s - out.prize_phase.seconds;
  travel_request.max_nodes = params.max_nodes;
  travel_request.relative_gap = params.relative_gap;
  travel_request.log = params.log;
  MilpPhaseOutcome travel = run_phase(problem, model, out.tour, travel_request);
  const TourEvaluation current = evaluate_tour(problem, out.tour);
  if (travel.has_solution) {
    const TourEvaluation candidate = evaluate_tour(problem, travel.tour);
    if (candidate.prize >= best_prize - kPrizeFloorRelativeSlack * std::max(1.0, best_prize) &&
        candidate.travel_time_s <= current.travel_time_s) {
      out.tour = travel.tour;
    }
  }
  out.travel_phase = travel;
  return out;
}

std::optional<double> lp_prize_bound(const PlanningProblem& problem, const Reachability& reach,
                                     std::optional<double> prize_cap) {
  bool any_prize = false;
  for (int i = 1; i < problem.node_count(); ++i) {
    any_prize = any_prize || (reach.reachable[i] && problem.prize[i] > 0.0);
  }
  if (!any_prize) return 0.0;
  const OrienteeringModel model(problem, reach);
  OsiClpSolverInterface solver;
  model.load(solver, false, prize_cap, std::nullopt);
  solver.messageHandler()->setLogLevel(0);
  solver.initialSolve();
  if (!solver.isProvenOptimal()) return std::nullopt;
  // CBC minimizes the negated prize; the slack covers the LP's tolerances.
  const double bound = -solver.getObjValue();
  return bound + kLpBoundRelativeSlack * std::max(1.0, std::abs(bound));
}

}  // namespace swarm::groundstation
