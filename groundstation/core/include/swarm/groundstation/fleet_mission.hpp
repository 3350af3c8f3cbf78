// A mission's swarm from the fleet (paper Sec. II): which UAVs of the fleet
// fly it, why each, the envelope the PC-TSP-TW plans with, and which POIs
// the selected sensors cannot serve.
//
// Rule, on top of select_swarm (swarm_selection.hpp):
//  1. Eligible UAVs: available, with at least min_remaining_endurance_s on
//     their battery; each counts with its remaining endurance (not the full
//     flight duration) as its flight duration.
//  2. The mission's required sensors must be coverable by the eligible UAVs
//     (else ConfigError naming the sensor and why: nobody carries it, or
//     only grounded or drained UAVs do).
//  3. The POIs' sensors that some eligible UAV carries are wanted too: the
//     swarm is selected for required + wanted; when no formation of the
//     given size covers them all, for the required sensors alone.
//  4. A POI needing a sensor no selected member carries is not planned; the
//     selection says which sensor and why.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "swarm/common/config.hpp"
#include "swarm/groundstation/fleet_database.hpp"
#include "swarm/groundstation/poi.hpp"
#include "swarm/groundstation/swarm_selection.hpp"

namespace swarm::groundstation {

struct FleetMissionParams {
  // Fleet CSV (a snapshot: every UAV available on a full battery, no
  // sorties recorded) or SQLite fleet database (.sqlite, .db: its state,
  // and the mission's sorties are recorded in it). Absolute.
  std::string source;
  int formation_size = 5;                  // UAVs including the central one [-]
  std::set<std::string> required_sensors;  // the mission cannot fly without them
  // s: a UAV with less left on its battery is not selected; one minute
  // covers a take-off, a short hold and a landing.
  double min_remaining_endurance_s = 60.0;
  SelectionParams selection;

  // Keys: file (required; `resolve` makes it absolute), formation_size,
  // required_sensors ("a;b"), min_remaining_endurance_s,
  // cruise_speed_fraction, reserve_fraction.
  template <class Resolve>
  void load(const ConfigNode& node, Resolve&& resolve) {
    std::string file;
    node.require("file", file);
    source = resolve(file);
    load_rest(node);
  }
  // True for a database path (.sqlite, .db), false for a CSV.
  bool is_database() const;

 private:
  void load_rest(const ConfigNode& node);
};

// The fleet and its state from `source`; throws ConfigError naming the file.
std::vector<FleetEntry> read_fleet_state(const FleetMissionParams& params);

struct MemberChoice {
  std::uint16_t uav_id = 0;
  bool central = false;
  std::string reason;  // e.g. "carries thermal (POIs 3, 7)", "endurance 1200 s, 4 m/s"
};

struct SkippedUav {
  std::uint16_t uav_id = 0;
  std::string reason;  // e.g. "unavailable", "remaining endurance 20 s < 60 s"
};

struct ExcludedPoi {
  std::uint32_t poi_id = 0;
  std::string reason;  // e.g. "needs gas, which no selected UAV carries"
};

struct FleetSelection {
  SelectedSwarm swarm;                     // members, central, envelope
  std::vector<MemberChoice> members;       // central first, as swarm.member_ids
  std::vector<SkippedUav> not_selected;    // the fleet's other UAVs, by id
  std::set<std::string> sensors;           // carried by the members
  std::vector<ExcludedPoi> excluded_pois;  // by id
  double reserve_fraction = 0.0;           // [-], the reserve kept
  double cruise_speed_fraction = 0.0;      // [-]

  bool selected(std::uint16_t uav_id) const;
};

// Throws ConfigError when the fleet cannot fly the mission (rule 2, too few
// eligible UAVs, no central candidate, a required-sensor cover larger than
// the formation).
FleetSelection select_mission_swarm(const std::vector<FleetEntry>& fleet,
                                    const std::vector<Poi>& pois, const FleetMissionParams& params);

// The POIs the selection keeps, in input order.
std::vector<Poi> plannable_pois(const std::vector<Poi>& pois, const FleetSelection& selection);

// Markdown: the members with role and reason, the envelope, the UAVs not
// selected and the POIs not planned (for the mission report).
std::string selection_markdown(const FleetSelection& selection);

}  // namespace swarm::groundstation
