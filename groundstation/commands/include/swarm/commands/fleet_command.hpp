// The `fleet` subcommand's actions, callable without CLI11 (for tests).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "swarm/groundstation/fleet.hpp"

namespace swarm::groundstation {

// Default fleet database file, in the working directory.
inline constexpr const char* kDefaultFleetDb = "groundstation_fleet.sqlite";

int run_fleet_import(const std::string& db, const std::string& csv, bool replace, std::ostream& out,
                     std::ostream& err);
int run_fleet_list(const std::string& db, std::ostream& out, std::ostream& err);
int run_fleet_add(const std::string& db, const UavCapabilities& uav, std::ostream& out,
                  std::ostream& err);
int run_fleet_set_available(const std::string& db, std::uint16_t uav_id, bool available,
                            std::ostream& out, std::ostream& err);
int run_fleet_recharge(const std::string& db, std::uint16_t uav_id, std::ostream& out,
                       std::ostream& err);
int run_fleet_select(const std::string& db, int formation_size,
                     const std::vector<std::string>& sensors, std::ostream& out, std::ostream& err);

}  // namespace swarm::groundstation
