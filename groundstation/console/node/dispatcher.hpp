// swarm-console's dispatch: flies the mission editor's plan through the
// ground station's own dispatch node (groundstation::DispatchNode: publish
// the mission, EXECUTE once every agent holds it, follow it to the end) on a
// thread of its own, so the console keeps observing and serving meanwhile.
// One dispatch at a time. With a run directory each dispatch writes the
// ground station's mission report there (DispatchNode::run's report).
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "dispatch_node.hpp"
#include "swarm/common/scenario.hpp"
#include "swarm/common/shutdown.hpp"
#include "swarm/console/state_channel.hpp"

namespace swarm::console {

class Dispatcher {
 public:
  // `run_dir`: where the mission reports go (an existing directory), or
  // empty for none.
  Dispatcher(Scenario scenario, groundstation::DispatchParams params, uint32_t domain_id,
             ShutdownSignal& shutdown, StateChannel& channel, std::string run_dir);
  // Stops a running dispatch (its node ends as interrupted) and joins it.
  ~Dispatcher();
  Dispatcher(const Dispatcher&) = delete;
  Dispatcher& operator=(const Dispatcher&) = delete;

  // Starts flying `route` as `mission` (its mission_id set by the caller).
  // An empty string when started, else why not (one is still running).
  std::string start(groundstation::MissionConfig mission, groundstation::TimedRoute route);
  bool running() const { return running_.load(); }

 private:
  void run(groundstation::MissionConfig mission, groundstation::TimedRoute route);
  // The report file of mission `id`: report.md in the run directory, as the
  // ground station names it, unless one is there already (an earlier
  // dispatch's, or a ground station's), then report-mission-ID.md; empty
  // without a run directory.
  std::string report_path(uint32_t id) const;

  Scenario scenario_;
  groundstation::DispatchParams params_;
  uint32_t domain_id_;
  ShutdownSignal& shutdown_;
  StateChannel& channel_;
  std::string run_dir_;
  std::atomic<bool> running_{false};
  bool stop_ = false;  // guarded by mutex_: the destructor asked a starting node to stop
  std::mutex mutex_;   // guards node_ and thread_
  groundstation::DispatchNode* node_ = nullptr;  // while one runs, for the stop
  std::thread thread_;
};

}  // namespace swarm::console
