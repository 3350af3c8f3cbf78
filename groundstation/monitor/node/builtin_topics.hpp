// Readers of Cyclone DDS's built-in discovery topics (DCPSParticipant,
// DCPSPublication, DCPSSubscription) and the heartbeat reader's status
// listener. These need the C API directly (common/dds has no wrapper for
// them); the types here keep it in one place. Handles are owned by the
// participant, like every swarm::dds entity: deleting it deletes them.
#pragma once

#include <dds/dds.h>

#include <functional>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "swarm/dds/entities.hpp"
#include "swarm/monitor/inputs.hpp"

namespace swarm::monitor {

// "0110f2d1.a4e3b2c1.00000001.000001c1": a GUID as four 32-bit groups.
std::string guid_text(const dds_guid_t& guid);

// The request-offered policies of a QoS object; unset policies take the DDS
// defaults of the endpoint kind (writers default to reliable, readers to
// best-effort).
EndpointQos endpoint_qos(const dds_qos_t* qos, bool is_writer);

class ParticipantDiscovery {
 public:
  explicit ParticipantDiscovery(const dds::Participant& participant);
  // Takes what discovery learnt since the last call. Returns the number of
  // samples taken or a negative DDS return code; never throws.
  int take(const std::function<void(const ParticipantInput&)>& on_alive,
           const std::function<void(const std::string& guid)>& on_gone);

 private:
  dds_entity_t reader_ = 0;
  std::string self_guid_;
};

class EndpointDiscovery {
 public:
  // `writers`: DCPSPublication, else DCPSSubscription.
  EndpointDiscovery(const dds::Participant& participant, bool writers);
  int take(const std::function<void(const EndpointInput&)>& on_alive,
           const std::function<void(const std::string& guid)>& on_gone);

 private:
  dds_entity_t reader_ = 0;
  bool writers_;
};

// Collects liveliness changes and missed deadlines of readers. Installed on
// the participant before any reader exists (a listener set on a reader after
// its creation misses the first matches, which happen within milliseconds);
// Cyclone passes the readers' statuses up to it. Cyclone calls it from its
// own threads; the events wait here, under a mutex, until the monitor's loop
// drains them. Must outlive the participant (declare it before).
class ReaderStatusListener {
 public:
  ReaderStatusListener() = default;
  ReaderStatusListener(const ReaderStatusListener&) = delete;
  ReaderStatusListener& operator=(const ReaderStatusListener&) = delete;

  // Installs the listener on `entity` (the participant); throws
  // dds::DdsError on failure.
  void attach(dds_entity_t entity);
  // Moves the events of `reader` into the vectors; drops the others'.
  void drain(dds_entity_t reader, std::vector<LivelinessInput>& liveliness,
             std::vector<DeadlineMissInput>& deadlines);

 private:
  static void on_liveliness_changed(dds_entity_t reader,
                                    const dds_liveliness_changed_status_t status, void* self);
  static void on_deadline_missed(dds_entity_t reader,
                                 const dds_requested_deadline_missed_status_t status, void* self);

  std::mutex mutex_;
  std::vector<std::pair<dds_entity_t, LivelinessInput>> liveliness_;
  std::vector<std::pair<dds_entity_t, DeadlineMissInput>> deadlines_;
};

// Status of one of the monitor's own readers (matches, incompatible QoS).
// Negative DDS return codes leave the fields at zero.
void read_reader_status(dds_entity_t reader, OwnReaderStatus& status);

}  // namespace swarm::monitor
