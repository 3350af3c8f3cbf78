#include "builtin_topics.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <optional>

#include "swarm/dds/status_listener.hpp"

namespace swarm::monitor {
namespace {

// Most discovery samples handled per take call; the loop comes back within
// its wait slice, so a large swarm is drained over a few iterations.
constexpr uint32_t kMaxDiscoveryBatch = 64;

double seconds(dds_duration_t d) {
  return d == DDS_INFINITY ? std::numeric_limits<double>::infinity()
                           : static_cast<double>(d) * 1e-9;
}

std::string property(const dds_qos_t* qos, const char* name) {
  char* value = nullptr;
  if (qos == nullptr || !dds_qget_prop(qos, name, &value) || value == nullptr) return "";
  std::string out(value);
  dds_free(value);
  return out;
}

const char* policy_name(dds_qos_policy_id_t id) {
  switch (id) {
    case DDS_DURABILITY_QOS_POLICY_ID:
      return "DURABILITY";
    case DDS_PRESENTATION_QOS_POLICY_ID:
      return "PRESENTATION";
    case DDS_DEADLINE_QOS_POLICY_ID:
      return "DEADLINE";
    case DDS_LATENCYBUDGET_QOS_POLICY_ID:
      return "LATENCY_BUDGET";
    case DDS_OWNERSHIP_QOS_POLICY_ID:
      return "OWNERSHIP";
    case DDS_LIVELINESS_QOS_POLICY_ID:
      return "LIVELINESS";
    case DDS_RELIABILITY_QOS_POLICY_ID:
      return "RELIABILITY";
    case DDS_DESTINATIONORDER_QOS_POLICY_ID:
      return "DESTINATION_ORDER";
    case DDS_DATA_REPRESENTATION_QOS_POLICY_ID:
      return "DATA_REPRESENTATION";
    case DDS_TYPE_CONSISTENCY_ENFORCEMENT_QOS_POLICY_ID:
      return "TYPE_CONSISTENCY";
    default:
      return "OTHER";
  }
}

// Takes up to kMaxDiscoveryBatch samples of a built-in topic reader and
// calls on_sample(sample, alive) with alive = false for disposed or
// unregistered instances (their key fields are still valid).
template <class Sample, class F>
int take_builtin(dds_entity_t reader, F&& on_sample) {
  void* samples[kMaxDiscoveryBatch] = {};
  dds_sample_info_t infos[kMaxDiscoveryBatch];
  const dds_return_t n = dds_take(reader, samples, infos, kMaxDiscoveryBatch, kMaxDiscoveryBatch);
  if (n < 0) return n;
  for (int i = 0; i < n; ++i) {
    const bool alive = infos[i].valid_data && infos[i].instance_state == DDS_IST_ALIVE;
    on_sample(*static_cast<const Sample*>(samples[i]), alive);
  }
  const dds_return_t rc = dds_return_loan(reader, samples, n);
  return rc < 0 ? rc : n;
}

}  // namespace

std::string guid_text(const dds_guid_t& guid) {
  char buf[40];
  const unsigned char* v = guid.v;
  std::snprintf(buf, sizeof buf,
                "%02x%02x%02x%02x.%02x%02x%02x%02x.%02x%02x%02x%02x.%02x%02x%02x%02x", v[0], v[1],
                v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11], v[12], v[13], v[14],
                v[15]);
  return buf;
}

EndpointQos endpoint_qos(const dds_qos_t* qos, bool is_writer) {
  EndpointQos q;
  q.reliability =
      is_writer ? EndpointQos::Reliability::kReliable : EndpointQos::Reliability::kBestEffort;
  q.deadline_s = std::numeric_limits<double>::infinity();
  q.liveliness_lease_s = std::numeric_limits<double>::infinity();
  if (qos == nullptr) return q;
  dds_reliability_kind_t rel;
  dds_duration_t blocking = 0;
  if (dds_qget_reliability(qos, &rel, &blocking)) {
    q.reliability = rel == DDS_RELIABILITY_RELIABLE ? EndpointQos::Reliability::kReliable
                                                    : EndpointQos::Reliability::kBestEffort;
  }
  dds_durability_kind_t dur;
  if (dds_qget_durability(qos, &dur)) {
    q.durability = static_cast<EndpointQos::Durability>(static_cast<int>(dur));
  }
  dds_history_kind_t hist;
  int32_t depth = 1;
  if (dds_qget_history(qos, &hist, &depth)) {
    q.keep_all = hist == DDS_HISTORY_KEEP_ALL;
    q.history_depth = depth;
  }
  dds_duration_t deadline = DDS_INFINITY;
  if (dds_qget_deadline(qos, &deadline)) q.deadline_s = seconds(deadline);
  dds_liveliness_kind_t live;
  dds_duration_t lease = DDS_INFINITY;
  if (dds_qget_liveliness(qos, &live, &lease)) {
    q.liveliness = static_cast<EndpointQos::Liveliness>(static_cast<int>(live));
    q.liveliness_lease_s = seconds(lease);
  }
  return q;
}

ParticipantDiscovery::ParticipantDiscovery(const dds::Participant& participant)
    : reader_(dds::check(dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSPARTICIPANT,
                                           nullptr, nullptr),
                         "create reader on DCPSParticipant")) {
  dds_guid_t self;
  dds::check(dds_get_guid(participant.handle(), &self), "get the monitor's participant GUID");
  self_guid_ = guid_text(self);
}

