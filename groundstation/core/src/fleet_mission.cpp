#include "swarm/groundstation/fleet_mission.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

namespace swarm::groundstation {
namespace {

std::string join(const std::set<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

std::string envelope_text(const UavCapabilities& u) {
  return "endurance " + fixed(u.flight_duration_s, 0) + " s, max speed " +
         fixed(u.max_speed_m_s, 2) + " m/s";
}

// Rule 1: the UAVs that may fly, each with its remaining endurance as its
// flight duration, and why the others may not.
struct Eligible {
  std::vector<UavCapabilities> uavs;
  std::map<std::uint16_t, std::string> ineligible;  // id -> why
};

Eligible eligible_uavs(const std::vector<FleetEntry>& fleet, const FleetMissionParams& params) {
  Eligible out;
  for (const FleetEntry& e : fleet) {
    if (!e.available) {
      out.ineligible[e.uav.uav_id] = "unavailable (grounded in the fleet database)";
    } else if (e.remaining_endurance_s < params.min_remaining_endurance_s) {
      out.ineligible[e.uav.uav_id] = "remaining endurance " + fixed(e.remaining_endurance_s, 0) +
                                     " s is below the minimum " +
                                     fixed(params.min_remaining_endurance_s, 0) + " s";
    } else {
      UavCapabilities u = e.uav;
      u.flight_duration_s = std::min(u.flight_duration_s, e.remaining_endurance_s);
      out.uavs.push_back(u);
    }
  }
  return out;
}

bool carried_by(const std::vector<UavCapabilities>& uavs, const std::string& sensor) {
  return std::any_of(uavs.begin(), uavs.end(),
                     [&](const UavCapabilities& u) { return u.sensors.count(sensor) > 0; });
}

// Rule 2: every required sensor on some eligible UAV, or why not.
void check_required(const std::vector<FleetEntry>& fleet, const Eligible& eligible,
                    const FleetMissionParams& params) {
  for (const std::string& sensor : params.required_sensors) {
    if (carried_by(eligible.uavs, sensor)) continue;
    std::string holders;
    for (const FleetEntry& e : fleet) {
      if (e.uav.sensors.count(sensor) == 0) continue;
      holders += (holders.empty() ? "" : "; ") + std::string("UAV ") +
                 std::to_string(e.uav.uav_id) + " carries it but is " +
                 eligible.ineligible.at(e.uav.uav_id);
    }
    throw ConfigError("fleet " + params.source + ": the mission requires the sensor '" + sensor +
                      "', which " +
                      (holders.empty() ? std::string("no UAV of the fleet carries")
                                       : "no eligible UAV carries (" + holders + ")"));
  }
}

// The POIs asking for each sensor, for the reasons.
std::map<std::string, std::vector<std::uint32_t>> pois_by_sensor(const std::vector<Poi>& pois) {
  std::map<std::string, std::vector<std::uint32_t>> out;
  for (const Poi& p : pois) {
    for (const std::string& s : p.sensors) out[s].push_back(p.id);
  }
  return out;
}

std::string poi_list(const std::vector<std::uint32_t>& ids) {
  std::string out;
  for (std::uint32_t id : ids) out += (out.empty() ? "" : ", ") + std::to_string(id);
  return (ids.size() == 1 ? "POI " : "POIs ") + out;
}

// Rule 3: select for required + wanted, else for required alone.
SelectedSwarm select_with_pois(const std::vector<UavCapabilities>& uavs,
                               const std::set<std::string>& wanted,
                               const FleetMissionParams& params) {
  SwarmRequirements req;
  req.formation_size = params.formation_size;
  req.required_sensors = params.required_sensors;
  if (wanted.empty()) return select_swarm(uavs, req, params.selection);
  SwarmRequirements with_pois = req;
  with_pois.required_sensors.insert(wanted.begin(), wanted.end());
  try {
    return select_swarm(uavs, with_pois, params.selection);
  } catch (const ConfigError& e) {
    spdlog::warn(
        "groundstation: no {}-UAV swarm carries every POI sensor {{{}}} ({}); selecting for the "
        "required sensors {{{}}} alone",
        params.formation_size, join(wanted), e.what(), join(params.required_sensors));
    return select_swarm(uavs, req, params.selection);
  }
}

std::string member_reason(const UavCapabilities& u, bool central, const FleetMissionParams& params,
                          const std::map<std::string, std::vector<std::uint32_t>>& poi_sensors) {
  if (central) {
    return "central: carries no specialized payload, the longest endurance of those that do not "
           "(" +
           envelope_text(u) + ")";
  }
  std::string why;
  for (const std::string& s : u.sensors) {
    if (s == kNavigationSensor) continue;
    std::string use;
    if (params.required_sensors.count(s)) use = "required";
    if (auto it = poi_sensors.find(s); it != poi_sensors.end()) {
      use += (use.empty() ? "" : ", ") + poi_list(it->second);
    }
    if (!use.empty()) why += (why.empty() ? "" : "; ") + ("carries " + s + " (" + use + ")");
  }
  if (why.empty()) why = "fills a slot: among the strongest remaining";
  return why + "; " + envelope_text(u);
}

}  // namespace

void FleetMissionParams::load_rest(const ConfigNode& node) {
  node.read("formation_size", formation_size, Bounds<int>{1, 64});
  std::string sensors;
  node.read("required_sensors", sensors);
  required_sensors = parse_sensor_list(sensors, node.where("required_sensors"));
  node.read("min_remaining_endurance_s", min_remaining_endurance_s, Bounds<double>{0.0, 1.0e5});
  node.read("cruise_speed_fraction", selection.cruise_speed_fraction, Bounds<double>{0.05, 1.0});
  node.read("reserve_fraction", selection.reserve_fraction, Bounds<double>{0.0, 0.9});
  node.reject_unknown_keys();
  selection.validate();
}

bool FleetMissionParams::is_database() const {
  const std::string ext = std::filesystem::path(source).extension().string();
  return ext == ".sqlite" || ext == ".db";
}

std::vector<FleetEntry> read_fleet_state(const FleetMissionParams& params) {
  if (params.is_database()) {
    if (!std::filesystem::exists(params.source)) {
      throw ConfigError(params.source +
                        ": no such fleet database (create it with "
                        "`groundstation fleet --db FILE import FLEET.csv`)");
    }
    return FleetDatabase(params.source).status();
  }
  return fresh_fleet_state(read_fleet_csv(params.source));
}

bool FleetSelection::selected(std::uint16_t uav_id) const {
  return std::find(swarm.member_ids.begin(), swarm.member_ids.end(), uav_id) !=
         swarm.member_ids.end();
}

FleetSelection select_mission_swarm(const std::vector<FleetEntry>& fleet,
                                    const std::vector<Poi>& pois,
                                    const FleetMissionParams& params) {
  const Eligible eligible = eligible_uavs(fleet, params);
  check_required(fleet, eligible, params);
  const auto poi_sensors = pois_by_sensor(pois);
  std::set<std::string> wanted;
  for (const auto& [sensor, ids] : poi_sensors) {
    if (carried_by(eligible.uavs, sensor)) wanted.insert(sensor);
  }
  FleetSelection out;
  try {
    out.swarm = select_with_pois(eligible.uavs, wanted, params);
  } catch (const ConfigError& e) {
    std::string skipped;
    for (const auto& [id, why] : eligible.ineligible) {
      skipped += "; UAV " + std::to_string(id) + " " + why;
    }
    throw ConfigError("fleet " + params.source + ": " + e.what() + skipped);
  }
  out.reserve_fraction = params.selection.reserve_fraction;
  out.cruise_speed_fraction = params.selection.cruise_speed_fraction;
  std::map<std::uint16_t, const UavCapabilities*> by_id;
  for (const UavCapabilities& u : eligible.uavs) by_id[u.uav_id] = &u;
  for (std::uint16_t id : out.swarm.member_ids) {
    const UavCapabilities& u = *by_id.at(id);
    const bool central = id == out.swarm.central_uav_id;
    out.members.push_back({id, central, member_reason(u, central, params, poi_sensors)});
    out.sensors.insert(u.sensors.begin(), u.sensors.end());
  }
  for (const FleetEntry& e : fleet) {
    const std::uint16_t id = e.uav.uav_id;
    if (out.selected(id)) continue;
    const auto why = eligible.ineligible.find(id);
    out.not_selected.push_back(
        {id, why != eligible.ineligible.end()
                 ? why->second
                 : "not needed: the members cover the sensors and fill the slots by the "
                   "bottleneck rule (" +
                       envelope_text(*by_id.at(id)) + ")"});
  }
  for (const Poi& p : pois) {
    std::set<std::string> missing;
    for (const std::string& s : p.sensors) {
      if (!out.sensors.count(s)) missing.insert(s);
    }
    if (missing.empty()) continue;
    std::string why = "needs " + join(missing) + ", which no selected UAV carries";
    for (const std::string& s : missing) {
      if (!carried_by(eligible.uavs, s)) {
        why += " (" + s + ": no eligible UAV of the fleet carries it)";
      }
    }
    out.excluded_pois.push_back({p.id, why});
  }
  return out;
}

std::vector<Poi> plannable_pois(const std::vector<Poi>& pois, const FleetSelection& selection) {
  std::vector<Poi> out;
  for (const Poi& p : pois) {
    const bool excluded =
        std::any_of(selection.excluded_pois.begin(), selection.excluded_pois.end(),
                    [&](const ExcludedPoi& x) { return x.poi_id == p.id; });
    if (!excluded) out.push_back(p);
  }
  return out;
}

std::string selection_markdown(const FleetSelection& s) {
  std::ostringstream out;
  out << "| UAV | role | why |\n|---|---|---|\n";
  for (const MemberChoice& m : s.members) {
    out << "| " << m.uav_id << " | " << (m.central ? "central" : "member") << " | " << m.reason
        << " |\n";
  }
  for (const SkippedUav& u : s.not_selected) {
    out << "| " << u.uav_id << " | not selected | " << u.reason << " |\n";
  }
  out << "\n- weakest member: endurance " << fixed(s.swarm.weakest_flight_duration_s, 1)
      << " s, max speed " << fixed(s.swarm.weakest_max_speed_m_s, 3) << " m/s\n";
  out << "- flight-time budget: " << fixed(s.swarm.flight_time_budget_s, 1)
      << " s (weakest endurance, " << fixed(100.0 * s.reserve_fraction, 0)
      << " % kept in reserve)\n";
  out << "- cruise speed: " << fixed(s.swarm.cruise_speed_m_s, 3) << " m/s ("
      << fixed(100.0 * s.cruise_speed_fraction, 0) << " % of the weakest max speed)\n";
  out << "- sensors carried: " << join(s.sensors) << "\n";
  for (const ExcludedPoi& p : s.excluded_pois) {
    out << "- POI " << p.poi_id << " not planned: " << p.reason << "\n";
  }
  return out.str();
}

}  // namespace swarm::groundstation
