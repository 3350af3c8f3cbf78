#include "swarm/metrics/central_timeline.hpp"

#include <algorithm>
#include <stdexcept>

#include "time_key.hpp"

namespace swarm::metrics {

CentralTimeline::CentralTimeline(uint16_t central_id) : spans_{{0.0, central_id}} {}

CentralTimeline::CentralTimeline(std::vector<CentralSpan> spans) : spans_(std::move(spans)) {
  if (spans_.empty()) throw std::invalid_argument("central timeline: no span");
  for (std::size_t i = 1; i < spans_.size(); ++i) {
    if (!(spans_[i].from_s > spans_[i - 1].from_s))
      throw std::invalid_argument("central timeline: spans not in ascending time");
  }
}

uint16_t CentralTimeline::at(double t) const {
  const long long k = time_key(t);
  uint16_t id = spans_.front().central_id;
  for (const CentralSpan& s : spans_) {
    if (time_key(s.from_s) > k) break;
    id = s.central_id;
  }
  return id;
}

CentralTimeline central_timeline(const truthlog::TruthLog& truth, std::span<const Member> members,
                                 uint16_t first_central) {
  std::map<uint16_t, ElectionCandidate> candidates;
  for (const Member& m : members) candidates[m.id] = {m.id, true, m.capability};
  // Changes of liveness in time order; the states log is in time order per
  // tick, but sort to be independent of it.
  struct Change {
    double time;
    uint16_t id;
    bool live;
  };
  std::vector<Change> changes;
  std::map<uint16_t, bool> failsafe;
  for (const truthlog::StateRecord& s : truth.states) {
    auto [it, inserted] = failsafe.emplace(s.uav_id, s.failsafe);
    if (inserted ? s.failsafe : it->second != s.failsafe)
      changes.push_back({s.time, s.uav_id, !s.failsafe});
    it->second = s.failsafe;
  }
  std::stable_sort(changes.begin(), changes.end(),
                   [](const Change& a, const Change& b) { return a.time < b.time; });

  std::vector<CentralSpan> spans{{0.0, first_central}};
  uint16_t central = first_central;
  for (const Change& c : changes) {
    auto it = candidates.find(c.id);
    if (it == candidates.end()) continue;  // not a mission member
    it->second.live = c.live;
    if (c.id != central || c.live) continue;
    std::vector<ElectionCandidate> list;
    for (const auto& [id, cand] : candidates) list.push_back(cand);
    const std::optional<uint16_t> next = elect_central(list);
    if (!next) continue;  // nobody left: the last central keeps the role
    central = *next;
    if (time_key(c.time) <= time_key(spans.back().from_s)) {
      spans.back().central_id = central;  // a loss at the first instant
    } else {
      spans.push_back({c.time, central});
    }
  }
  return CentralTimeline(std::move(spans));
}

std::vector<Member> formation_members(const formation::FormationSpec& spec,
                                      const std::vector<uint16_t>& ids, uint16_t first_central) {
  MissionPlan plan;
  plan.central_uav_id = first_central;
  const auto slots =
      formation::assign_formation_slots(ids, first_central, formation::formation_offsets(spec));
  for (const auto& [id, offset] : slots) plan.slots.push_back({id, offset});
  return mission_members(plan);
}

}  // namespace swarm::metrics
