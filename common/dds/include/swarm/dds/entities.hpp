// Small RAII types over the Cyclone DDS C API.
//
// The Participant owns the DDS entity tree: deleting it deletes every topic,
// reader, writer, condition and waitset created from it (Cyclone's examples:
// one dds_delete of the participant). The other types are handles whose
// lifetime must not exceed their participant's; they never delete anything.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "swarm/dds/error.hpp"
#include "swarm/dds/qos.hpp"
#include "swarm/dds/topics.hpp"
#include "swarm/dds/traffic.hpp"
#include "swarm/dds/validate.hpp"

namespace swarm::dds {

class Participant {
 public:
  // Joins `domain_id` with the configuration Cyclone finds in CYCLONEDDS_URI.
  // The project never runs Cyclone unconfigured (NOTES.md: it would pick a
  // non-loopback interface), so a missing CYCLONEDDS_URI is a start-up error
  // unless `allow_default_config` is set.
  explicit Participant(uint32_t domain_id, bool allow_default_config = false);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;
  Participant(Participant&& other) noexcept;
  Participant& operator=(Participant&& other) noexcept;

  dds_entity_t handle() const { return handle_; }
  uint32_t domain_id() const { return domain_id_; }
  // What this participant's readers and writers moved (traffic.hpp). On the
  // heap, so that the counters the readers and writers hold survive a move.
  TrafficLedger& traffic() const { return *traffic_; }
  // The samples every reader of this participant rejected (validate.hpp):
  // each kind is logged once; the node logs the summary when it ends.
  RejectLog& rejects() const { return *rejects_; }

 private:
  dds_entity_t handle_ = 0;
  uint32_t domain_id_ = 0;
  std::unique_ptr<TrafficLedger> traffic_;
  std::unique_ptr<RejectLog> rejects_;
};

// The partitions of the per-UAV topics (topics.hpp, kPerUav).
inline constexpr const char* kUavPartitionPrefix = "uav";
inline constexpr const char* kAllUavsPartition = "uav*";
std::string uav_partition(uint16_t uav_id);  // "uav3"
// The UAV id of a partition name "uavN" (N in 1..65535, no leading zero);
// nullopt for any other name.
std::optional<uint16_t> parse_uav_partition(std::string_view name);

// The UAV a writer of a per-UAV topic publishes for.
struct ForUav {
  uint16_t id = 0;
};

// A topic of message type T (see topics.hpp for the names and types).
template <class T>
class Topic {
 public:
  explicit Topic(const Participant& participant)
      : handle_(check(dds_create_topic(participant.handle(), TopicTraits<T>::descriptor(),
                                       TopicTraits<T>::kName, nullptr, nullptr),
                      std::string("create topic ") + TopicTraits<T>::kName)) {}
  dds_entity_t handle() const { return handle_; }

 private:
  dds_entity_t handle_;
};

// A writer of a topic for the whole swarm (gs/*, sim/clock, sim/events), or
// of a per-UAV topic for one UAV (ForUav): in that UAV's partition.
template <class T>
class Writer {
 public:
  Writer(const Participant& participant, const Topic<T>& topic, QosProfile profile,
         const HeartbeatTiming& timing = {}) requires(!TopicTraits<T>::kPerUav) {
    create(participant, topic, make_qos(profile, timing));
  }
  Writer(const Participant& participant, const Topic<T>& topic) requires(!TopicTraits<T>::kPerUav)
      : Writer(participant, topic, TopicTraits<T>::kDefaultQos) {}
  Writer(const Participant& participant, const Topic<T>& topic, ForUav uav, QosProfile profile,
         const HeartbeatTiming& timing = {}) requires(TopicTraits<T>::kPerUav) {
    if (uav.id == 0) {  // 0 means "no UAV" on the wire; no reader accepts partition uav0
      throw DdsError(std::string("writer on ") + TopicTraits<T>::kName + " for UAV id 0",
                     DDS_RETCODE_BAD_PARAMETER);
    }
    QosPtr qos = make_qos(profile, timing);
    dds_qset_partition1(qos.get(), uav_partition(uav.id).c_str());
    create(participant, topic, std::move(qos));
  }
  Writer(const Participant& participant, const Topic<T>& topic,
         ForUav uav) requires(TopicTraits<T>::kPerUav)
      : Writer(participant, topic, uav, TopicTraits<T>::kDefaultQos) {}

  // Loop-time call: returns DDS_RETCODE_OK or the failure code, never throws.
  dds_return_t write(const T& sample) const {
    const dds_return_t rc = dds_write(handle_, &sample);
    if (rc == DDS_RETCODE_OK) sent_->add(payload_bytes(sample));
    return rc;
  }
  // Marks the sample's instance as gone (e.g. an agent shutting down).
  dds_return_t dispose(const T& sample) const { return dds_dispose(handle_, &sample); }

