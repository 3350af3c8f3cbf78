// CLI11 subcommands of the `groundstation` executable that need no DDS:
//   groundstation plan FILE [--format csv|yaml|toptw|tsptw-dzn] [--time-limit S]
//                          [--gap G] [--json] [--tables] [--prize-only]
//                          [--method auto|exact|heuristic|hierarchical] [--threshold N]
//                          [--log-level L]
//                          [--cruise-speed V --budget S | --fleet-db DB
//                           --formation-size N --sensors a,b]
//   groundstation fleet [--db DB] import FILE.csv [--replace]
//   groundstation fleet [--db DB] list
//   groundstation fleet [--db DB] add --id N --model M --max-speed V
//                       --flight-duration S --payload KG --radius R [--sensors a;b]
//   groundstation fleet [--db DB] set --id N --available 0|1
//   groundstation fleet [--db DB] charge --id N
//   groundstation fleet [--db DB] select --formation-size N [--sensors a,b]
//
// The groundstation main registers them and returns `exit_code`:
//   CLI::App app{"groundstation"};
//   int exit_code = 0;
//   swarm::groundstation::add_plan_command(app, exit_code);
//   swarm::groundstation::add_fleet_command(app, exit_code);
//   CLI11_PARSE(app, argc, argv);
//   return exit_code;
// Every error (bad file, infeasible request) is printed on stderr as one
// "error: ..." line and sets exit_code to 1; nothing is thrown out of a
// command's callback. `plan` logs the planner's progress through spdlog on
// stderr (stdout stays the result, e.g. the JSON object).
#pragma once

#include <CLI/CLI.hpp>
#include <iosfwd>
#include <string>
#include <vector>

#include "swarm/groundstation/planner.hpp"
#include "swarm/groundstation/poi.hpp"
#include "swarm/groundstation/swarm_selection.hpp"

namespace swarm::groundstation {

// Exit codes of the commands.
inline constexpr int kExitOk = 0;
inline constexpr int kExitError = 1;

struct PlanCommandOptions {
  std::string file;
  std::string format;  // empty: from the extension (.csv, .yaml/.yml, .dzn, else toptw)
  double time_limit_s = PlannerParams{}.time_limit_s;
  double relative_gap = 0.0;
  bool json = false;
  bool print_tables = false;
  bool prize_only = false;
  std::string method = "auto";  // auto | exact | heuristic | hierarchical
  int exact_threshold_pois = PlannerParams{}.exact_threshold_pois;
  // Flight envelope for csv/yaml files: given directly, or selected from the
  // fleet database. Defaults suit a small multirotor swarm.
  double cruise_speed_m_s = 2.0;         // [m/s]
  double flight_time_budget_s = 1200.0;  // [s]
  bool envelope_given = false;           // --cruise-speed or --budget on the command line
  std::string fleet_db;                  // non-empty: select the swarm from it
  int formation_size = 5;
  std::vector<std::string> sensors;
};

// Loads the file in the requested format, plans and prints. Returns the exit
// code; never throws.
int run_plan(const PlanCommandOptions& options, std::ostream& out, std::ostream& err);

// Registers `plan` and `fleet` on `app`; results go to std::cout/std::cerr.
void add_plan_command(CLI::App& app, int& exit_code);
void add_fleet_command(CLI::App& app, int& exit_code);

// One JSON object with exactly the keys prize, travel_time, tour, optimal,
// bound, seconds.
std::string plan_result_json(const PlanResult& result);

}  // namespace swarm::groundstation
