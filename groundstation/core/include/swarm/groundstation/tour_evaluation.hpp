// Schedules a given visiting order and checks it against windows and the
// deadline. It is the single definition of "feasible tour" that the solver's
// output, the heuristics and the tests are held to.
#pragma once

#include <string>
#include <vector>

#include "swarm/groundstation/planning_problem.hpp"

namespace swarm::groundstation {

// Slack allowed on windows and the deadline, absorbing LP round-off [s].
inline constexpr double kScheduleToleranceS = 1e-6;

struct TourEvaluation {
  bool feasible = false;
  std::string violation;                // empty when feasible
  std::vector<double> arrival_s;        // per visited node
  std::vector<double> service_start_s;  // per visited node
  double return_time_s = 0.0;
  double prize = 0.0;
  double travel_time_s = 0.0;  // flight time summed over the legs
};

// `tour` lists node indices (1..n) in visiting order, home excluded. Service
// starts as early as the window allows (earliest schedule), which is optimal
// for feasibility since waiting is allowed.
TourEvaluation evaluate_tour(const PlanningProblem& problem, const std::vector<int>& tour);

}  // namespace swarm::groundstation