  // Blocks until every matched reader has acknowledged what was written,
  // at most `timeout_s`: DDS_RETCODE_OK, DDS_RETCODE_TIMEOUT or the failure.
  // For a writer that is about to be deleted (transient-local data dies with
  // it), not for a loop.
  dds_return_t wait_for_acks(double timeout_s) const {
    return dds_wait_for_acks(handle_, static_cast<dds_duration_t>(timeout_s * 1e9));
  }
  // Number of readers currently matched; negative on error.
  int32_t matched_readers() const {
    dds_publication_matched_status_t st;
    const dds_return_t rc = dds_get_publication_matched_status(handle_, &st);
    return rc < 0 ? rc : static_cast<int32_t>(st.current_count);
  }
  dds_entity_t handle() const { return handle_; }

 private:
  void create(const Participant& participant, const Topic<T>& topic, QosPtr qos) {
    handle_ = check(dds_create_writer(participant.handle(), topic.handle(), qos.get(), nullptr),
                    std::string("create writer on ") + TopicTraits<T>::kName);
    sent_ = &participant.traffic().count(TopicTraits<T>::kName, TrafficDirection::kOut);
  }
  dds_entity_t handle_ = 0;
  TrafficCount* sent_ = nullptr;  // owned by the participant's ledger
};

// The UAV id a matched writer publishes for: the UAV of its only partition
// ("uav3" -> 3); nullopt if the reader does not know the writer or it
// publishes in any other partition set.
std::optional<uint16_t> writer_uav(dds_entity_t reader, dds_instance_handle_t publication);

// A reader that validates every sample it hands out: samples failing
// `validate_sample` (topics.hpp, validate.hpp) are counted and dropped, never
// passed to the application. A reader of a per-UAV topic subscribes to every
// UAV's partition and also drops a sample whose uav_id is not the UAV its
// writer publishes for (a participant writing as another UAV).
template <class T>
class Reader {
 public:
  // Most samples handed out by one take/read call.
  static constexpr uint32_t kMaxBatch = 64;
  // Least history per instance of a per-UAV topic's reader (create()).
  static constexpr int32_t kPerUavReaderDepth = 8;

  Reader(const Participant& participant, const Topic<T>& topic, QosProfile profile,
         SampleLimits limits, const HeartbeatTiming& timing = {})
      : limits_(std::move(limits)) {
    QosPtr qos = make_qos(profile, timing);
    if constexpr (TopicTraits<T>::kPerUav) dds_qset_partition1(qos.get(), kAllUavsPartition);
    create(participant, topic, std::move(qos));
  }
  Reader(const Participant& participant, const Topic<T>& topic, SampleLimits limits)
      : Reader(participant, topic, TopicTraits<T>::kDefaultQos, std::move(limits)) {}
  // A reader of one UAV's samples of a per-UAV topic (an agent reading the
  // simulator's state and depth of its own UAV): it subscribes to that UAV's
  // partition only, so the writers of other UAVs do not send to it at all.
  Reader(const Participant& participant, const Topic<T>& topic, ForUav uav, QosProfile profile,
         SampleLimits limits) requires(TopicTraits<T>::kPerUav)
      : limits_(std::move(limits)) {
    if (uav.id == 0) {
      throw DdsError(std::string("reader on ") + TopicTraits<T>::kName + " for UAV id 0",
                     DDS_RETCODE_BAD_PARAMETER);
    }
    QosPtr qos = make_qos(profile);
    dds_qset_partition1(qos.get(), uav_partition(uav.id).c_str());
    create(participant, topic, std::move(qos));
  }

  // Takes up to kMaxBatch samples and calls on_sample(const T&,
  // const dds_sample_info_t&) for each valid one. Returns the number of
  // samples passed to on_sample, or a negative DDS return code.
  template <class F>
  int take(F&& on_sample) {
    return access(true, DDS_ANY_STATE, std::forward<F>(on_sample));
  }
  // Like take, but leaves the samples in the reader (marked read); only
  // samples not read before are passed on.
  template <class F>
  int read_new(F&& on_sample) {
    return access(false, DDS_NOT_READ_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ANY_INSTANCE_STATE,
                  std::forward<F>(on_sample));
  }

  const RejectCounter& rejects() const { return rejects_; }
  dds_entity_t handle() const { return handle_; }
  const SampleLimits& limits() const { return limits_; }

