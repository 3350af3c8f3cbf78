#include "swarm/groundstation/tour_evaluation.hpp"

#include <algorithm>
#include <sstream>

namespace swarm::groundstation {

TourEvaluation evaluate_tour(const PlanningProblem& problem, const std::vector<int>& tour) {
  TourEvaluation out;
  const int n = problem.node_count();
  std::vector<bool> seen(n, false);
  double clock_s = problem.start_time_s;
  int previous = 0;
  for (int node : tour) {
    if (node <= 0 || node >= n) {
      out.violation = "node index " + std::to_string(node) + " out of range";
      return out;
    }
    if (seen[node]) {
      out.violation = "node " + std::to_string(node) + " visited twice";
      return out;
    }
    seen[node] = true;
    const double leg_s = problem.travel_s(previous, node);
    const double arrival_s = clock_s + leg_s;
    const double start_s = std::max(arrival_s, problem.open_s[node]);
    if (start_s > problem.close_s[node] + kScheduleToleranceS) {
      std::ostringstream msg;
      msg << "service at node " << node << " would start at " << start_s
          << " s, after its window closes at " << problem.close_s[node] << " s";
      out.violation = msg.str();
      return out;
    }
    out.travel_time_s += leg_s;
    out.prize += problem.prize[node];
    out.arrival_s.push_back(arrival_s);
    out.service_start_s.push_back(start_s);
    clock_s = start_s + problem.service_s[node];
    previous = node;
  }
  const double home_leg_s = tour.empty() ? 0.0 : problem.travel_s(previous, 0);
  out.travel_time_s += home_leg_s;
  out.return_time_s = clock_s + home_leg_s;
  if (out.return_time_s > problem.deadline_s + kScheduleToleranceS) {
    std::ostringstream msg;
    msg << "return home at " << out.return_time_s << " s exceeds the deadline "
        << problem.deadline_s << " s";
    out.violation = msg.str();
    return out;
  }
  out.feasible = true;
  return out;
}

}  // namespace swarm::groundstation
