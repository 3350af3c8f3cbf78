// The prizes of a mission the console did not dispatch. No topic carries
// them: gs/mission's waypoints hold a POI id, position, window and service
// time, not the prize. The ground station flies the POIs of its scenario's
// POI file, so the console (started with the same --scenario) takes the
// prizes from that file, for a mission whose every POI waypoint is a POI of
// the file: the same id, position, window and service time. Anything else
// (the ground station given another POI file, an edited copy) has no known
// prize, and the reason names the first POI that differs.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "swarm/common/mission.hpp"
#include "swarm/groundstation/poi.hpp"

namespace swarm::console {

// m, s: how far a waypoint may lie from its POI (and its window and service
// time from the POI's) and still be that POI. The ground station copies
// them from the file unchanged, so only the printing and parsing of
// doubles stands between the two.
inline constexpr double kPrizePoiTolerance = 1e-6;

struct PrizeBook {
  std::string source;  // what the page names, e.g. "the scenario's POI file F"
  std::vector<groundstation::Poi> pois;
};

// POI id -> prize for every POI waypoint of `mission`, or why not.
std::variant<std::map<uint32_t, double>, std::string> mission_prizes(const MissionPlan& mission,
                                                                     const PrizeBook& book);

}  // namespace swarm::console
