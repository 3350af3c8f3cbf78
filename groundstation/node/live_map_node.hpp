// The ground station's live explored map over DDS: a reader of
// swarm/map_update (every UAV's partition, each sample validated by the DDS
// layer) on its own thread, which fuses the samples into a LiveExploredMap
// (groundstation_core) and writes it as an OctoMap .bt file on request
// (request_write, e.g. from SIGUSR1) and when the mission ends (finish).
// The mission loop never waits for it: the thread has its own waitset, and
// the DispatchNode only shares its participant.
#pragma once

#include <atomic>
#include <cstdint>
#include <set>
#include <string>
#include <thread>

#include "swarm/dds/entities.hpp"
#include "swarm/exploredmap/explored_map.hpp"
#include "swarm/groundstation/live_explored_map.hpp"

namespace swarm::groundstation {

class LiveMapNode {
 public:
  // Subscribes in `participant` (which must outlive this) to the updates
  // of `uav_ids` and starts the thread; `path` is the file it writes.
  LiveMapNode(const dds::Participant& participant, std::set<std::uint16_t> uav_ids,
              const dds::SampleLimits& limits, const exploredmap::ExploredMapParams& map,
              const LiveMapParams& params, std::string path);
  ~LiveMapNode();  // stops the thread without writing
  LiveMapNode(const LiveMapNode&) = delete;
  LiveMapNode& operator=(const LiveMapNode&) = delete;

  // Thread-safe and non-blocking: the thread writes the file at its next
  // wake-up.
  void request_write();
  // Fuses what has arrived, writes the file, logs the summary line and
  // stops the thread. Returns false when the file could not be written.
  bool finish();

 private:
  void work();
  void stop_thread();  // joins the thread once; later calls do nothing
  void take();
  // Writes to a temporary file and renames it over `path_`, so that a
  // reader of the file never sees half a map; logs the result.
  bool write(const char* why);

  std::string path_;
  dds::Topic<swarm_msgs_MapUpdate> topic_;
  dds::Reader<swarm_msgs_MapUpdate> reader_;
  dds::GuardCondition wake_;
  dds::WaitSet waitset_;
  LiveExploredMap map_;  // only the thread touches it while it runs
  std::atomic<bool> write_requested_{false};
  std::atomic<bool> stop_{false};
  std::uint64_t writes_ = 0;  // the thread's, then finish()'s
  std::thread worker_;
};

}  // namespace swarm::groundstation
