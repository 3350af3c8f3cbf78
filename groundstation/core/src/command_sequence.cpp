#include "swarm/groundstation/command_sequence.hpp"

#include <algorithm>
#include <limits>

namespace swarm::groundstation {

void CommandSequence::observe(uint32_t mission_id, uint32_t seq) {
  if (mission_id == mission_id_) newest_ = std::max(newest_, seq);
}

std::optional<uint32_t> CommandSequence::next() {
  if (newest_ == std::numeric_limits<uint32_t>::max()) return std::nullopt;
  return ++newest_;
}

}  // namespace swarm::groundstation
