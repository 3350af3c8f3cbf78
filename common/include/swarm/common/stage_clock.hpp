// Wall time a process's loop spends in each of its stages (waiting for
// input, perception, planning, ...), for the usage report
// (process_usage.hpp). The loop marks where each stage begins; the time
// until the next mark is added to that stage. Two steady_clock reads per
// mark: cheap enough for a 100 Hz loop, and never used inside a cost
// function or the simulation itself, so nothing it measures changes what
// is computed.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "swarm/common/process_usage.hpp"

namespace swarm {

class StageClock {
 public:
  using Clock = std::chrono::steady_clock;

  // Stage ids are the indices of `names`; stage 0 runs from construction.
  explicit StageClock(std::vector<std::string> names);

  // Ends the running stage and starts `stage` (an index into the names).
  void enter(std::size_t stage);
  // Moves `seconds` measured inside the running stage to `stage` (e.g. the
  // planner's solve time out of the flight step that ran it).
  void attribute(std::size_t stage, double seconds);

  // Forgets the totals so far (e.g. a start-up phase that is not part of
  // the loop being profiled); the running stage goes on from now.
  void restart();

  // Totals so far (the running stage up to now), in the order of the names.
  std::vector<StageUsage> totals() const;

 private:
  std::vector<std::string> names_;
  std::vector<double> seconds_;
  std::size_t running_ = 0;
  Clock::time_point since_;
};

}  // namespace swarm
