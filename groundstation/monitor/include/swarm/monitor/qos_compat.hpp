// Request-offered QoS compatibility between discovered writers and readers
// (DDS 1.4 spec, sec. 2.2.3: RELIABILITY, DURABILITY, DEADLINE and LIVELINESS
// are "RxO" policies: a reader matches a writer only if the offer is at least
// as strong as the request), plus type-name agreement per topic.
#pragma once

#include <string>
#include <vector>

#include "swarm/monitor/inputs.hpp"

namespace swarm::monitor {

// Names of the policies on which `offered` (writer) fails `requested`
// (reader): "RELIABILITY", "DURABILITY", "DEADLINE", "LIVELINESS"; empty when
// they match. Not compared: OWNERSHIP, PRESENTATION, DESTINATION_ORDER (no
// swarm topic sets them).
std::vector<std::string> incompatible_policies(const EndpointQos& offered,
                                               const EndpointQos& requested);

struct QosMismatch {
  std::string topic;
  std::string writer_guid;
  std::string reader_guid;
  std::string writer_participant;  // guid
  std::string reader_participant;  // guid
  // Policies that fail, or "TYPE" when the type names differ.
  std::vector<std::string> policies;
};

// Every writer/reader pair on the same topic that would not match.
std::vector<QosMismatch> find_qos_mismatches(const std::vector<EndpointInput>& endpoints);

// One line of human-readable QoS ("reliable transient-local keep-last 1 deadline 1 s ...").
std::string describe(const EndpointQos& qos);

}  // namespace swarm::monitor