 private:
  template <class F>
  int access(bool take, uint32_t mask, F&& on_sample) {
    void* samples[kMaxBatch] = {};
    dds_sample_info_t infos[kMaxBatch];
    const dds_return_t n = take ? dds_take_mask_wl(handle_, samples, infos, kMaxBatch, mask)
                                : dds_read_mask_wl(handle_, samples, infos, kMaxBatch, mask);
    if (n < 0) return n;
    int delivered = 0;
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;  // instance state changes only
      const T& sample = *static_cast<const T*>(samples[i]);
      received_->add(payload_bytes(sample));
      if (auto reason = validate_sample(sample, limits_)) {
        reject(*reason);
        continue;
      }
      if constexpr (TopicTraits<T>::kPerUav) {
        if (auto reason = check_writer_uav(sample.uav_id, infos[i].publication_handle)) {
          reject(*reason);
          continue;
        }
      }
      on_sample(sample, infos[i]);
      ++delivered;
    }
    const dds_return_t rc = dds_return_loan(handle_, samples, n);
    return rc < 0 ? rc : delivered;
  }

  void reject(const std::string& reason) {
    rejects_.record(TopicTraits<T>::kName, reason);
    process_rejects_->record(TopicTraits<T>::kName, reason);
  }

  void create(const Participant& participant, const Topic<T>& topic, QosPtr qos) {
    if constexpr (TopicTraits<T>::kPerUav) {
      // Deeper than the writers' keep-last: any participant can write into
      // a UAV's instance, and with the writers' depth one malformed sample
      // (dropped on take) replaced the lockstep sample of the tick before
      // it was taken: simworld then waited for an answer the agent had sent
      // (a 20 s stall, then the agent declared failed).
      dds_history_kind_t kind = DDS_HISTORY_KEEP_LAST;
      int32_t depth = 1;
      if (dds_qget_history(qos.get(), &kind, &depth) && kind == DDS_HISTORY_KEEP_LAST &&
          depth < kPerUavReaderDepth) {
        dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, kPerUavReaderDepth);
      }
    }
    process_rejects_ = &participant.rejects();
    handle_ = check(dds_create_reader(participant.handle(), topic.handle(), qos.get(), nullptr),
                    std::string("create reader on ") + TopicTraits<T>::kName);
    received_ = &participant.traffic().count(TopicTraits<T>::kName, TrafficDirection::kIn);
  }

  // nullopt when the sample's uav_id is its writer's UAV, else the reason.
  std::optional<std::string> check_writer_uav(uint16_t uav_id, dds_instance_handle_t writer) {
    auto it = writer_uav_.find(writer);
    if (it == writer_uav_.end()) {
      const std::optional<uint16_t> uav = writer_uav(handle_, writer);
      if (!uav)
        return "uav_id from a writer outside the uavN partitions (uav_id " +
               std::to_string(uav_id) + ")";
      it = writer_uav_.emplace(writer, *uav).first;  // a writer's partition never changes here
    }
    if (it->second == uav_id) return std::nullopt;
    return "uav_id is not its writer's UAV (uav_id " + std::to_string(uav_id) +
           " from the writer of UAV " + std::to_string(it->second) + ", partition " +
           uav_partition(it->second) + ")";
  }

  dds_entity_t handle_ = 0;
  SampleLimits limits_;
  RejectCounter rejects_;                                 // this reader's
  RejectLog* process_rejects_ = nullptr;                  // the participant's: logs once per kind
  TrafficCount* received_ = nullptr;                      // owned by the participant's ledger
  std::map<dds_instance_handle_t, uint16_t> writer_uav_;  // per-UAV topics
};

// Wakes a WaitSet from another thread (e.g. the signal handler thread).
class GuardCondition {
 public:
  explicit GuardCondition(const Participant& participant);
  void trigger() const;  // thread-safe
  void reset() const;
  bool triggered() const;
  dds_entity_t handle() const { return handle_; }

 private:
  dds_entity_t handle_ = 0;
};

// Blocks until data arrives on attached readers or a guard condition fires.
class WaitSet {
 public:
  explicit WaitSet(const Participant& participant);
  // Wakes when the reader holds samples not yet read.
  template <class T>
  void attach(const Reader<T>& reader) {
    const dds_entity_t cond = check(
        dds_create_readcondition(reader.handle(), DDS_NOT_READ_SAMPLE_STATE | DDS_ANY_VIEW_STATE |
                                                      DDS_ANY_INSTANCE_STATE),
        std::string("create read condition on ") + TopicTraits<T>::kName);
    attach_entity(cond);
  }
  void attach(const GuardCondition& guard) { attach_entity(guard.handle()); }
  // Returns the number of triggered conditions (0 on timeout) or a negative
  // DDS return code.
  int wait(std::chrono::nanoseconds timeout) const;

 private:
  void attach_entity(dds_entity_t entity);
  dds_entity_t handle_ = 0;
};

}  // namespace swarm::dds
