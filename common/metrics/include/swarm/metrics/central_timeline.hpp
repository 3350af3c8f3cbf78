// Which UAV was the central one at each moment of a run. Formation deviation
// (paper Eq. 7) is measured against the central UAV of the moment: after a
// re-election the survivors keep their slots around the new central, and
// the lost central's reference log ends where it died.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <vector>

#include "swarm/formation/formation_shape.hpp"
#include "swarm/membership/swarm_membership.hpp"
#include "swarm/truthlog/records.hpp"

namespace swarm::metrics {

struct CentralSpan {
  double from_s = 0.0;  // s, simulation time; the span holds until the next one starts
  uint16_t central_id = 0;
};

class CentralTimeline {
 public:
  // One central for the whole run.
  explicit CentralTimeline(uint16_t central_id);
  // Spans in ascending from_s (throws std::invalid_argument otherwise, or
  // when empty); the first span also covers every earlier time.
  explicit CentralTimeline(std::vector<CentralSpan> spans);

  // The central at simulation time t (a span starting at t holds at t,
  // matched to the logs' 0.1 ms time resolution).
  uint16_t at(double t) const;
  const std::vector<CentralSpan>& spans() const { return spans_; }

 private:
  std::vector<CentralSpan> spans_;
};

// The central over the run, from the truth log, by the agents' rule
// (common/membership): the mission's first central holds until it is lost;
// then the live member with the highest capability (elect_central) takes
// over and keeps the role while it is live. A UAV is lost while simworld
// holds it in failsafe (the state log's failsafe flag: the `failed`
// declaration in lockstep) and live again when simworld readmits it. In
// real time without a failsafe declaration the truth log shows no loss, so
// the first central holds.
CentralTimeline central_timeline(const truthlog::TruthLog& truth, std::span<const Member> members,
                                 uint16_t first_central);

// The election's members of a mission flown with `spec` by the UAVs `ids`
// (the mission's slot rule, formation::assign_formation_slots, and the
// capability rule of mission_members). Throws ConfigError like
// assign_formation_slots.
std::vector<Member> formation_members(const formation::FormationSpec& spec,
                                      const std::vector<uint16_t>& ids, uint16_t first_central);

}  // namespace swarm::metrics
