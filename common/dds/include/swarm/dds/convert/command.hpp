// gs/command (idl/gs.idl) <-> swarm::CommandSample, the command kinds and
// their names, as the monitor reports them and operators type them.
// Everything is copied.
#pragma once

#include <optional>

#include "gs.h"
#include "swarm/common/swarm_link.hpp"

namespace swarm::dds {

// MissionCommand follows the IDL's CommandKind (checked at compile time).
swarm_msgs_CommandKind to_msg(MissionCommand command);
// nullopt for a value outside the enum, which no command may carry. By
// reference: a received field may hold any integer, and passing it by value
// would load it as the enum type (undefined outside the enumeration).
std::optional<MissionCommand> from_msg(const swarm_msgs_CommandKind& kind);

swarm_msgs_Command to_msg(const CommandSample& command);
// nullopt when the kind is outside the enum.
std::optional<CommandSample> from_msg(const swarm_msgs_Command& msg);

// "EXECUTE", "ABORT", "RETURN_HOME", "LAND"; "UNKNOWN" for a value outside
// the enum.
const char* command_name(const swarm_msgs_CommandKind& kind);

}  // namespace swarm::dds
