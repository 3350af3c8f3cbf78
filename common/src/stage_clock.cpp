#include "swarm/common/stage_clock.hpp"

#include <algorithm>
#include <stdexcept>

namespace swarm {

StageClock::StageClock(std::vector<std::string> names)
    : names_(std::move(names)), seconds_(names_.size(), 0.0), since_(Clock::now()) {
  if (names_.empty()) throw std::invalid_argument("StageClock needs at least one stage");
}

void StageClock::enter(std::size_t stage) {
  if (stage >= names_.size()) return;  // a loop-time call: ignore a bad id rather than throw
  const Clock::time_point now = Clock::now();
  seconds_[running_] += std::chrono::duration<double>(now - since_).count();
  running_ = stage;
  since_ = now;
}

void StageClock::attribute(std::size_t stage, double seconds) {
  if (stage >= names_.size() || !(seconds > 0.0)) return;
  // Out of the running stage, whose elapsed time is added when it ends.
  seconds_[running_] -= seconds;
  seconds_[stage] += seconds;
}

void StageClock::restart() {
  std::fill(seconds_.begin(), seconds_.end(), 0.0);
  since_ = Clock::now();
}

std::vector<StageUsage> StageClock::totals() const {
  std::vector<double> s = seconds_;
  s[running_] += std::chrono::duration<double>(Clock::now() - since_).count();
  std::vector<StageUsage> out;
  for (std::size_t i = 0; i < names_.size(); ++i) out.push_back({names_[i], s[i]});
  return out;
}

}  // namespace swarm
