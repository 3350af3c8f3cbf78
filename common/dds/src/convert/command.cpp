#include "swarm/dds/convert/command.hpp"

#include "swarm/dds/convert.hpp"

namespace swarm::dds {

static_assert(static_cast<int>(MissionCommand::kExecute) == swarm_msgs_CMD_EXECUTE);
static_assert(static_cast<int>(MissionCommand::kAbort) == swarm_msgs_CMD_ABORT);
static_assert(static_cast<int>(MissionCommand::kReturnHome) == swarm_msgs_CMD_RETURN_HOME);
static_assert(static_cast<int>(MissionCommand::kLand) == swarm_msgs_CMD_LAND);

swarm_msgs_CommandKind to_msg(MissionCommand command) {
  return static_cast<swarm_msgs_CommandKind>(static_cast<int>(command));
}

std::optional<MissionCommand> from_msg(const swarm_msgs_CommandKind& kind) {
  switch (enumerator_value(kind)) {  // any integer a sender put there
    default:
      break;
    case swarm_msgs_CMD_EXECUTE:
      return MissionCommand::kExecute;
    case swarm_msgs_CMD_ABORT:
      return MissionCommand::kAbort;
    case swarm_msgs_CMD_RETURN_HOME:
      return MissionCommand::kReturnHome;
    case swarm_msgs_CMD_LAND:
      return MissionCommand::kLand;
  }
  return std::nullopt;
}

swarm_msgs_Command to_msg(const CommandSample& command) {
  swarm_msgs_Command c{};
  c.mission_id = command.mission_id;
  c.kind = to_msg(command.command);
  c.issue_time = command.issue_time;
  c.effective_time = command.effective_time;
  c.seq = command.seq;
  return c;
}

std::optional<CommandSample> from_msg(const swarm_msgs_Command& msg) {
  const std::optional<MissionCommand> command = from_msg(msg.kind);
  if (!command) return std::nullopt;
  CommandSample c;
  c.mission_id = msg.mission_id;
  c.command = *command;
  c.effective_time = msg.effective_time;
  c.seq = msg.seq;
  c.issue_time = msg.issue_time;
  return c;
}

const char* command_name(const swarm_msgs_CommandKind& kind) {
  const std::optional<MissionCommand> command = from_msg(kind);
  return command ? to_string(*command) : "UNKNOWN";
}

}  // namespace swarm::dds
