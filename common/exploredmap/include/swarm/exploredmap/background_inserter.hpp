// Inserts scans into an ExploredMap on one background thread, so that the
// OctoMap ray casting (about 1.5 ms per scan) runs beside the control loop
// instead of in its tick. Scans enter the map in submission order, one at a
// time, so the map is the same as with ExploredMap::insert_scan called in
// that order: lockstep runs stay deterministic. At most one scan waits or
// runs at a time: submit() blocks while the previous one is unfinished, so
// memory is bounded and a starved worker slows the loop instead of
// falling behind.
//
// The worker runs at the idle scheduling class where the system allows it
// (Linux SCHED_IDLE): it takes only CPU time nothing else wants.
#pragma once

#include <Eigen/Core>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "swarm/exploredmap/explored_map.hpp"

namespace swarm::exploredmap {

class BackgroundInserter {
 public:
  // `map` must outlive the inserter; while the inserter has work, only it
  // touches the map's tree (read it after finish()).
  explicit BackgroundInserter(ExploredMap& map);
  ~BackgroundInserter();  // finishes the queued scan, then stops the worker
  BackgroundInserter(const BackgroundInserter&) = delete;
  BackgroundInserter& operator=(const BackgroundInserter&) = delete;

  // Queues one scan (see ExploredMap::insert_scan) after waiting for the
  // previous one to be inserted.
  void submit(const Eigen::Vector3d& sensor_origin, std::vector<Eigen::Vector3d> endpoints);
  // Waits until every submitted scan is in the map.
  void finish();
  // Whether the worker got the idle scheduling class (false: normal class;
  // the map is the same either way).
  bool idle_priority() const { return idle_priority_; }

 private:
  struct Scan {
    Eigen::Vector3d origin;
    std::vector<Eigen::Vector3d> endpoints;
  };
  void work();
  // Nothing queued or being inserted; call with mutex_ held.
  bool idle() const { return !queued_ && !busy_; }

  ExploredMap& map_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<Scan> queued_;  // guarded by mutex_
  bool busy_ = false;           // a scan is being inserted; guarded by mutex_
  bool stop_ = false;           // guarded by mutex_
  bool idle_priority_ = false;
  std::thread worker_;
};

}  // namespace swarm::exploredmap
