// Fleet capabilities: what each UAV of the operator's fleet can do, and the
// CSV exchange format of the fleet database.
//
// Fleet CSV ('#' starts a comment line; first non-comment row is the header):
//   uav_id,model,max_speed_m_s,flight_duration_s,payload_kg,body_radius_m,sensors
//   1,quad-x500,12,1500,0.5,0.3,stereo
//   2,quad-x500t,10,1200,0.9,0.3,stereo;thermal
// `sensors` is a ';'-separated list of lower-case names (stereo, thermal,
// gas, lidar, rgb, radiation, ...); it may be empty.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace swarm::groundstation {

// The navigation depth camera every agent flies with; any other sensor is a
// specialized payload (the central UAV must carry none, paper Sec. II).
inline constexpr const char* kNavigationSensor = "stereo";

struct UavCapabilities {
  std::uint16_t uav_id = 0;        // 1..65535, the agent's DDS key
  std::string model;               // airframe name
  double max_speed_m_s = 0.0;      // > 0 [m/s]
  double flight_duration_s = 0.0;  // with its payload, full battery, > 0 [s]
  double payload_kg = 0.0;         // >= 0 [kg]
  double body_radius_m = 0.0;      // > 0 [m]
  std::set<std::string> sensors;   // lower-case names

  bool has_specialized_payload() const;
};

// Throws ConfigError naming the origin, line and field on any bad row
// (missing or non-finite number, out-of-range value, duplicate id, bad
// sensor name).
std::vector<UavCapabilities> parse_fleet_csv(const std::string& text, const std::string& origin);
std::vector<UavCapabilities> read_fleet_csv(const std::string& path);

// Checks one record (used by `fleet add` and the CSV reader); returns an
// empty string when valid, else what is wrong.
std::string capability_error(const UavCapabilities& uav);
// Splits "a;b" into validated sensor names; throws ConfigError with `where`.
std::set<std::string> parse_sensor_list(const std::string& text, const std::string& where);

std::string format_fleet(const std::vector<UavCapabilities>& fleet);

}  // namespace swarm::groundstation
