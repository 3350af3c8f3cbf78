// Return-code checking for the Cyclone DDS C API.
//
// Start-up calls (creating entities, QoS) go through `check`, which throws a
// DdsError naming the call and Cyclone's reason. Calls inside control loops
// (write, take) return their code to the caller instead.
#pragma once

#include <dds/dds.h>

#include <stdexcept>
#include <string>

namespace swarm::dds {

class DdsError : public std::runtime_error {
 public:
  DdsError(const std::string& what, dds_return_t code)
      : std::runtime_error(what + ": " + dds_strretcode(code)), code_(code) {}
  dds_return_t code() const { return code_; }

 private:
  dds_return_t code_;
};

// Cyclone returns negative values on failure for both entity handles and
// return codes; `what` says which call failed.
inline dds_entity_t check(dds_entity_t handle_or_rc, const std::string& what) {
  if (handle_or_rc < 0) throw DdsError(what, handle_or_rc);
  return handle_or_rc;
}

// Human-readable text for a (negative) return code, for loop-time logging.
inline std::string retcode_text(dds_return_t rc) { return dds_strretcode(rc < 0 ? -rc : rc); }

}  // namespace swarm::dds
