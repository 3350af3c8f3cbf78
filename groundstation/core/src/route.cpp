#include "route.hpp"

#include <algorithm>

namespace swarm::groundstation::detail {

Route::Route(const PlanningProblem& p, std::vector<int> visits)
    : p_(&p), visits_(std::move(visits)) {
  reschedule();
}

double Route::insertion_shift(int node, std::size_t pos) const {
  const int before = pos == 0 ? 0 : visits_[pos - 1];
  const int after = pos == visits_.size() ? 0 : visits_[pos];
  const double depart_before = start_[pos] + p_->service_s[before];
  const double arrival = depart_before + p_->travel_s(before, node);
  const double start = std::max(arrival, p_->open_s[node]);
  if (start > p_->close_s[node]) return kInfeasible;
  const double new_arrival_after = start + p_->service_s[node] + p_->travel_s(node, after);
  const double shift = new_arrival_after - arrival_[pos + 1];
  if (shift > wait_[pos + 1] + max_shift_[pos + 1]) return kInfeasible;
  return shift;
}

void Route::insert(int node, std::size_t pos) {
  visits_.insert(visits_.begin() + static_cast<std::ptrdiff_t>(pos), node);
  reschedule();
}

void Route::erase(std::size_t first, std::size_t count) {
  const auto begin = visits_.begin() + static_cast<std::ptrdiff_t>(first);
  visits_.erase(begin, begin + static_cast<std::ptrdiff_t>(count));
  reschedule();
}

void Route::assign(std::vector<int> visits) {
  visits_ = std::move(visits);
  reschedule();
}

void Route::reschedule() {
  const std::size_t m = visits_.size();
  arrival_.assign(m + 2, 0.0);
  start_.assign(m + 2, 0.0);
  wait_.assign(m + 2, 0.0);
  max_shift_.assign(m + 2, 0.0);
  start_[0] = arrival_[0] = p_->start_time_s;
  feasible_ = true;
  prize_ = 0.0;
  travel_ = 0.0;
  int previous = 0;
  for (std::size_t k = 1; k <= m + 1; ++k) {
    const int node = k <= m ? visits_[k - 1] : 0;
    const double leg = p_->travel_s(previous, node);
    travel_ += leg;
    arrival_[k] = start_[k - 1] + p_->service_s[previous] + leg;
    if (k <= m) {
      start_[k] = std::max(arrival_[k], p_->open_s[node]);
      wait_[k] = start_[k] - arrival_[k];
      if (start_[k] > p_->close_s[node]) feasible_ = false;
      prize_ += p_->prize[node];
    } else {
      start_[k] = arrival_[k];
      if (arrival_[k] > p_->deadline_s) feasible_ = false;
    }
    previous = node;
  }
  if (m == 0) travel_ = 0.0;  // staying home flies nothing
  max_shift_[m + 1] = p_->deadline_s - arrival_[m + 1];
  for (std::size_t k = m; k >= 1; --k) {
    const int node = visits_[k - 1];
    max_shift_[k] = std::min(p_->close_s[node] - start_[k], wait_[k + 1] + max_shift_[k + 1]);
  }
}

}  // namespace swarm::groundstation::detail
