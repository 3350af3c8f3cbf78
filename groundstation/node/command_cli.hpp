// `groundstation command KIND --mission-id N`: sends one mission command
// (EXECUTE, ABORT, RETURN_HOME, LAND) to the swarm from the command line.
#pragma once

#include <CLI/CLI.hpp>

namespace swarm::groundstation {

// Registers the subcommand; its callback sets `exit_code` (0 delivered to at
// least one agent, 1 otherwise) and never throws.
void add_command_subcommand(CLI::App& app, int& exit_code);

}  // namespace swarm::groundstation
