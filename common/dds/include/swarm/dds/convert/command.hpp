// gs/command (idl/gs.idl): the command kinds' names, as the monitor reports
// them and operators type them.
#pragma once

#include "gs.h"

namespace swarm::dds {

// "EXECUTE", "ABORT", "RETURN_HOME", "LAND"; "UNKNOWN" for a value outside
// the enum.
const char* command_name(swarm_msgs_CommandKind kind);

}  // namespace swarm::dds
