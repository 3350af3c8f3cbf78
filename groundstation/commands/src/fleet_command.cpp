#include "swarm/commands/fleet_command.hpp"

#include <iostream>
#include <memory>

#include "swarm/commands/commands.hpp"
#include "swarm/groundstation/fleet_database.hpp"
#include "swarm/groundstation/fleet_mission.hpp"
#include "swarm/groundstation/swarm_selection.hpp"

namespace swarm::groundstation {
namespace {

template <class F>
int guarded(std::ostream& err, F&& action) {
  try {
    action();
    return kExitOk;
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return kExitError;
  }
}

}  // namespace

int run_fleet_import(const std::string& db, const std::string& csv, bool replace, std::ostream& out,
                     std::ostream& err) {
  return guarded(err, [&] {
    const auto fleet = read_fleet_csv(csv);
    FleetDatabase(db).import(fleet, replace);
    out << "imported " << fleet.size() << " UAVs from " << csv << " into " << db << "\n";
  });
}

int run_fleet_list(const std::string& db, std::ostream& out, std::ostream& err) {
  return guarded(err, [&] { out << format_fleet_status(FleetDatabase(db).status()); });
}

int run_fleet_set_available(const std::string& db, std::uint16_t uav_id, bool available,
                            std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    FleetDatabase(db).set_available(uav_id, available);
    out << "UAV " << uav_id << " is " << (available ? "available" : "unavailable") << "\n";
  });
}

int run_fleet_recharge(const std::string& db, std::uint16_t uav_id, std::ostream& out,
                       std::ostream& err) {
  return guarded(err, [&] {
    FleetDatabase(db).recharge(uav_id);
    out << "UAV " << uav_id << " recharged\n";
  });
}

int run_fleet_add(const std::string& db, const UavCapabilities& uav, std::ostream& out,
                  std::ostream& err) {
  return guarded(err, [&] {
    FleetDatabase(db).add(uav);
    out << "added UAV " << uav.uav_id << " to " << db << "\n";
  });
}

int run_fleet_select(const std::string& db, int formation_size,
                     const std::vector<std::string>& sensors, std::ostream& out,
                     std::ostream& err) {
  return guarded(err, [&] {
    SwarmRequirements req;
    req.formation_size = formation_size;
    for (const auto& s : sensors) {
      for (const auto& name : parse_sensor_list(s, "--sensors")) req.required_sensors.insert(name);
    }
    // The fleet's state counts as in a mission: grounded and drained UAVs
    // are skipped, the others fly with what is left on their battery.
    FleetMissionParams p;
    p.source = db;
    p.formation_size = formation_size;
    p.required_sensors = req.required_sensors;
    const FleetSelection selection = select_mission_swarm(FleetDatabase(db).status(), {}, p);
    const SelectedSwarm& swarm = selection.swarm;
    out << "central: " << swarm.central_uav_id << "\nmembers:";
    for (auto id : swarm.member_ids) out << " " << id;
    out << "\ncruise_speed: " << swarm.cruise_speed_m_s
        << " m/s\nflight_time_budget: " << swarm.flight_time_budget_s << " s\n";
    out << selection_markdown(selection);
  });
}

void add_fleet_command(CLI::App& app, int& exit_code) {
  struct State {
    std::string db = kDefaultFleetDb;
    std::string csv;
    bool replace = false;
    UavCapabilities uav;
    unsigned id = 0;
    std::string sensors_text;
    int formation_size = 5;
    std::vector<std::string> sensors;
    bool available = true;
  };
  auto s = std::make_shared<State>();
  CLI::App* fleet = app.add_subcommand("fleet", "Fleet capabilities database (SQLite)");
  fleet->add_option("--db", s->db, "fleet database file");
  fleet->require_subcommand(1);

  CLI::App* import = fleet->add_subcommand("import", "Import UAVs from a fleet CSV");
  import->add_option("file", s->csv, "fleet CSV")->required();
  import->add_flag("--replace", s->replace, "overwrite UAVs whose id exists");
  import->callback([s, &exit_code] {
    exit_code = run_fleet_import(s->db, s->csv, s->replace, std::cout, std::cerr);
});

CLI::App* list = fleet->add_subcommand("list", "List the fleet");
list->callback([s, &exit_code] { exit_code = run_fleet_list(s->db, std::cout, std::cerr); });

CLI::App* add = fleet->add_subcommand("add", "Add one UAV");
add->add_option("--id", s->id, "UAV id [1, 65535]")->required();
add->add_option("--model", s->uav.model, "airframe model")->required();
add->add_option("--max-speed", s->uav.max_speed_m_s, "max speed [m/s]")->required();
add->add_option("--flight-duration", s->uav.flight_duration_s, "flight duration [s]")->required();
add->add_option("--payload", s->uav.payload_kg, "payload [kg]")->required();
add->add_option("--radius", s->uav.body_radius_m, "body radius [m]")->required();
add->add_option("--sensors", s->sensors_text, "sensors, ';'-separated");
add->callback([s, &exit_code] {
  exit_code = guarded(std::cerr, [&] {
    if (s->id < 1 || s->id > 65535) throw ConfigError("--id must be in [1, 65535]");
    s->uav.uav_id = static_cast<std::uint16_t>(s->id);
    s->uav.sensors = parse_sensor_list(s->sensors_text, "--sensors");
  });
  if (exit_code == kExitOk) exit_code = run_fleet_add(s->db, s->uav, std::cout, std::cerr);
});

CLI::App* set = fleet->add_subcommand("set", "Ground (--available 0) or release a UAV");
set->add_option("--id", s->id, "UAV id")->required()->check(CLI::Range(1, 65535));
set->add_option("--available", s->available, "1: may be selected, 0: grounded")->required();
set->callback([s, &exit_code] {
  exit_code = run_fleet_set_available(s->db, static_cast<std::uint16_t>(s->id), s->available,
                                      std::cout, std::cerr);
});

CLI::App* charge = fleet->add_subcommand("charge", "A full battery: remaining endurance reset");
charge->add_option("--id", s->id, "UAV id")->required()->check(CLI::Range(1, 65535));
charge->callback([s, &exit_code] {
  exit_code = run_fleet_recharge(s->db, static_cast<std::uint16_t>(s->id), std::cout, std::cerr);
});

CLI::App* select = fleet->add_subcommand("select", "Select a swarm for a mission");
select->add_option("--formation-size", s->formation_size, "UAVs in the formation");
select->add_option("--sensors", s->sensors, "sensors the mission needs")->delimiter(',');
select->callback([s, &exit_code] {
  exit_code = run_fleet_select(s->db, s->formation_size, s->sensors, std::cout, std::cerr);
});
}  // namespace swarm::groundstation

}  // namespace swarm::groundstation
