#include "swarm/groundstation/planning_problem.hpp"

#include <cmath>
#include <stdexcept>

namespace swarm::groundstation {

void PlanningProblem::check_consistent() const {
  const std::size_t n = prize.size();
  if (n == 0) throw std::invalid_argument(name + ": a planning problem needs the home node");
  if (poi_ids.size() != n || open_s.size() != n || close_s.size() != n || service_s.size() != n ||
      travel_s.rows() != static_cast<Eigen::Index>(n) ||
      travel_s.cols() != static_cast<Eigen::Index>(n)) {
    throw std::invalid_argument(name + ": per-node arrays and the travel matrix differ in size");
  }
  if (!std::isfinite(start_time_s) || !std::isfinite(deadline_s)) {
    throw std::invalid_argument(name + ": start time and deadline must be finite");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(prize[i]) || prize[i] < 0.0 || !std::isfinite(open_s[i]) ||
        !std::isfinite(close_s[i]) || !std::isfinite(service_s[i]) || service_s[i] < 0.0) {
      throw std::invalid_argument(name + ": node " + std::to_string(i) +
                                  " has a negative or non-finite prize, window or service time");
    }
  }
  if (!travel_s.allFinite() || (travel_s.array() < 0.0).any()) {
    throw std::invalid_argument(name + ": travel times must be finite and non-negative");
  }
}

}  // namespace swarm::groundstation