int ParticipantDiscovery::take(const std::function<void(const ParticipantInput&)>& on_alive,
                               const std::function<void(const std::string& guid)>& on_gone) {
  return take_builtin<dds_builtintopic_participant_t>(
      reader_, [&](const dds_builtintopic_participant_t& s, bool alive) {
        const std::string guid = guid_text(s.key);
        if (!alive) {
          on_gone(guid);
          return;
        }
        // Cyclone announces these properties for every participant.
        ParticipantInput p;
        p.guid = guid;
        p.host = property(s.qos, "__Hostname");
        p.process = property(s.qos, "__ProcessName");
        const std::string pid = property(s.qos, "__Pid");
        if (!pid.empty()) {
          char* end = nullptr;
          const long long value = std::strtoll(pid.c_str(), &end, 10);
          if (end != pid.c_str() && *end == '\0') p.pid = value;
        }
        p.is_self = guid == self_guid_;
        on_alive(p);
      });
}

EndpointDiscovery::EndpointDiscovery(const dds::Participant& participant, bool writers)
    : reader_(dds::check(
          dds_create_reader(
              participant.handle(),
              writers ? DDS_BUILTIN_TOPIC_DCPSPUBLICATION : DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION,
              nullptr, nullptr),
          writers ? "create reader on DCPSPublication" : "create reader on DCPSSubscription")),
      writers_(writers) {}

int EndpointDiscovery::take(const std::function<void(const EndpointInput&)>& on_alive,
                            const std::function<void(const std::string& guid)>& on_gone) {
  return take_builtin<dds_builtintopic_endpoint_t>(
      reader_, [&](const dds_builtintopic_endpoint_t& s, bool alive) {
        const std::string guid = guid_text(s.key);
        if (!alive) {
          on_gone(guid);
          return;
        }
        EndpointInput e;
        e.guid = guid;
        e.participant_guid = guid_text(s.participant_key);
        e.topic = s.topic_name != nullptr ? s.topic_name : "";
        e.type = s.type_name != nullptr ? s.type_name : "";
        e.is_writer = writers_;
        e.qos = endpoint_qos(s.qos, writers_);
        on_alive(e);
      });
}

void ReaderStatusListener::attach(dds_entity_t entity) {
  struct ListenerDeleter {
    void operator()(dds_listener_t* l) const { dds_delete_listener(l); }
  };
  std::unique_ptr<dds_listener_t, ListenerDeleter> listener(dds_create_listener(this));
  if (!listener) throw dds::DdsError("create listener", DDS_RETCODE_OUT_OF_RESOURCES);
  dds_lset_liveliness_changed(listener.get(), &ReaderStatusListener::on_liveliness_changed);
  dds_lset_requested_deadline_missed(listener.get(), &ReaderStatusListener::on_deadline_missed);
  // Cyclone copies the listener; ours is freed on return.
  dds::check(dds_set_listener(entity, listener.get()), "set the monitor's status listener");
}

void ReaderStatusListener::on_liveliness_changed(dds_entity_t reader,
                                                 const dds_liveliness_changed_status_t status,
                                                 void* self) {
  auto* me = static_cast<ReaderStatusListener*>(self);
  // A writer that regained liveliness raises alive_count; one that lost it
  // (lease expired) or went away lowers it. A merged report (several
  // writers, dds/status_listener.hpp) names only one writer and says
  // nothing sure about it: skipped, the heartbeat age rule still applies.
  const dds::LivelinessReport report{status.last_publication_handle, status.alive_count_change,
                                     status.not_alive_count_change, status.alive_count};
  const std::optional<bool> alive = report.alive();
  if (!alive) return;
  std::lock_guard<std::mutex> lock(me->mutex_);
  me->liveliness_.push_back({reader, {status.last_publication_handle, *alive}});
}

void ReaderStatusListener::on_deadline_missed(dds_entity_t reader,
                                              const dds_requested_deadline_missed_status_t status,
                                              void* self) {
  auto* me = static_cast<ReaderStatusListener*>(self);
  std::lock_guard<std::mutex> lock(me->mutex_);
  me->deadlines_.push_back({reader, {status.last_instance_handle}});
}

void ReaderStatusListener::drain(dds_entity_t reader, std::vector<LivelinessInput>& liveliness,
                                 std::vector<DeadlineMissInput>& deadlines) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [from, change] : liveliness_) {
    if (from == reader) liveliness.push_back(change);
  }
  for (const auto& [from, miss] : deadlines_) {
    if (from == reader) deadlines.push_back(miss);
  }
  liveliness_.clear();
  deadlines_.clear();
}

void read_reader_status(dds_entity_t reader, OwnReaderStatus& status) {
  dds_requested_incompatible_qos_status_t incompatible;
  if (dds_get_requested_incompatible_qos_status(reader, &incompatible) == DDS_RETCODE_OK) {
    status.requested_incompatible_qos = incompatible.total_count;
    if (incompatible.total_count > 0) {
      status.last_incompatible_policy =
          policy_name(static_cast<dds_qos_policy_id_t>(incompatible.last_policy_id));
    }
  }
  dds_subscription_matched_status_t matched;
  if (dds_get_subscription_matched_status(reader, &matched) == DDS_RETCODE_OK) {
    status.matched_writers = matched.current_count;
  }
}

}  // namespace swarm::monitor
