// Liveliness and deadline reports of one reader, from a Cyclone DDS
// listener (header only). Cyclone calls the listener on its own threads; the
// reports queue under a mutex until the node's loop drains them.
//
// A liveliness change names the writer (publication handle): map it to a UAV
// through the publication_handle of that writer's samples. A missed deadline
// names the instance: map it through the samples' instance_handle.
//
// Cyclone merges status changes raised while the previous ones wait to be
// reported: one call can then carry the changes of several writers (two
// agents killed together lose their leases in the same instant) but names
// only the last of them. A report therefore keeps the counts: alive() says
// which way the named writer went only when the counts describe one writer,
// and alive_total lets the reader find the losses that were not named.
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "swarm/dds/error.hpp"

namespace swarm::dds {

struct LivelinessReport {
  dds_instance_handle_t writer = 0;  // publication handle of the last writer that changed
  int32_t alive_change = 0;          // change of the reader's alive writer count
  int32_t not_alive_change = 0;      // change of its not-alive writer count
  uint32_t alive_total = 0;          // alive writers after the change

  // true: the named writer regained (or first asserted) liveliness; false:
  // it lost it, or went away alive. nullopt: the counts do not describe a
  // single writer's change (merged reports), so the direction of the named
  // one is unknown.
  std::optional<bool> alive() const {
    if (alive_change == 1 && (not_alive_change == 0 || not_alive_change == -1)) return true;
    if (alive_change == -1 && (not_alive_change == 0 || not_alive_change == 1)) return false;
    if (alive_change == 0 && not_alive_change == -1) return false;  // a lost writer went away
    return std::nullopt;
  }
};

struct DeadlineReport {
  dds_instance_handle_t instance = 0;
};

class StatusListener {
 public:
  StatusListener() = default;
  StatusListener(const StatusListener&) = delete;
  StatusListener& operator=(const StatusListener&) = delete;

  // Installs the listener on `reader`; throws DdsError (start-up only). The
  // listener must outlive the reader (declare it before the participant).
  void attach(dds_entity_t reader) {
    struct Deleter {
      void operator()(dds_listener_t* l) const { dds_delete_listener(l); }
    };
    std::unique_ptr<dds_listener_t, Deleter> l(dds_create_listener(this));
    if (!l) throw DdsError("create status listener", DDS_RETCODE_OUT_OF_RESOURCES);
    dds_lset_liveliness_changed(l.get(), &StatusListener::on_liveliness);
    dds_lset_requested_deadline_missed(l.get(), &StatusListener::on_deadline);
    // Cyclone copies the listener; ours is freed on return.
    check(dds_set_listener(reader, l.get()), "set a status listener");
  }

  // Moves the reports received so far into the vectors (appends).
  void drain(std::vector<LivelinessReport>& liveliness, std::vector<DeadlineReport>& deadlines) {
    std::lock_guard<std::mutex> lock(mutex_);
    liveliness.insert(liveliness.end(), liveliness_.begin(), liveliness_.end());
    deadlines.insert(deadlines.end(), deadlines_.begin(), deadlines_.end());
    liveliness_.clear();
    deadlines_.clear();
  }

 private:
  static void on_liveliness(dds_entity_t, const dds_liveliness_changed_status_t status,
                            void* self) {
    // A writer that regained liveliness raises alive_count; one that lost
    // it (lease expired) or went away lowers it.
    if (status.alive_count_change == 0 && status.not_alive_count_change == 0) return;
    auto* me = static_cast<StatusListener*>(self);
    std::lock_guard<std::mutex> lock(me->mutex_);
    me->liveliness_.push_back({status.last_publication_handle, status.alive_count_change,
                               status.not_alive_count_change, status.alive_count});
  }
  static void on_deadline(dds_entity_t, const dds_requested_deadline_missed_status_t status,
                          void* self) {
    auto* me = static_cast<StatusListener*>(self);
    std::lock_guard<std::mutex> lock(me->mutex_);
    me->deadlines_.push_back({status.last_instance_handle});
  }

  std::mutex mutex_;
  std::vector<LivelinessReport> liveliness_;
  std::vector<DeadlineReport> deadlines_;
};

}  // namespace swarm::dds
