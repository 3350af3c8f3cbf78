// Mission input of the ground station: points of interest (POIs) with prizes
// and time windows, the home position and the mission start time.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace swarm::groundstation {

// One point of interest. Times are mission time in seconds; the window
// constrains the *start* of service (the swarm may arrive early and wait).
struct Poi {
  std::uint32_t id = 0;               // unique, > 0 (0 denotes home in tours)
  std::string name;                   // free text, for reports
  Eigen::Vector3d position{0, 0, 0};  // world ENU [m]
  double prize = 0.0;                 // value of visiting, >= 0 [-]
  double window_open_s = 0.0;         // earliest start of service [s]
  double window_close_s = 0.0;        // latest start of service [s]
  double service_s = 0.0;             // hover time at the POI [s]
  // Sensors the information at this POI needs (lower-case names as in the
  // fleet database, e.g. thermal, gas); empty: the navigation camera does.
  // A POI is planned only when the selected swarm carries all of them.
  std::set<std::string> sensors;
};

// Axis-aligned mission area; every POI and home must lie inside.
struct Area {
  Eigen::Vector3d min{0, 0, 0};  // [m]
  Eigen::Vector3d max{0, 0, 0};  // [m]
  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
};

// Everything a POI file holds.
struct MissionInput {
  std::string source;             // file name, for messages
  Eigen::Vector3d home{0, 0, 0};  // take-off and landing point, world ENU [m]
  double start_time_s = 0.0;      // mission time at take-off [s]
  std::optional<Area> area;       // absent: no area check
  std::vector<Poi> pois;
};

}  // namespace swarm::groundstation
