// Sequence numbers of one mission's gs/command samples. An agent takes a
// command of its mission only when its seq exceeds the newest it took for
// that mission (AgentCore::accept_command), whichever process wrote it: the
// ground station's dispatch node, the operator console and `groundstation
// command` share one sequence space per mission. A writer that counted on
// its own would have its command dropped by every agent that took a higher
// seq from another writer (a console's RETURN_HOME before the dispatch's
// EXECUTE left the EXECUTE below it), so each writer continues above the
// newest seq it has seen on gs/command for the mission or used itself.
#pragma once

#include <cstdint>
#include <optional>

namespace swarm::groundstation {

class CommandSequence {
 public:
  explicit CommandSequence(uint32_t mission_id) : mission_id_(mission_id) {}

  // A sample seen on gs/command (another writer's, a republished one, or
  // this writer's own); other missions' samples change nothing.
  void observe(uint32_t mission_id, uint32_t seq);
  // The seq of this writer's next command for the mission: one above every
  // seq seen or used, which it then counts as used. nullopt when the
  // highest seq was seen (no agent could take a command above it).
  std::optional<uint32_t> next();
  // The newest seq seen or used (0: none).
  uint32_t newest() const { return newest_; }
  uint32_t mission_id() const { return mission_id_; }

 private:
  uint32_t mission_id_;
  uint32_t newest_ = 0;
};

}  // namespace swarm::groundstation
