#include "swarm/exploredmap/background_inserter.hpp"

#include <pthread.h>
#include <sched.h>

#include <utility>

namespace swarm::exploredmap {

BackgroundInserter::BackgroundInserter(ExploredMap& map) : map_(map), worker_([this] { work(); }) {
  sched_param param{};
  param.sched_priority = 0;  // the only priority SCHED_IDLE takes
  idle_priority_ = pthread_setschedparam(worker_.native_handle(), SCHED_IDLE, &param) == 0;
}

BackgroundInserter::~BackgroundInserter() {
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return idle(); });
    stop_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

void BackgroundInserter::submit(const Eigen::Vector3d& sensor_origin,
                                std::vector<Eigen::Vector3d> endpoints) {
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return idle(); });
    queued_ = Scan{sensor_origin, std::move(endpoints)};
  }
  changed_.notify_all();
}

void BackgroundInserter::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return idle(); });
}

void BackgroundInserter::work() {
  for (;;) {
    Scan scan;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [this] { return queued_.has_value() || stop_; });
      if (!queued_) return;  // stop_ with nothing queued
      scan = std::move(*queued_);
      queued_.reset();
      busy_ = true;
    }
    map_.insert_scan(scan.origin, scan.endpoints);
    {
      std::lock_guard lock(mutex_);
      busy_ = false;
    }
    changed_.notify_all();
  }
}

}  // namespace swarm::exploredmap
