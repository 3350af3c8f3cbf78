#include "swarm/monitor/qos_compat.hpp"

#include <cmath>
#include <map>
#include <sstream>

namespace swarm::monitor {

std::vector<std::string> incompatible_policies(const EndpointQos& offered,
                                               const EndpointQos& requested) {
  std::vector<std::string> out;
  if (offered.reliability < requested.reliability) out.push_back("RELIABILITY");
  if (offered.durability < requested.durability) out.push_back("DURABILITY");
  // The writer promises a sample at least every offered deadline; the
  // reader's request is met only by an equal or shorter period.
  if (offered.deadline_s > requested.deadline_s) out.push_back("DEADLINE");
  if (offered.liveliness < requested.liveliness ||
      offered.liveliness_lease_s > requested.liveliness_lease_s) {
    out.push_back("LIVELINESS");
  }
  return out;
}

std::vector<QosMismatch> find_qos_mismatches(const std::vector<EndpointInput>& endpoints) {
  std::map<std::string, std::vector<const EndpointInput*>> writers;
  std::map<std::string, std::vector<const EndpointInput*>> readers;
  for (const EndpointInput& e : endpoints) (e.is_writer ? writers : readers)[e.topic].push_back(&e);
  std::vector<QosMismatch> out;
  for (const auto& [topic, ws] : writers) {
    auto it = readers.find(topic);
    if (it == readers.end()) continue;
    for (const EndpointInput* w : ws) {
      for (const EndpointInput* r : it->second) {
        std::vector<std::string> policies = w->type != r->type
                                                ? std::vector<std::string>{"TYPE"}
                                                : incompatible_policies(w->qos, r->qos);
        if (policies.empty()) continue;
        out.push_back({topic, w->guid, r->guid, w->participant_guid, r->participant_guid,
                       std::move(policies)});
      }
    }
  }
  return out;
}

std::string describe(const EndpointQos& qos) {
  std::ostringstream s;
  s << (qos.reliability == EndpointQos::Reliability::kReliable ? "reliable" : "best-effort");
  constexpr const char* kDurability[] = {"volatile", "transient-local", "transient", "persistent"};
  s << " " << kDurability[static_cast<int>(qos.durability)];
  if (qos.keep_all) {
    s << " keep-all";
  } else {
    s << " keep-last " << qos.history_depth;
  }
  if (std::isfinite(qos.deadline_s)) s << " deadline " << qos.deadline_s << " s";
  if (std::isfinite(qos.liveliness_lease_s)) {
    constexpr const char* kLiveliness[] = {"automatic", "manual-by-participant", "manual-by-topic"};
    s << " liveliness " << kLiveliness[static_cast<int>(qos.liveliness)] << " "
      << qos.liveliness_lease_s << " s";
  }
  return s.str();
}

}  // namespace swarm::monitor
