#include "swarm/dds/convert/command.hpp"

namespace swarm::dds {

const char* command_name(swarm_msgs_CommandKind kind) {
  switch (kind) {
    case swarm_msgs_CMD_EXECUTE:
      return "EXECUTE";
    case swarm_msgs_CMD_ABORT:
      return "ABORT";
    case swarm_msgs_CMD_RETURN_HOME:
      return "RETURN_HOME";
    case swarm_msgs_CMD_LAND:
      return "LAND";
  }
  return "UNKNOWN";
}

}  // namespace swarm::dds
